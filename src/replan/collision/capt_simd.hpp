#pragma once
// The CAPT query at SIMD width W, in the instruction-set namespace (robots/simd.hpp).
#include "replan/collision/capt.hpp"
#include "replan/robots/simd.hpp"

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN

// Does the sphere (x, y, z, r) touch a point of the tree? The descent is branch-free; the
// leaf's set is scanned W points at a time (W divides Capt::kPadLanes).
template <int W>
inline bool capt_collides(const CaptLayout& t, float x, float y, float z, float r) {
  static_assert(Capt::kPadLanes % W == 0);
  if (t.leaves == 0) return false;
  // A small guard makes float rounding err on the side of collision.
  const float reach = (r + t.point_radius) * 1.000001f + 1e-6f;
  if (x < t.lo[0] - reach || y < t.lo[1] - reach || z < t.lo[2] - reach || x > t.hi[0] + reach ||
      y > t.hi[1] + reach || z > t.hi[2] + reach)
    return false;
  // The centre's coordinate on the split's axis by selects, not an indexed load.
  auto up = [x, y, z](float s) {
    const int d = capt_split_dim(s);
    return static_cast<std::uint32_t>((d == 0 ? x : d == 1 ? y : z) >= s);
  };
  std::uint32_t node = 0;
  int level = 0;
  // Two levels per step: the node's split and both children's splits load and compare
  // together, so the chain of dependent loads is half as long.
  for (; level + 1 < t.depth; level += 2) {
    const float s = t.splits[node], s0 = t.splits[2 * node + 1], s1 = t.splits[2 * node + 2];
    const std::uint32_t u = up(s), u0 = up(s0), u1 = up(s1);
    node = 2 * (2 * node + 1 + u) + 1 + (u ? u1 : u0);
  }
  if (level < t.depth) node = 2 * node + 1 + up(t.splits[node]);
  const std::uint32_t leaf = node - static_cast<std::uint32_t>(t.leaves - 1);
  using F = simd::F<W>;
  const float rr = reach * reach;
  for (std::uint32_t i = t.leaf_start[leaf], end = t.leaf_start[leaf + 1]; i < end; i += W) {
    F px, py, pz;
    __builtin_memcpy(&px, t.xs + i, sizeof(F));
    __builtin_memcpy(&py, t.ys + i, sizeof(F));
    __builtin_memcpy(&pz, t.zs + i, sizeof(F));
    const F dx = px - x, dy = py - y, dz = pz - z;
    if (simd::any<W>(dx * dx + dy * dy + dz * dz <= rr)) return true;
  }
  return false;
}

REPLAN_SIMD_NAMESPACE_END
}  // namespace replan
