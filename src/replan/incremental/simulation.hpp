#pragma once
// The incremental planning loop of Sabbadini et al. (Algorithm 1). The robot knows the obstacles
// inside the union of the sensor discs B(r_s, x_j) centred at its replanning points (only
// those sensed within the retrospective horizon tau of robot time); unsensed space is free.
// Each query plans from x_i to the goal with a fresh (cleared) planner and the budget (RRT^X
// alone keeps its graph between the queries of a run: begin_run() starts each run); the
// robot follows the path until it first leaves B(r_s, x_i) or reaches the goal, senses there,
// and plans again. A failed query fails the run; so does reaching the query cap.
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "replan/environments/world.hpp"
#include "replan/incremental/query_planner.hpp"

namespace replan {

struct SimulationOptions {
  double budget = 0.001;                                 // planning budget per query, seconds of wall time
  int max_queries = 1000;                                // a run that needs more queries fails
  double tau = std::numeric_limits<double>::infinity();  // retrospective horizon (robot s)
  double robot_speed = 1.0;                              // robot speed, units per second of robot time
  double sensor_range = 0.0;                             // 0 = the world's own sensor range
  bool record_queries = true;                            // keep per-query records (paths) for traces
};

// Validates options; throws replan::Error naming the bad option.
void validate(const SimulationOptions& options);

struct QueryRecord {
  int index = 0;
  Vec2 start{};
  double robot_time = 0.0;     // robot time when the query was posed
  int first_sensed_query = 0;  // the sensed area is the discs of queries [first, index]
  std::size_t sensed_pieces = 0;
  double planning_time = 0.0;   // wall time of the planner call, seconds, less uncounted_time
  double uncounted_time = 0.0;  // planner time the budget does not count (RRT^X change detection)
  double setup_time = 0.0;      // the part of planning_time spent on set-up (OMPL bridge; else 0)
  double overrun = 0.0;         // planning_time - budget when positive
  // The calling thread's CPU time during the same call, less uncounted_time: far below
  // planning_time when the thread waited for a core rather than computed (see is_preempted).
  double cpu_time = 0.0;
  PlanStatus status = PlanStatus::timeout;
  std::uint64_t iterations = 0;
  Path<2> planned;   // empty unless solved
  Path<2> followed;  // the part executed, planned[0] ... x_{i+1}
  double followed_length = 0.0;
};

enum class RunOutcome { reached_goal, planning_failed, query_cap, collision };
constexpr std::string_view to_string(RunOutcome o) {
  switch (o) {
    case RunOutcome::reached_goal:
      return "reached_goal";
    case RunOutcome::planning_failed:
      return "planning_failed";
    case RunOutcome::query_cap:
      return "query_cap";
    case RunOutcome::collision:
      return "collision";
  }
  return "unknown";
}

// A query is preempted when its wall time exceeds its CPU time by more than half the budget:
// the machine took the core away, so its timing measures the load, not the planner.
constexpr double kPreemptedFraction = 0.5;
constexpr bool is_preempted(double planning_time, double cpu_time, double budget) {
  return planning_time - cpu_time > kPreemptedFraction * budget;
}

struct RunRecord {
  std::uint64_t seed = 0;
  RunOutcome outcome = RunOutcome::planning_failed;
  bool success = false;
  double path_length = 0.0;    // global path length: sum of the followed parts
  double solution_time = 0.0;  // global solution time: sum of the planning times
  int queries = 0;
  double max_overrun = 0.0;
  int preempted = 0;  // queries that were preempted (is_preempted)
  double sensor_range = 0.0;
  Path<2> global_path;  // concatenation of the followed parts
  std::vector<QueryRecord> query_records;
};

RunRecord simulate_run(const World& world, QueryPlanner2D& planner, const SimulationOptions& options,
                       std::uint64_t seed);

// Follows `path` from its start until it first leaves the closed disc or reaches its end.
// Writes the followed polyline to `followed`; returns true when the end was reached.
bool follow_until_exit(const Path<2>& path, const Disc& disc, Path<2>& followed);

}  // namespace replan
