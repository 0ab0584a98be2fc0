#include "replan/experiments/arm_experiment.hpp"

#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <toml++/toml.h>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/toml_parse.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/internal/toml_reader.hpp"
#include "replan/experiments/sqlite.hpp"
#include "replan/incremental/records_json.hpp"
#include "replan/viewer/trace_json.hpp"

namespace replan {

using experiments::Connection;
using experiments::Statement;
using experiments::TomlReader;

namespace {

std::string resolve_scenario(const std::string& text, const std::string& base_dir) {
  const bool is_file =
      text.find('/') != std::string::npos || text.ends_with(".yaml") || text.ends_with(".yml");
  if (!is_file || std::filesystem::path(text).is_absolute() || base_dir.empty()) return text;
  return (std::filesystem::path(base_dir) / text).lexically_normal().string();
}

void parse_planner(const TomlReader& r, const toml::table& t, const std::string& key,
                   ArmExperimentConfig& c) {
  r.only_keys(t, {"name", "label", "params"}, key + ".");
  const toml::node* name = t.get("name");
  if (name == nullptr) r.fail(t, key + ".name", "missing");
  ArmExperimentPlanner p;
  p.name = r.string(*name, key + ".name");
  p.label = p.name;
  if (const toml::node* l = t.get("label")) p.label = r.string(*l, key + ".label");
  const PlannerSpec* spec = nullptr;
  try {
    spec = &find_arm_planner(p.name);
  } catch (const Error& e) {
    r.fail(t, key, e.what());
  }
  if (const toml::node* params = t.get("params"))
    p.params = r.planner_params(*params, key + ".params", *spec);
  for (const ArmExperimentPlanner& other : c.planners)
    if (other.label == p.label)
      r.fail(t, key + ".label", "'" + printable(p.label) + "' is used twice (give each a label)");
  c.planners.push_back(std::move(p));
}

}  // namespace

ArmExperimentConfig parse_arm_experiment_toml(const std::string& text, const std::string& source,
                                              const std::string& base_dir) {
  const TomlReader r{source};
  const toml::table root = detail::parse_toml(text, source, "experiment file");
  r.only_keys(root, {"name", "description", "scenarios", "seeds", "budgets", "planners", "replanning"}, "");
  ArmExperimentConfig c;
  c.file_path = source;
  c.file_text = text;
  c.name = std::filesystem::path(source).stem().string();
  if (auto n = root.get("name")) c.name = r.string(*n, "name");
  if (auto n = root.get("description")) c.description = r.string(*n, "description");

  const toml::node* sn = root.get("scenarios");
  if (sn == nullptr) r.fail(root, "scenarios", "missing (e.g. scenarios = [\"box-crossing\"])");
  const toml::array& sa = r.array(*sn, "scenarios");
  if (sa.empty()) r.fail(*sn, "scenarios", "must list at least one scenario");
  if (sa.size() > experiments::kMaxWorlds)
    r.fail(*sn, "scenarios", "more than " + std::to_string(experiments::kMaxWorlds) + " scenarios");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    const std::string s = resolve_scenario(r.string(*sa.get(i), key), base_dir);
    try {
      (void)load_scenario(s);
    } catch (const Error& e) {
      r.fail(*sa.get(i), key, e.what());
    }
    if (!seen.insert(s).second) r.fail(*sa.get(i), key, "listed twice");
    c.scenarios.push_back(s);
  }

  if (auto n = root.get("seeds")) {
    const toml::table& t = r.table(*n, "seeds");
    r.only_keys(t, {"first", "count"}, "seeds.");
    if (auto f = t.get("first"))
      c.first_seed = static_cast<std::uint64_t>(r.integer(*f, "seeds.first", 0, INT32_MAX));
    if (auto k = t.get("count")) c.seeds = static_cast<int>(r.integer(*k, "seeds.count", 1, 1000000));
  }
  if (auto n = root.get("budgets"))
    c.budgets = r.distinct_positives(*n, "budgets", "budget", experiments::kMaxBudgetSeconds,
                                     experiments::kMaxBudgets);

  const toml::node* pn = root.get("planners");
  if (pn == nullptr) r.fail(root, "planners", "missing (e.g. [[planners]] name = \"aorrtc\")");
  const toml::array& pa = r.array(*pn, "planners");
  if (pa.empty()) r.fail(*pn, "planners", "must list at least one planner");
  if (pa.size() > experiments::kMaxPlanners)
    r.fail(*pn, "planners", "more than " + std::to_string(experiments::kMaxPlanners) + " planners");
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const std::string key = "planners[" + std::to_string(i) + "]";
    parse_planner(r, r.table(*pa.get(i), key), key, c);
  }

  if (auto n = root.get("replanning"))
    for (const auto& [k, v] : r.table(*n, "replanning")) {
      const std::string key = "replanning." + std::string(k.str());
      const double value = v.is_boolean() ? (*v.value<bool>() ? 1.0 : 0.0) : r.number(v, key);
      try {
        set_replanning_param(c.replanning, std::string(k.str()), value, "experiment file '" + source + "'");
      } catch (const Error& e) {
        r.fail(v, key, e.what());
      }
    }
  // Runs are found by index, never listed, but every run is a database row with its per-cycle
  // times and a resumed experiment reads the keys of the finished ones: refuse a size (a typo
  // such as count = 1e9) that would fill the disk and that set, or run for years. (double: the
  // product of four counts cannot overflow.)
  const double runs = static_cast<double>(c.scenarios.size()) * static_cast<double>(c.budgets.size()) *
                      static_cast<double>(c.seeds) * static_cast<double>(c.planners.size());
  if (runs > static_cast<double>(experiments::kDefaultMaxTotalRuns)) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(0) << "the experiment has " << runs
      << " runs (scenarios x budgets x "
      << "seeds.count x planners), more than the " << experiments::kDefaultMaxTotalRuns
      << " an arm experiment may have";
    r.fail(root.get("seeds") ? root.get("seeds")->source() : root.source(), "seeds.count", s.str());
  }
  return c;
}

ArmExperimentConfig load_arm_experiment(const std::string& path) {
  const std::string text = read_file(path);  // its error names the path and the reason
  return parse_arm_experiment_toml(text, path, std::filesystem::path(path).parent_path().string());
}

nlohmann::json arm_experiment_identity(const ArmExperimentConfig& c) {
  nlohmann::json planners = nlohmann::json::array();
  for (const ArmExperimentPlanner& p : c.planners) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : p.params) params[k] = v;
    planners.push_back({{"name", p.name}, {"label", p.label}, {"params", params}});
  }
  nlohmann::json replanning = arm_params_json(c.replanning);
  for (const char* per_run : {"planner", "planner_params", "planning_budget"}) replanning.erase(per_run);
  nlohmann::json scenarios = nlohmann::json::array();
  for (const std::string& s : c.scenarios)
    scenarios.push_back(
        {{"scenario", s},
         {"definition", experiments::fnv1a_hex(scenario_spec_json(load_scenario(s)).dump())}});
  return {{"kind", "arm-replanning"}, {"scenarios", scenarios},     {"planners", planners},
          {"budgets", c.budgets},     {"first_seed", c.first_seed}, {"seeds", c.seeds},
          {"replanning", replanning}};
}

ArmRunIndex::ArmRunIndex(const ArmExperimentConfig& c)
    : planners_(c.planners.size()),
      seeds_(c.seeds > 0 ? static_cast<std::size_t>(c.seeds) : 0),
      budgets_(c.budgets.size()),
      first_seed_(c.first_seed) {
  std::size_t n = c.scenarios.size();
  for (const std::size_t f : {budgets_, seeds_, planners_})
    if (__builtin_mul_overflow(n, f, &n)) throw Error("arm experiment: too many runs to count");
  total_ = n;
}

ArmRunKey ArmRunIndex::key(std::size_t index) const {
  if (index >= total_)
    throw std::out_of_range("arm run " + std::to_string(index) + " of " + std::to_string(total_));
  // index = ((scenario * budgets + budget) * seeds + k) * planners + planner
  ArmRunKey k;
  k.planner = index % planners_;
  index /= planners_;
  k.seed = first_seed_ + static_cast<std::uint64_t>(index % seeds_);
  index /= seeds_;
  k.budget = index % budgets_;
  k.scenario = index / budgets_;
  return k;
}

namespace {

constexpr const char* kArmSchema = R"sql(
CREATE TABLE IF NOT EXISTS arm_experiment (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL, description TEXT NOT NULL, file_path TEXT NOT NULL, file_text TEXT NOT NULL,
  config_json TEXT NOT NULL, config_hash TEXT NOT NULL, created_utc TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
  id INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, replan_version TEXT NOT NULL,
  machine TEXT NOT NULL, jobs INTEGER NOT NULL, shard TEXT NOT NULL, command TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS arm_runs (
  id INTEGER PRIMARY KEY,
  scenario TEXT NOT NULL, planner TEXT NOT NULL, label TEXT NOT NULL, budget REAL NOT NULL,
  seed INTEGER NOT NULL, reached_goal INTEGER NOT NULL, collisions INTEGER NOT NULL,
  time_to_goal REAL NOT NULL, stopped_time REAL NOT NULL, path_length REAL NOT NULL,
  planning_p50 REAL NOT NULL, planning_p99 REAL NOT NULL, cycle_p50 REAL NOT NULL,
  cycle_p99 REAL NOT NULL, cycle_max REAL NOT NULL, capt_p50 REAL NOT NULL,
  min_clearance REAL NOT NULL, cycles INTEGER NOT NULL, failed_plans INTEGER NOT NULL,
  cycle_times BLOB NOT NULL, plan_times BLOB NOT NULL, summary_json TEXT NOT NULL,
  session_id INTEGER NOT NULL REFERENCES sessions(id), finished_utc TEXT NOT NULL,
  UNIQUE (scenario, label, budget, seed));
)sql";

std::string scenario_label(const std::string& s) { return std::filesystem::path(s).stem().string(); }

// Opens or creates the database and checks that it holds this experiment. Shards may do so
// on one new file at the same moment: the journal-mode switch is retried (SQLite returns
// SQLITE_BUSY at once there), and the schema and the experiment row are made in one
// BEGIN IMMEDIATE transaction, so that exactly one of them creates them.
std::unique_ptr<Connection> open_arm_db(const ArmExperimentConfig& c, const std::string& path) {
  auto db = std::make_unique<Connection>(path, Connection::Mode::read_write_create);
  db->exec_retrying("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;");
  const std::string identity = arm_experiment_identity(c).dump();
  const std::string hash = experiments::fnv1a_hex(identity);
  experiments::Transaction tx(*db);
  db->exec(kArmSchema);
  {
    Statement q(*db, "SELECT config_hash, file_path FROM arm_experiment WHERE id = 1");
    if (q.step()) {
      if (q.text(0) != hash)
        throw Error("results database '" + path + "' holds another arm experiment (from '" + q.text(1) +
                    "', configuration hash " + q.text(0) + ", this file's is " + hash +
                    "): give another --db, or delete it to start again");
    } else {
      Statement ins(*db, "INSERT INTO arm_experiment VALUES (1, ?, ?, ?, ?, ?, ?, ?)");
      ins.bind(1, c.name).bind(2, c.description).bind(3, c.file_path).bind(4, c.file_text).bind(5, identity);
      ins.bind(6, hash).bind(7, experiments::utc_now()).run();
    }
  }
  tx.commit();
  return db;
}

}  // namespace

ArmExperimentProgress run_arm_experiment(const ArmExperimentConfig& c, const std::string& db_path,
                                         const RobotModel& robot, const std::string& command,
                                         std::ostream& log, bool quiet, long max_runs,
                                         const experiments::Shard& shard) {
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw Error("option '--shard': must be K/N with 1 <= K <= N");
  const ArmRunIndex runs(c);
  std::unique_ptr<Connection> db = open_arm_db(c, db_path);
  std::set<std::tuple<std::string, std::string, double, std::int64_t>> done;
  {
    Statement q(*db, "SELECT scenario, label, budget, seed FROM arm_runs");
    while (q.step()) done.insert({q.text(0), q.text(1), q.real(2), q.integer(3)});
  }
  std::int64_t session_id = 0;
  {
    experiments::Transaction tx(*db);
    Statement session(*db,
                      "INSERT INTO sessions (started_utc, replan_version, machine, jobs, shard, command) "
                      "VALUES (?, ?, ?, 1, ?, ?)");
    session.bind(1, experiments::utc_now())
        .bind(2, replan_version())
        .bind(3, experiments::machine_description());
    session
        .bind(4, shard.count > 1 ? std::to_string(shard.index) + "/" + std::to_string(shard.count)
                                 : std::string())
        .bind(5, command)
        .run();
    session_id = db->last_insert_rowid();
    tx.commit();
  }

  std::vector<ScenarioSpec> specs;
  for (const std::string& s : c.scenarios) specs.push_back(load_scenario(s));
  const auto first = static_cast<std::size_t>(shard.index - 1), step = static_cast<std::size_t>(shard.count);
  ArmExperimentProgress progress;
  progress.total = first < runs.size() ? (runs.size() - 1 - first) / step + 1 : 0;
  Statement ins(*db,
                "INSERT INTO arm_runs (scenario, planner, label, budget, seed, reached_goal, collisions, "
                "time_to_goal, stopped_time, path_length, planning_p50, planning_p99, cycle_p50, cycle_p99, "
                "cycle_max, capt_p50, min_clearance, cycles, failed_plans, cycle_times, plan_times, "
                "summary_json, session_id, finished_utc) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t i = first; i < runs.size(); i += step) {
    const ArmRunKey k = runs.key(i);
    const std::string scenario = scenario_label(c.scenarios[k.scenario]);
    const ArmExperimentPlanner& planner = c.planners[k.planner];
    const double budget = c.budgets[k.budget];
    if (done.count({scenario, planner.label, budget, static_cast<std::int64_t>(k.seed)})) {
      ++progress.already_done;
      continue;
    }
    if (max_runs >= 0 && static_cast<long>(progress.ran) >= max_runs) break;
    ArmReplanningParams p = c.replanning;
    p.planner = planner.name;
    p.planner_params = planner.params;
    p.planning_budget = budget;
    const ArmScenario varied = vary_scenario(specs[k.scenario], k.seed);
    const ArmRunResult r = run_arm_replanning(robot, varied, p, k.seed);
    std::vector<double> cycle_times, plan_times;
    for (const ArmCycle& cy : r.cycle_log) {
      cycle_times.push_back(cy.cycle_seconds);
      if (cy.planned) plan_times.push_back(cy.plan_seconds);
    }
    // BEGIN IMMEDIATE, retried: another shard may be committing its run.
    experiments::Transaction tx(*db);
    ins.bind(1, scenario).bind(2, planner.name).bind(3, planner.label).bind(4, budget);
    ins.bind(5, static_cast<std::int64_t>(k.seed)).bind(6, r.reached_goal ? 1 : 0);
    ins.bind(7, static_cast<std::int64_t>(r.audit.collisions))
        .bind(8, r.time_to_goal)
        .bind(9, r.stopped_time);
    ins.bind(10, r.path_length).bind(11, r.planning_p50).bind(12, r.planning_p99).bind(13, r.cycle_p50);
    ins.bind(14, r.cycle_p99).bind(15, r.cycle_max).bind(16, r.capt_p50).bind(17, r.audit.min_clearance);
    ins.bind(18, static_cast<std::int64_t>(r.cycles)).bind(19, static_cast<std::int64_t>(r.failed_plans));
    ins.bind_blob(20, cycle_times).bind_blob(21, plan_times).bind(22, arm_summary_json(r, p).dump());
    ins.bind(23, session_id).bind(24, experiments::utc_now()).run();
    tx.commit();
    ++progress.ran;
    if (!quiet)
      log << "[" << (i + 1) << "/" << runs.size() << "] " << scenario << " seed " << k.seed << " "
          << planner.label << ": " << (r.reached_goal ? "reached" : "not reached") << " in " << r.time_to_goal
          << " s, stopped " << r.stopped_time << " s, " << r.audit.collisions << " collisions, cycle p99 "
          << 1e3 * r.cycle_p99 << " ms\n";
  }
  return progress;
}

}  // namespace replan
