#pragma once
// Runs an experiment into a results database: every run not yet in the database (so
// re-running the same command resumes), optionally only one shard, one at a time or with
// --jobs N in parallel. Each finished run is committed in its own transaction.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "replan/experiments/config.hpp"
#include "replan/experiments/database.hpp"

namespace replan::experiments {

struct RunnerOptions {
  int jobs = 1;                      // parallel runs; > 1 distorts wall-clock budgets and is recorded
  Shard shard;                       // 1/1 = every run
  std::string command;               // the command line, recorded with the session
  std::ostream* progress = nullptr;  // progress output (nullptr: none)
  bool progress_bar = false;         // a redrawn bar with ETA (terminal) instead of lines
  std::string realtime;              // what --realtime obtained (realtime.hpp), recorded; "" = off
  std::vector<int> worker_cpus;      // with jobs > 1: worker j pins itself to worker_cpus[j]
};

struct RunnerResult {
  std::int64_t runs_total = 0;  // runs of the experiment
  std::int64_t runs_in_shard = 0;
  std::int64_t already_done = 0;  // found finished in the database
  std::int64_t ran = 0;
  double seconds = 0.0;
  std::int64_t queries = 0, preempted_queries = 0;  // of the runs done now
};

RunnerResult run_experiment(const ExperimentConfig& config, const std::string& db_path,
                            const RunnerOptions& options);

// The optimal costs of a finished run from the installed provider (optimal_cost.hpp): the
// world's (`world_cost`, computed by the caller once per world) and each query's, whose sensed
// view is rebuilt from the run's records exactly as the simulator built it.
RunOptima compute_optima(const World& world, const RunRecord& run,
                         const std::optional<OptimalCost>& world_cost);

}  // namespace replan::experiments
