#pragma once
// An experiment: planners (with parameters) x worlds x planning budgets x runs, a master seed
// and the simulation options, read from a TOML file. Every default lives in ExperimentConfig
// below; a file states only what differs. Format (see docs/experiments.md):
//
//   name = "wall-gap-quick"          # default: the file's stem
//   description = "..."              # optional
//   seed = 1                         # master seed; run k uses derive_seed(seed, k)
//   runs = 100                       # runs per planner x world x budget (a world may override)
//   budgets = [0.1, 0.05]            # planning budget per query, seconds
//   max_queries = 1000               # a run that needs more queries fails
//   sensor_range = 0.1               # overrides every world's own sensor range
//   tau = inf                        # retrospective horizon, robot seconds
//   robot_speed = 1.0
//   max_total_runs = 20000000        # allow more runs than kDefaultMaxTotalRuns
//   [[planners]]
//   name = "RRT-Connect"             # catalog name (rrt-connect) or display name
//   label = "RRT-Connect r=0.2"      # optional: column heading (default: display name)
//   params = { range = 0.2 }         # optional: parameter overrides
//   [[worlds]]
//   world = "random-rectangles"      # built-in name, or a world file (relative to this file)
//   seeds = { first = 1, count = 40 }  # random-rectangles only: array or {first, count}
//   set = "Random Rectangles (40)"   # aggregate rows over these worlds (default for > 1 seed)
//   representative = 7               # the set's example world in the main table (default first)
//   runs = 10                        # optional override
//   [report]
//   path_runs = 50                   # runs drawn in the paths figure
//   snapshot_queries = 4             # panels of the intermediate-paths figure
//
// Parsing checks every key and throws replan::Error naming the file, the line and the key.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/world.hpp"
#include "replan/incremental/simulation.hpp"

namespace replan::experiments {

// An experiment file is refused when it has more runs than this (a typo such as runs = 1e10
// would otherwise fill the disk for years); `max_total_runs = N` in the file raises the limit,
// up to kMaxTotalRunsCeiling.
inline constexpr std::int64_t kDefaultMaxTotalRuns = 10'000'000;
inline constexpr std::int64_t kMaxTotalRunsCeiling = 1'000'000'000'000'000;  // 1e15
// Sizes an experiment file may state (each list is held in memory while the experiment runs).
inline constexpr std::size_t kMaxPlanners = 1000;
inline constexpr std::size_t kMaxWorlds = 100'000;
inline constexpr std::size_t kMaxBudgets = 1000;
inline constexpr double kMaxBudgetSeconds = 3600.0;  // one planning budget (also the CLI's limit)

struct PlannerConfig {
  std::string name;    // catalog (command-line) name
  std::string label;   // table column and legend entry
  ParamValues params;  // resolved: every parameter of the planner
};

struct WorldConfig {
  std::string label;   // e.g. "wall-gap", "random-rectangles #7", a file's world name
  std::string source;  // built-in name or the world file path as resolved
  std::uint64_t world_seed = 0;
  std::string set;              // world set for aggregate rows ("" = none)
  bool representative = false;  // the set's example world
  int runs = 0;                 // runs per planner x budget
  World world;
};

struct ReportOptions {
  int path_runs = 50;
  int snapshot_queries = 4;
};

struct ExperimentConfig {
  std::string name;
  std::string description;
  std::string file_path;  // as given to the parser
  std::string file_text;  // the experiment file, verbatim
  std::uint64_t seed = 1;
  int runs = 100;
  std::vector<double> budgets{0.001};
  SimulationOptions options;  // budget is set per run from `budgets`
  std::vector<PlannerConfig> planners;
  std::vector<WorldConfig> worlds;
  ReportOptions report;
  std::int64_t max_total_runs = kDefaultMaxTotalRuns;  // more runs than this are refused
};

ExperimentConfig load_experiment_file(const std::string& path);
// `source` names the file in errors; relative world files resolve against `base_dir`.
ExperimentConfig parse_experiment_toml(const std::string& text, const std::string& source,
                                       const std::string& base_dir);
// The same with at most `max_worlds` worlds (<= kMaxWorlds): each random-rectangles world is made
// and proven solvable while parsing, so a caller with a time limit per file (the fuzz target)
// lowers the count instead.
ExperimentConfig parse_experiment_toml_with_world_limit(const std::string& text, const std::string& source,
                                                        const std::string& base_dir, std::size_t max_worlds);

// The resolved configuration as JSON (every default filled in, worlds as world-file TOML), and
// a hash of it that identifies the experiment in a results database.
nlohmann::json resolved_config_json(const ExperimentConfig& config);
std::string config_hash(const ExperimentConfig& config);
// 64-bit FNV-1a of `text` as 16 hex digits (configuration hashes).
std::string fnv1a_hex(const std::string& text);

// Finds a catalog planner by command-line name or display name. A planner of Sabbadini et al.
// that is not in this build gets "planner 'EIT*' is not available in this build yet
// (available: ...)"; anything else "unknown planner ...".
const PlannerSpec& find_planner_by_any_name(const std::string& name);

// One run of the experiment. Runs are numbered in the order budget, world, run index,
// planner, so a partial (or sharded) experiment covers all planners evenly.
struct RunKey {
  std::int64_t id = 0;  // ordinal in that order; the database's run id
  int planner = 0;
  int world = 0;
  int budget = 0;
  int run = 0;             // run index within its planner x world x budget cell
  std::uint64_t seed = 0;  // derive_seed(master, run): the same for every planner, world, budget
};

// The number of runs: budgets x (the sum over worlds of runs x planners), computed without
// overflow; throws replan::Error when it exceeds config.max_total_runs (or int64).
std::int64_t total_runs(const ExperimentConfig& config);

// The runs of an experiment by id, computed arithmetically (a prefix sum per world), so that no
// list of every run is ever held: RunIndex(c).key(id) for 0 <= id < size().
class RunIndex {
 public:
  explicit RunIndex(const ExperimentConfig& config);  // throws like total_runs
  std::int64_t size() const { return total_; }
  RunKey key(std::int64_t id) const;  // throws std::out_of_range outside [0, size())

 private:
  std::uint64_t seed_ = 0;
  std::int64_t planners_ = 0;
  std::int64_t per_budget_ = 0;  // runs of one budget: sum over worlds of runs x planners
  std::int64_t total_ = 0;
  std::vector<std::int64_t> world_first_;  // offset of each world's first run within a budget
};

// "K/N" with 1 <= K <= N: throws replan::Error otherwise. Shard K holds the runs whose id
// satisfies id % N == K - 1.
struct Shard {
  int index = 1;
  int count = 1;
};
Shard parse_shard(const std::string& text);
bool in_shard(std::int64_t run_id, const Shard& shard);
bool in_shard(const RunKey& run, const Shard& shard);

}  // namespace replan::experiments
