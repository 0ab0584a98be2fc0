#pragma once
// CAPT, a collision-affording point tree (after Ramsey et al., RSS 2024), replan's own code.
// An implicit complete k-d tree over the cloud (leaf_points points per leaf cell, padded to a
// power of two, median splits cycling x, y, z). Each leaf cell keeps every point within
// r_max + point_radius of the cell (its affordance set), so a sphere of radius <= r_max centred in the cell can only touch
// those: a query descends branch-free to one leaf and scans its set with SIMD. The split
// step sends every point within reach of the split plane to BOTH children, so the answer is
// exactly the brute-force answer (no false negatives); a cell that one point covers for
// every radius >= r_min keeps only that point.
#include <cstdint>
#include <vector>

#include "replan/geometry/rigid_transform.hpp"
#include "replan/robots/simd.hpp"

namespace replan {

class Capt {
 public:
  Capt() = default;
  // Query spheres must have radius in [r_min, r_max]; points have radius point_radius.
  // leaf_points trades query time (fewer levels, longer scans) against build time and
  // memory: 8 builds ~3.7k points in 2.4 ms for 34 ns queries, 4 in 3.9 ms for 29 ns.
  Capt(const std::vector<Vec3>& points, double r_min, double r_max, double point_radius = 0.0, int leaf_points = 8);

  // Does the sphere (x, y, z, r) touch a point? r must lie in [r_min, r_max].
  bool collides(float x, float y, float z, float r) const {
    if (leaves_ == 0) return false;
    // A small guard makes float rounding err on the side of collision.
    const float reach = (r + point_radius_) * 1.000001f + 1e-6f;
    if (x < lo_[0] - reach || y < lo_[1] - reach || z < lo_[2] - reach || x > hi_[0] + reach ||
        y > hi_[1] + reach || z > hi_[2] + reach)
      return false;
    const float c[5] = {x, y, z, x, y};  // c[level % 3], c[level % 3 + 1] without a modulo
    std::uint32_t node = 0;
    int level = 0, dim = 0;
    // Two levels per step: the node's split and both children's splits load together, so the
    // chain of dependent loads is half as long.
    for (; level + 1 < depth_; level += 2) {
      const float s = splits_[node], s0 = splits_[2 * node + 1], s1 = splits_[2 * node + 2];
      const bool up = c[dim] >= s;
      const std::uint32_t child = 2 * node + 1 + static_cast<std::uint32_t>(up);
      node = 2 * child + 1 + static_cast<std::uint32_t>(c[dim + 1] >= (up ? s1 : s0));
      dim = dim == 0 ? 2 : dim - 1;  // (dim + 2) % 3
    }
    if (level < depth_) node = 2 * node + 1 + static_cast<std::uint32_t>(c[dim] >= splits_[node]);
    const std::uint32_t leaf = node - static_cast<std::uint32_t>(leaves_ - 1);
    return scan(leaf_start_[leaf], leaf_start_[leaf + 1], x, y, z, reach * reach);
  }

  std::size_t size() const { return point_count_; }          // points in the cloud
  std::size_t afforded_total() const { return xs_.size(); }  // stored entries over all leaves
  int depth() const { return depth_; }
  double r_min() const { return r_min_; }
  double r_max() const { return r_max_; }

  static constexpr int kLanes = simd::kNativeLanes;

 private:
  bool scan(std::uint32_t begin, std::uint32_t end, float x, float y, float z, float rr) const {
    using F = simd::F<kLanes>;
    for (std::uint32_t i = begin; i < end; i += kLanes) {
      F px, py, pz;
      __builtin_memcpy(&px, xs_.data() + i, sizeof(F));
      __builtin_memcpy(&py, ys_.data() + i, sizeof(F));
      __builtin_memcpy(&pz, zs_.data() + i, sizeof(F));
      const F dx = px - x, dy = py - y, dz = pz - z;
      if (simd::any<kLanes>(dx * dx + dy * dy + dz * dz <= rr)) return true;
    }
    return false;
  }

  int depth_ = 0;
  std::size_t leaves_ = 0, point_count_ = 0;
  double r_min_ = 0.0, r_max_ = 0.0;
  float point_radius_ = 0.0f;
  float lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};  // bounding box of the cloud
  std::vector<float> splits_;                   // internal nodes, heap order
  std::vector<std::uint32_t> leaf_start_;       // leaf k's set is [leaf_start_[k], leaf_start_[k+1])
  std::vector<float> xs_, ys_, zs_;             // affordance sets, padded to kLanes per leaf
};

}  // namespace replan
