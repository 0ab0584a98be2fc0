#pragma once
// W robot spheres at once against one PackedObstacle (environment.hpp), in the
// instruction-set namespace (robots/simd.hpp).
#include "replan/collision/environment.hpp"
#include "replan/robots/simd.hpp"

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN

// Which lanes' spheres may touch the obstacle (its bounding sphere test).
template <int W>
inline simd::M<W> sphere_near(const PackedObstacle& o, simd::F<W> x, simd::F<W> y, simd::F<W> z,
                              simd::F<W> r) {
  const simd::F<W> vx = x - o.bound[0], vy = y - o.bound[1], vz = z - o.bound[2], rr = r + o.bound[3];
  return vx * vx + vy * vy + vz * vz <= rr * rr;
}

// Which lanes' spheres (centre x, y, z, radius r) touch or overlap the obstacle.
template <int W>
inline simd::M<W> sphere_hits(const PackedObstacle& o, simd::F<W> x, simd::F<W> y, simd::F<W> z,
                              simd::F<W> r) {
  using F = simd::F<W>;
  const F vx = x - o.c[0], vy = y - o.c[1], vz = z - o.c[2];
  switch (o.kind) {
    case ObstacleKind::sphere: {
      const F rr = r + o.e[0];
      return vx * vx + vy * vy + vz * vz <= rr * rr;
    }
    case ObstacleKind::capsule: {
      const F t =
          simd::min<W>(simd::max<W>((vx * o.u[0] + vy * o.u[1] + vz * o.u[2]) * o.e[1], F{}), F{} + 1.0f);
      const F dx = vx - t * o.u[0], dy = vy - t * o.u[1], dz = vz - t * o.u[2];
      const F rr = r + o.e[0];
      return dx * dx + dy * dy + dz * dz <= rr * rr;
    }
    case ObstacleKind::cylinder: {
      const F t = vx * o.u[0] + vy * o.u[1] + vz * o.u[2];
      const F dx = vx - t * o.u[0], dy = vy - t * o.u[1], dz = vz - t * o.u[2];
      const F rho = simd::sqrt<W>(dx * dx + dy * dy + dz * dz);
      const F da = simd::max<W>(simd::max<W>(t, -t) - o.e[0], F{});
      const F dr = simd::max<W>(rho - o.e[1], F{});
      return da * da + dr * dr <= r * r;
    }
    case ObstacleKind::box: {
      F s{};
      for (int i = 0; i < 3; ++i) {
        const F l = vx * o.u[3 * i] + vy * o.u[3 * i + 1] + vz * o.u[3 * i + 2];
        const F d = simd::max<W>(simd::max<W>(l, -l) - o.e[i], F{});
        s += d * d;
      }
      return s <= r * r;
    }
  }
  return simd::M<W>{};
}

REPLAN_SIMD_NAMESPACE_END
}  // namespace replan
