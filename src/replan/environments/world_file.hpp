#pragma once
// Worlds as TOML files. Format (every key but `rectangles`, `name` and `velocity` required):
//
//   name = "my-world"
//   bounds = { lo = [-1.0, -1.0], hi = [1.0, 1.0] }
//   start = [-0.1, -0.1]
//   goal = [0.4, 0.4]
//   sensor_range = 0.1
//   [[rectangles]]                # one table per axis-aligned rectangle
//   lo = [0.0, 0.0]
//   hi = [0.1, 0.2]
//   velocity = [0.0, 0.0]         # optional, units per second of robot time
//
// Loading validates everything and throws replan::Error naming the file, the field and the
// problem: unknown keys, wrong types, numbers outside the scale below, empty rectangles, start
// or goal outside the bounds or inside an obstacle, and a goal that no collision-free path
// reaches.
#include <string>

#include "replan/environments/world.hpp"

namespace replan {

World load_world_file(const std::string& path);
World parse_world_toml(const std::string& text, const std::string& source_name);
std::string world_to_toml(const World& world);

// The scale a world must keep to, so that the planners' arithmetic (squared distances, OMPL's
// state space, sensed discs) stays finite and meaningful. validate_world checks them, for world
// files, generated worlds and the Python module's World.from_arrays alike.
inline constexpr double kWorldMaxCoordinate = 1e6;  // |x| of every bound, corner, start and goal
inline constexpr double kWorldMinExtent = 1e-6;     // hi - lo of the bounds and of each rectangle
inline constexpr double kWorldMinSensorRange = 1e-6;
inline constexpr double kWorldMaxSensorRange = 1e7;  // more than the diagonal of any world
inline constexpr double kWorldMaxSpeed = 1e6;        // |v| of each obstacle velocity component
// The robot's speed (replan run --robot-speed, an experiment's robot_speed) on the same scale.
inline constexpr double kMinRobotSpeed = 1e-6;
inline constexpr double kMaxRobotSpeed = 1e6;

// Checks a world's consistency (used for files and generated worlds alike). Errors read
// "<context>: field '<field>': <problem>", e.g. context "world file 'my.toml'".
void validate_world(const World& world, const std::string& context);

}  // namespace replan
