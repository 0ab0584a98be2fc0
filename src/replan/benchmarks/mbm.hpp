#pragma once
// The MotionBenchMaker benchmark behind `replan bench mbm`: one arm planner on every problem
// (request + scene) under a directory, per family and overall: success, planning time
// (median, p95), path cost before and after simplification, and how many final paths collide
// when re-checked against the true scene at a finer resolution with the unpadded robot. With
// a point cloud, the planner plans against a cloud sampled from the scene's primitives (and
// padded spheres) and every path is re-checked against the true primitives.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "replan/arm/arm_planners.hpp"
#include "replan/collision/primitives.hpp"
#include "replan/planners/simplifier.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

struct MbmCloudOptions {
  double spacing = 0.02;         // surface point spacing, m
  double points_per_object = 0;  // if > 0, overrides the spacing per object
  double filter_spacing = 0.0;   // 0 = keep every point
  double fill_radius = -1.0;     // solids' insides filled for spheres >= this; < 0 = the
                                 // robot's smallest sphere, 0 = surfaces only
};

struct MbmOptions {
  std::string problems_dir;
  std::string planner = "rrt-connect";
  ParamValues params;                                        // planner parameter overrides
  double budget = 1.0;                                       // s per problem (wall clock)
  ArmCheckerParams checker = arm_planning_checker_params();  // the planner's checker
  int fine_factor = 8;                   // re-check at this many times the planner's resolution
  SimplifierParams simplifier{2, 0.25};  // applied to every solution, timed separately
  std::uint64_t seed = 1;                // problem k plans with derive_seed(seed, k)
  int repeats = 1;                       // solves per problem (same seed); time = their median
  bool fresh_planner = false;            // a new planner object per solve, its construction timed
  std::vector<std::string> families;     // empty = all
  int limit = 0;                         // > 0: at most this many problems per family
  bool point_cloud = false;
  MbmCloudOptions cloud{};
};

struct MbmProblemResult {
  std::string family, id;
  bool valid = true;           // start and goal free against the true scene
  std::string status;          // the planner's PlanStatus
  std::string invalid_reason;  // why the problem is invalid: which end, joint, pair or object
  double time_us = 0.0;        // planner solve() wall time
  double simplify_us = 0.0;
  double build_us = 0.0;  // the planning checker's construction (CAPT build included)
  double cost = 0.0, cost_simplified = 0.0;
  std::uint64_t iterations = 0;
  bool fine_invalid = false;  // the final (simplified) path at fine resolution vs what was planned against
  bool fine_invalid_raw = false;  // the same for the planner's own path
  bool true_collision = false;    // the final path vs the true primitives (point-cloud mode)
  // Point-cloud mode.
  double padding = 0.0;
  std::size_t raw_points = 0, kept_points = 0;
  double sample_us = 0.0, filter_us = 0.0;
};

struct MbmRow {
  std::string family;  // or "all"
  int problems = 0;    // valid problems
  int invalid_problems = 0;
  int solved = 0;
  double median_time_us = 0, p95_time_us = 0, max_time_us = 0;  // over solved problems
  double median_simplify_us = 0, median_build_us = 0;
  double median_cost = 0, median_cost_simplified = 0;
  int fine_invalid = 0, fine_invalid_raw = 0, true_collisions = 0;
  // Point-cloud mode.
  double median_padding = 0, median_sample_us = 0, median_filter_us = 0;
  double median_kept_points = 0;
};

struct MbmReport {
  std::vector<MbmProblemResult> problems;
  std::vector<MbmRow> rows;  // one per family, then "all"
  // The robot's load-time warnings once each, then the requests' (the first few, and how many
  // requests had any).
  std::vector<std::string> warnings;
};

// The robot plans the SRDF group `group` ("": every movable joint); each problem's model holds
// the robot's other joints at the request's start values.
MbmReport run_mbm(const RobotDescription& robot, const std::string& group, const MbmOptions& options,
                  const std::function<void(const MbmProblemResult&)>& progress = {});

std::vector<MbmRow> summarize_mbm(const std::vector<MbmProblemResult>& problems);
std::string mbm_markdown(const MbmReport& report, const MbmOptions& options);

// True when every segment of `path` is valid for `checker` (and the path joins start to goal).
template <int D>
bool arm_path_valid(const ArmChecker<D>& checker, const Path<D>& path) {
  if (path.empty()) return false;
  if (path.size() == 1) return checker.state_valid(path[0]);
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!checker.motion_valid(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace replan
