#pragma once
// The obstacles of a Scene compiled for the SIMD checker: float copies, one small record per
// primitive, ordered nearest the robot base first (near obstacles are hit most often, so
// checks stop early), plus a CAPT over the scene's point cloud. The SIMD sphere tests against
// these records are in obstacle_tests_simd.hpp.
#include <cstdint>
#include <optional>
#include <vector>

#include "replan/collision/capt.hpp"
#include "replan/collision/primitives.hpp"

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

}  // namespace replan
