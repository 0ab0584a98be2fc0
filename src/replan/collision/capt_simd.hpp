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
  const float c[5] = {x, y, z, x, y};  // c[level % 3], c[level % 3 + 1] without a modulo
  std::uint32_t node = 0;
  int level = 0, dim = 0;
  // Two levels per step: the node's split and both children's splits load together, so the
  // chain of dependent loads is half as long.
  for (; level + 1 < t.depth; level += 2) {
    const float s = t.splits[node], s0 = t.splits[2 * node + 1], s1 = t.splits[2 * node + 2];
    const bool up = c[dim] >= s;
    const std::uint32_t child = 2 * node + 1 + static_cast<std::uint32_t>(up);
    node = 2 * child + 1 + static_cast<std::uint32_t>(c[dim + 1] >= (up ? s1 : s0));
    dim = dim == 0 ? 2 : dim - 1;  // (dim + 2) % 3
  }
  if (level < t.depth) node = 2 * node + 1 + static_cast<std::uint32_t>(c[dim] >= t.splits[node]);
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
