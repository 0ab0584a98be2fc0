#pragma once
// A table with four legs and three objects on it (box, cylinder, sphere), about 55k cloud points
// at 7.2 mm and 200k at 3.6 mm: the dense surface cloud of the CAPT tests and benchmarks.
#include "replan/collision/primitives.hpp"
#include "replan/geometry/rigid_transform.hpp"

namespace replan::testing_support {

inline Scene table_scene() {
  Scene s;
  const Mat3 id = rotation_from_rpy(0.0, 0.0, 0.0);
  s.boxes.push_back(BoxObstacle{Vec3{{0.0, 0.0, 0.7}}, id, Vec3{{0.6, 0.4, 0.02}}});
  for (double x : {-0.55, 0.55})
    for (double y : {-0.35, 0.35})
      s.boxes.push_back(BoxObstacle{Vec3{{x, y, 0.34}}, id, Vec3{{0.02, 0.02, 0.34}}});
  s.boxes.push_back(
      BoxObstacle{Vec3{{0.2, 0.1, 0.8}}, rotation_from_rpy(0.0, 0.0, 0.5), Vec3{{0.05, 0.1, 0.08}}});
  s.cylinders.push_back(CylinderObstacle{Vec3{{-0.2, 0.0, 0.82}}, Vec3{{0, 0, 1}}, 0.1, 0.04});
  s.spheres.push_back(SphereObstacle{Vec3{{0.0, -0.2, 0.78}}, 0.06});
  return s;
}

}  // namespace replan::testing_support
