#pragma once
// CAPT, a collision-affording point tree (after Ramsey et al., RSS 2024), replan's own code.
// An implicit complete k-d tree over the cloud (leaf_points points per leaf cell, padded to a
// power of two, median splits cycling x, y, z). Each leaf cell keeps every point within
// r_max + point_radius of the cell (its affordance set), so a sphere of radius <= r_max centred in the cell
// can only touch those: a query descends branch-free to one leaf and scans its set with SIMD. The split step
// sends every point within reach of the split plane to BOTH children, so the answer is exactly the
// brute-force answer (no false negatives); a cell that one point covers for every radius >= r_min keeps only
// that point.
#include <cstdint>
#include <vector>

#include "replan/geometry/rigid_transform.hpp"

namespace replan {

// The tree's arrays as the SIMD query reads them (see capt_collides).
struct CaptLayout {
  int depth = 0;
  std::size_t leaves = 0;
  float point_radius = 0.0f;
  const float* lo = nullptr;  // bounding box of the cloud
  const float* hi = nullptr;
  const float* splits = nullptr;              // internal nodes, heap order
  const std::uint32_t* leaf_start = nullptr;  // leaf k's set is [leaf_start[k], leaf_start[k+1])
  const float *xs = nullptr, *ys = nullptr, *zs = nullptr;  // affordance sets
};

class Capt {
 public:
  // Every leaf's set is padded to a multiple of this many entries, whatever the instruction
  // set, so the layout is the same for every SIMD width that divides it (1, 4, 8, 16).
  static constexpr int kPadLanes = 16;

  Capt() = default;
  // Query spheres must have radius in [r_min, r_max]; points have radius point_radius.
  // leaf_points trades query time (fewer levels, longer scans) against build time and
  // memory: 8 builds ~3.7k points in 2.4 ms for 34 ns queries, 4 in 3.9 ms for 29 ns.
  Capt(const std::vector<Vec3>& points, double r_min, double r_max, double point_radius = 0.0,
       int leaf_points = 8);

  // Does the sphere (x, y, z, r) touch a point? r must lie in [r_min, r_max]. (The checker's
  // kernels call capt_collides, capt_simd.hpp, at their own width.)
  bool collides(float x, float y, float z, float r) const;

  CaptLayout layout() const {
    return {depth_,     leaves_,    point_radius_, lo_, hi_, splits_.data(), leaf_start_.data(),
            xs_.data(), ys_.data(), zs_.data()};
  }

  std::size_t size() const { return point_count_; }          // points in the cloud
  std::size_t afforded_total() const { return xs_.size(); }  // stored entries over all leaves
  int depth() const { return depth_; }
  double r_min() const { return r_min_; }
  double r_max() const { return r_max_; }

 private:
  int depth_ = 0;
  std::size_t leaves_ = 0, point_count_ = 0;
  double r_min_ = 0.0, r_max_ = 0.0;
  float point_radius_ = 0.0f;
  float lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};  // bounding box of the cloud
  std::vector<float> splits_;                    // internal nodes, heap order
  std::vector<std::uint32_t> leaf_start_;        // leaf k's set is [leaf_start_[k], leaf_start_[k+1])
  std::vector<float> xs_, ys_, zs_;              // affordance sets, padded to kPadLanes per leaf
};

}  // namespace replan
