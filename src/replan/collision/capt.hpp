#pragma once
// CAPT, a collision-affording point tree (after Ramsey et al., RSS 2024), replan's own code.
// An implicit complete k-d tree over the cloud (about leaf_points points per leaf cell, the leaf
// count a power of two; each node splits one axis, chosen per node). Each leaf cell keeps the
// points a sphere of radius <= r_max centred in the cell can touch first (its affordance set):
// every point within r_max + point_radius of the cell, on a dense cloud except those another
// kept point shadows (as near to every such centre). A query descends branch-free to one leaf
// and scans its set with SIMD; the answer is exactly the brute-force answer (no false
// negatives). A cell that one point covers for every radius >= r_min keeps only that point.
//
// Shadowing keeps the sets small on dense clouds: without it a leaf holds every point within
// r_max, which grows with the density (a 2 mm surface cloud: thousands per leaf); with it, a
// leaf beside a surface keeps about the patch it faces, so memory is linear in the points.
#include <bit>
#include <cstdint>
#include <vector>

#include "replan/geometry/rigid_transform.hpp"

namespace replan {

// Each node's axis is kept in the two low mantissa bits of its split value (moving it by at
// most 3 ulps; the build uses the moved value), so the descent reads the axis with the split.
inline int capt_split_dim(float split) { return static_cast<int>(std::bit_cast<std::uint32_t>(split) & 3u); }
inline float capt_encode_split(float split, int dim) {
  // Never a denormal, which a flush-to-zero mode would compare as 0.
  if (!(split >= 1.2e-38f || split <= -1.2e-38f)) split = 1.2e-38f;
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(split) & ~3u) | static_cast<std::uint32_t>(dim));
}

// The tree's arrays as the SIMD query reads them (see capt_collides).
struct CaptLayout {
  int depth = 0;
  std::size_t leaves = 0;
  float point_radius = 0.0f;
  const float* lo = nullptr;  // bounding box of the cloud
  const float* hi = nullptr;
  const float* splits = nullptr;              // internal nodes, heap order (axis in low bits)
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
  // memory (docs/measurements.md).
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
  // Bytes the tree owns (its arrays' capacities; the build's scratch is freed).
  std::size_t memory_bytes() const {
    return sizeof(float) * (splits_.capacity() + xs_.capacity() + ys_.capacity() + zs_.capacity()) +
           sizeof(std::uint32_t) * leaf_start_.capacity();
  }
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
