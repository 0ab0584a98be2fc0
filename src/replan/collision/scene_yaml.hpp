#pragma once
// MoveIt planning-scene YAML (as in the MotionBenchMaker problems) to a Scene: every
// world.collision_objects entry with box, cylinder and sphere primitives and their poses
// (position [x, y, z], orientation quaternion [x, y, z, w]; an object-level `pose`, when
// present, is applied on top). Cylinders stand on their local z axis, dimensions
// [height, radius]; boxes [x, y, z]; spheres [radius].
#include <string>

#include "replan/collision/primitives.hpp"

namespace replan {

Scene load_moveit_scene(const std::string& path);
Scene parse_moveit_scene(const std::string& yaml, const std::string& source);

}  // namespace replan
