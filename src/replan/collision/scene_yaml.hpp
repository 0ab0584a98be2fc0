#pragma once
// MoveIt planning-scene YAML (as in the MotionBenchMaker problems) to a Scene: every
// world.collision_objects entry with box, cylinder and sphere primitives and their poses
// (position [x, y, z], orientation quaternion [x, y, z, w]; an object-level `pose`, when
// present, is applied on top). Cylinders stand on their local z axis, dimensions
// [height, radius]; boxes [x, y, z]; spheres [radius]. Positions and dimensions are at most
// kMaxSceneLength in magnitude, dimensions positive, quaternions non-zero (they are
// normalised); keys appear once per map. Errors name the file, the line, the field and the
// problem.
#include <string>

#include "replan/collision/primitives.hpp"

namespace replan {

// The largest |coordinate| and dimension, m, a scene (or an arm scenario) may give: far beyond
// an arm's workspace, small enough that a sampled surface or a float-stored point stays sane.
inline constexpr double kMaxSceneLength = 100.0;

Scene load_moveit_scene(const std::string& path);
Scene parse_moveit_scene(const std::string& yaml, const std::string& source);

}  // namespace replan
