#pragma once
// Arm replanning experiments: scenarios x planners x budgets x seeds of run_arm_replanning,
// from a TOML file, into a results database (SQLite, in the form of the 2D experiments' databases:
// the experiment's file and resolved configuration, the sessions that ran it, one row per
// finished run with every metric and its per-cycle times). Format (docs/arm-replanning.md):
//
//   name = "arm-replanning"              # default: the file's stem
//   description = "..."
//   scenarios = ["box-crossing", "my-scene.yaml"]   # built-in names or files (relative to this file)
//   seeds = { first = 1, count = 100 }   # variation k of each scenario, run seed k
//   budgets = [0.005]                    # planning budget per cycle, s
//   [[planners]]
//   name = "aorrtc"                      # arm catalog name
//   label = "AORRTC"                     # optional column heading
//   params = { range = 1.0 }             # optional planner parameter overrides
//   [replanning]                         # optional: any ArmReplanningParams field by name
//   control_period = 0.02
//
// A run is stored in one transaction once it has finished, so an interrupted experiment
// resumes where it stopped; a database holds one experiment (its configuration hash), and
// shards of it may run into one database at once.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/arm/replanning.hpp"
#include "replan/experiments/config.hpp"

namespace replan {

struct ArmExperimentPlanner {
  std::string name, label;
  ParamValues params;  // overrides as written
};

struct ArmExperimentConfig {
  std::string name, description, file_path, file_text;
  std::vector<std::string> scenarios;  // built-in names or resolved file paths
  std::vector<ArmExperimentPlanner> planners;
  std::vector<double> budgets{0.005};
  std::uint64_t first_seed = 1;
  int seeds = 100;
  ArmReplanningParams replanning;  // planner, budget and planner params are set per run
};

// Throws replan::Error naming the file, the line and the key.
ArmExperimentConfig parse_arm_experiment_toml(const std::string& text, const std::string& source,
                                              const std::string& base_dir);
ArmExperimentConfig load_arm_experiment(const std::string& path);

// What identifies the experiment (scenarios, planners, budgets, seeds, replanning parameters).
nlohmann::json arm_experiment_identity(const ArmExperimentConfig& c);

struct ArmRunKey {
  std::size_t scenario = 0, planner = 0, budget = 0;
  std::uint64_t seed = 0;
};

// The runs in the order scenario, budget, seed, planner (so that a partial experiment covers
// the planners evenly), computed from their index: no list of every run is held.
// ArmRunIndex(c).key(i) for 0 <= i < size().
class ArmRunIndex {
 public:
  explicit ArmRunIndex(const ArmExperimentConfig& c);  // throws replan::Error when size() overflows
  std::size_t size() const { return total_; }
  ArmRunKey key(std::size_t index) const;  // throws std::out_of_range outside [0, size())

 private:
  std::size_t planners_ = 0, seeds_ = 0, budgets_ = 0, total_ = 0;
  std::uint64_t first_seed_ = 0;
};

struct ArmExperimentProgress {
  std::size_t total = 0, already_done = 0, ran = 0;
};

// Runs every run of the shard (run i when i % N == K - 1; all of them by default) that the
// database at db_path lacks (creating it when absent), at most max_runs of them when
// max_runs >= 0, printing one line per run to `log` unless quiet. Shards may write into one
// database at the same time (WAL, busy timeout, retried transactions); progress counts the
// shard's runs.
ArmExperimentProgress run_arm_experiment(const ArmExperimentConfig& c, const std::string& db_path,
                                         const RobotModel& robot, const std::string& command,
                                         std::ostream& log, bool quiet, long max_runs = -1,
                                         const experiments::Shard& shard = {});

// The report, rebuilt from the database alone: per scenario, the planners side by side.
std::string arm_report_markdown(const std::string& db_path);

}  // namespace replan
