#pragma once
// An arm replanning scenario: the robot at a table, a start and a goal
// configuration, known static geometry (the table), and obstacles moving on trajectories the
// planner is never told. Only the simulator (the world, the camera, the audit) evaluates
// `scene_at(t)`; the planner sees the camera's cloud.
#include <cstdint>
#include <string>
#include <vector>

#include "replan/arm/depth_camera.hpp"
#include "replan/collision/primitives.hpp"

namespace replan {

enum class ObstacleShape { sphere, box, cylinder };

// A piecewise-linear path through (time, centre) keyframes; before the first keyframe the
// obstacle waits at it, after the last one it stays there.
struct WaypointMotion {
  std::vector<double> times;  // strictly increasing, s
  std::vector<Vec3> centres;
};

// A pendulum: the centre hangs `length` below `pivot` and swings about the horizontal `axis`
// through it: angle(t) = amplitude * sin(2 pi t / period + phase).
struct SwingMotion {
  Vec3 pivot{};
  Vec3 axis{{1, 0, 0}};
  double length = 0.5;
  double amplitude = 0.5;  // rad
  double period = 3.0;     // s
  double phase = 0.0;      // rad
};

struct MovingObstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::box;
  Vec3 half_extents{{0.1, 0.1, 0.1}};  // box
  double radius = 0.1;                 // sphere, cylinder
  double half_height = 0.1;            // cylinder (axis = the local z axis)
  Mat3 rotation;                       // fixed orientation
  bool swings = false;                 // false: waypoints; true: swing
  WaypointMotion waypoints;
  SwingMotion swing;

  Vec3 centre_at(double t) const;
  double max_speed() const;  // m/s of the centre (the shapes do not turn)
  // Distance from the centre to the farthest point of the shape.
  double extent() const;
};

// A known, static primitive (the table): part of the planner's map and of the truth.
struct StaticObstacle {
  std::string name;
  BoxObstacle box;
};

struct ArmScenario {
  std::string name;
  std::string source;               // "built-in" or the file it was read from
  std::vector<double> start, goal;  // joint values, the robot's joint order
  double duration = 10.0;           // s: a run that has not reached the goal by then fails
  std::vector<StaticObstacle> statics;
  std::vector<MovingObstacle> obstacles;
  DepthCameraParams camera;

  // The true obstacle geometry at time t: statics and moving obstacles as primitives.
  Scene scene_at(double t) const;
  // Only the static obstacles (the planner's known map).
  Scene static_scene() const;
  double max_obstacle_speed() const;
};

// Random changes for seeded variations: every moving obstacle's keyframe times are shifted by
// one draw in [-time_shift, time_shift] (the swing's phase by the same fraction of its
// period), its path is moved by a draw in [-offset, offset]^3, its speed scaled by a draw in
// [1 - speed_scale, 1 + speed_scale] (keyframes spaced out or closer; swing period), and its
// size by [1 - size_scale, 1 + size_scale]; start and goal joints by [-joints, joints] rad
// (kept within limits and free of the table by the caller's check).
struct ScenarioVariation {
  double time_shift = 0.0;
  double offset = 0.0;
  double speed_scale = 0.0;
  double size_scale = 0.0;
  double joints = 0.0;
};

struct ScenarioSpec {
  ArmScenario nominal;
  ScenarioVariation variation;
};

// Variation `seed` of the scenario (seed 0: the nominal scenario, unchanged).
ArmScenario vary_scenario(const ScenarioSpec& spec, std::uint64_t seed);

// box-crossing, swinging-sphere, blocking-box.
const std::vector<std::string>& builtin_scenario_names();
// Throws replan::Error listing the built-in names when `name` is not one.
ScenarioSpec builtin_scenario(const std::string& name);

// A scenario file's bounds: durations, keyframe times (in magnitude), swing periods and time
// shifts are at most kMaxScenarioSeconds; periods at least kMinSwingPeriod; obstacles move at
// most kMaxObstacleSpeed; positions and sizes are at most kMaxSceneLength
// (collision/scene_yaml.hpp), joint values kMaxRobotValue (robots/robot_model.hpp).
inline constexpr double kMaxScenarioSeconds = 3600.0;
inline constexpr double kMinSwingPeriod = 1e-3;     // s
inline constexpr double kMaxObstacleSpeed = 100.0;  // m/s

// A built-in name, or a scenario YAML file (see docs/arm-replanning.md). Errors name the
// file, the line, the field and the problem; keys appear once per map.
ScenarioSpec load_scenario(const std::string& name_or_path);
ScenarioSpec parse_scenario_yaml(const std::string& yaml, const std::string& source);

}  // namespace replan
