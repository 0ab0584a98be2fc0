#pragma once
// A results database read back for reporting: the experiment's planners, worlds and budgets,
// every run's outcome and metrics, and the statistics of Sabbadini et al. per cell (planner x
// world x budget) and per world set.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "replan/environments/world.hpp"
#include "replan/experiments/statistics.hpp"

namespace replan::experiments {

struct StoredPlanner {
  std::string name, display_name, label;
  std::vector<std::pair<std::string, double>> params;
};
struct StoredWorld {
  std::string label, source, set;
  std::uint64_t world_seed = 0;
  bool representative = false;
  int runs = 0;
  double sensor_range = 0.0;
  World world;
  std::optional<double> optimal_lower;  // the world's optimal cost, when an oracle gave it
};
struct StoredSession {
  std::string started_utc, replan_version, machine, shard, command;
  int jobs = 1;
  std::string realtime;  // what --realtime obtained; "" when not asked (or an older database)
};
struct StoredRun {
  std::int64_t id = 0;
  int planner = 0, world = 0, budget = 0, run_index = 0;
  std::uint64_t seed = 0;
  std::string outcome;
  bool success = false;
  double path_length = 0.0, solution_time = 0.0, max_overrun = 0.0;
  int queries = 0;
  int jobs = 1;
  std::optional<double> optimal_lower;
  // Queries preempted (wall time above CPU time by more than half the budget); none when the
  // database predates the CPU-time records.
  std::optional<int> preempted;
};

struct Results {
  std::string db_path;
  std::string name, description, file_path, file_text, config_json, config_hash, master_seed, created_utc;
  std::vector<StoredPlanner> planners;
  std::vector<StoredWorld> worlds;
  std::vector<double> budgets;
  std::vector<StoredSession> sessions;
  std::vector<StoredRun> runs;
  std::int64_t expected_runs = 0;
  // Per query, for timing and per-query suboptimality: grouped by run position in `runs`.
  std::vector<std::vector<double>> query_times, query_overruns, query_subopt;
  std::int64_t total_queries = 0;
  // Over the runs whose CPU time was recorded (StoredRun::preempted): their queries and how
  // many of those were preempted.
  std::int64_t timed_queries = 0, preempted_queries = 0;
};

Results load_results(const std::string& db_path);

// Statistics of one planner x world x budget cell. Failed runs count as +inf in the medians.
struct CellStats {
  long runs = 0, successes = 0;
  double success_rate = 0.0;
  Interval success_ci;
  MedianEstimate path_length, solution_time, queries;
  std::optional<MedianEstimate> suboptimality;            // global path length / world optimum
  std::optional<MedianEstimate> query_suboptimality;      // over solved queries with an optimum
  std::vector<double> success_curve, curve_lo, curve_hi;  // success at query n = 1 ...
  double median_query_time = 0.0, p99_overrun = 0.0, max_overrun = 0.0;
  long timed_queries = 0, preempted_queries = 0;  // as in Results, for this cell
  std::vector<std::size_t> run_positions;         // into Results::runs, by run index
};
CellStats cell_stats(const Results& r, int planner, int world, int budget);

// Aggregates of one planner over a set of worlds at one budget (the paper's "Agg." rows).
struct SetStats {
  long runs = 0, successes = 0;
  double total_success = 0.0;
  Interval total_ci;
  MedianEstimate median_success;  // median over worlds of the per-world success rate
  // Median over worlds of this planner's rank among all planners by median path length,
  // median solution time and median queries (1 = best).
  double rank_path = 0.0, rank_time = 0.0, rank_queries = 0.0;
};
// stats[planner] for the worlds in `world_ids` at `budget`.
std::vector<SetStats> set_stats(const Results& r, const std::vector<int>& world_ids, int budget);

}  // namespace replan::experiments
