#pragma once
// The results database (SQLite). One file holds one experiment: its file and resolved
// configuration, every session that ran part of it (replan version, machine, jobs, shard),
// the planners with their parameters, the worlds (as world-file TOML), the budgets, and per
// run and per query everything needed to redraw every figure (paths, sensed discs). Each
// finished run is written in one transaction, so a killed runner leaves whole runs only.
//
// Tables (see docs/experiments.md, "Results database"): experiment, sessions, planners, planner_params,
// worlds, budgets, runs, queries, and the later additions query_setup, query_cpu, run_timing and
// session_realtime (tables of their own, so older databases still open and merge). Paths are BLOBs of
// little-endian doubles x0 y0 x1 y1 ... Optimal costs (columns optimal_cost_lower/upper) are NULL unless an
// oracle filled them.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "replan/experiments/config.hpp"
#include "replan/experiments/optimal_cost.hpp"
#include "replan/experiments/sqlite.hpp"

namespace replan::experiments {

inline constexpr int kSchemaVersion = 1;

struct SessionInfo {
  std::string replan_version;
  std::string machine;
  int jobs = 1;
  std::string shard;     // "K/N", or "" for all runs
  std::string command;   // the command line
  std::string realtime;  // what --realtime obtained (incremental/realtime.hpp); "" = not asked
};

// Optimal costs for one run, when a provider gave them: the world's and each query's.
struct RunOptima {
  std::optional<OptimalCost> world;
  std::vector<std::optional<OptimalCost>> queries;
};

class ResultsDatabase {
 public:
  // Opens (creating when absent) a database for `config`. A new database records the
  // experiment; an existing one must hold the same experiment (same configuration hash),
  // else replan::Error explains which file it holds.
  static ResultsDatabase open_for(const std::string& path, const ExperimentConfig& config);
  // Opens an existing database to read (report, export, status, a merge's source) or to
  // merge into. Reading never writes: the file is opened read-only, and immutable when no
  // process has it open (see sqlite.hpp), so a read-only copy can be read.
  static ResultsDatabase open_existing(const std::string& path, bool writable = false);
  // A new, empty database file (no experiment yet), e.g. the target of a merge.
  static ResultsDatabase create(const std::string& path);
  // Every open checks the file first: a damaged one (PRAGMA quick_check) is a replan::Error
  // "results database 'X': corrupt: ...", a row naming a missing row of another table (PRAGMA
  // foreign_key_check) one naming the table, the row and the column.

  std::int64_t start_session(const SessionInfo& info);
  std::set<std::int64_t> finished_run_ids();
  void store_run(const RunKey& key, const RunRecord& run, std::int64_t session, int jobs,
                 const RunOptima* optima);

  // The experiment row's configuration hash and resolved JSON ("" when none).
  std::string stored_hash();
  std::string stored_config_json();

  // Copies every run (and its queries and session) of `other` that this database lacks.
  // Both must hold the same experiment; an empty target takes the experiment first.
  // Returns the number of runs copied and counts duplicates in `skipped`.
  std::int64_t merge_from(const std::string& other_path, std::int64_t& skipped);

  Connection& connection() { return *db_; }

 private:
  explicit ResultsDatabase(std::unique_ptr<Connection> db) : db_(std::move(db)) {}
  void create_schema();
  void store_experiment(const ExperimentConfig& config);
  std::unique_ptr<Connection> db_;
};

// Runs `read` on `path` opened by open_existing, again (once) when the file was read as
// immutable and a process opened it for writing meanwhile.
void read_existing(const std::string& path, const std::function<void(ResultsDatabase&)>& read);

// Path polylines as flat [x0, y0, x1, y1, ...] and back.
std::vector<double> flatten(const Path<2>& path);
Path<2> unflatten(const std::vector<double>& flat);

// The machine description recorded with each session: host, kernel, CPU model, cores.
std::string machine_description();
std::string utc_now();

}  // namespace replan::experiments
