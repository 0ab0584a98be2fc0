#pragma once
// The obstacles of a Scene compiled for the SIMD checker: float copies, one small record per
// primitive, ordered nearest the robot base first (near obstacles are hit most often, so
// checks stop early), plus a CAPT over the scene's point cloud.
#include <cstdint>
#include <optional>
#include <vector>

#include "replan/collision/capt.hpp"
#include "replan/collision/primitives.hpp"
#include "replan/robots/simd.hpp"

namespace replan {

enum class ObstacleKind : std::uint8_t { sphere, capsule, cylinder, box };

// c: centre (capsule: end a). u: capsule b - a; cylinder axis; box axes as rows.
// e: sphere radius; capsule radius, 1/|b-a|^2; cylinder half height, radius; box half sizes.
struct PackedObstacle {
  ObstacleKind kind = ObstacleKind::sphere;
  float bound[4] = {0, 0, 0, 0};  // a bounding sphere (centre, radius): the cheap first test
  float c[3] = {0, 0, 0};
  float u[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  float e[3] = {0, 0, 0};
};

class CollisionEnvironment {
 public:
  CollisionEnvironment() = default;
  // The cloud's CAPT is built for robot sphere radii in [cloud_r_min, cloud_r_max]
  // (ArmChecker passes its robot's range); without points no CAPT is built.
  explicit CollisionEnvironment(const Scene& scene, double cloud_r_min = 0.01, double cloud_r_max = 0.1);

  const std::vector<PackedObstacle>& obstacles() const { return obstacles_; }
  const Capt* cloud() const { return cloud_ ? &*cloud_ : nullptr; }
  const Scene& scene() const { return scene_; }

 private:
  Scene scene_;
  std::vector<PackedObstacle> obstacles_;
  std::optional<Capt> cloud_;
};

// Which lanes' spheres may touch the obstacle (its bounding sphere test).
template <int W>
inline simd::M<W> sphere_near(const PackedObstacle& o, simd::F<W> x, simd::F<W> y, simd::F<W> z, simd::F<W> r) {
  const simd::F<W> vx = x - o.bound[0], vy = y - o.bound[1], vz = z - o.bound[2], rr = r + o.bound[3];
  return vx * vx + vy * vy + vz * vz <= rr * rr;
}

// Which lanes' spheres (centre x, y, z, radius r) touch or overlap the obstacle.
template <int W>
inline simd::M<W> sphere_hits(const PackedObstacle& o, simd::F<W> x, simd::F<W> y, simd::F<W> z, simd::F<W> r) {
  using F = simd::F<W>;
  const F vx = x - o.c[0], vy = y - o.c[1], vz = z - o.c[2];
  switch (o.kind) {
    case ObstacleKind::sphere: {
      const F rr = r + o.e[0];
      return vx * vx + vy * vy + vz * vz <= rr * rr;
    }
    case ObstacleKind::capsule: {
      const F t = simd::min<W>(simd::max<W>((vx * o.u[0] + vy * o.u[1] + vz * o.u[2]) * o.e[1], F{}), F{} + 1.0f);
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

}  // namespace replan
