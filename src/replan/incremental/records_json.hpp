#pragma once
// JSON forms of a run set: the summary (one object) and the trace (every run and query).
// Both carry the exact configuration, seeds and replan version that produced them.
// Infinite and undefined numbers are written as null.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/core/atomic_file.hpp"
#include "replan/environments/world.hpp"
#include "replan/incremental/summary.hpp"

namespace replan {

struct RunSetConfig {
  World world;
  std::string world_source;  // built-in name or file path
  std::string planner;
  ParamValues planner_params;  // resolved: defaults and overrides
  SimulationOptions options;
  int runs = 0;
  std::uint64_t seed = 0;  // master seed; run k uses derive_seed(seed, k)
  // What --realtime obtained (pinning, SCHED_FIFO, mlockall; realtime.hpp), "" when not asked.
  std::string realtime;
};

nlohmann::json config_json(const RunSetConfig& config);
nlohmann::json summary_json(const RunSetConfig& config, const Summary& summary);
nlohmann::json run_json(const RunRecord& run);
nlohmann::json trace_json(const RunSetConfig& config, const std::vector<RunRecord>& runs);

// trace_json(config, runs).dump() + "\n" written to `path` one run at a time, so that a run
// set of any size is traced without holding its runs: the file appears whole at commit() and
// not at all when the writer is destroyed before (core/atomic_file.hpp).
class TraceWriter {
 public:
  TraceWriter(const std::string& path, const RunSetConfig& config);
  void add(const RunRecord& run);
  void commit();

 private:
  AtomicFileWriter file_;
  bool first_ = true;
};

// A trace read back: its configuration (as written), the world it ran in and its runs.
struct Trace {
  nlohmann::json config;
  World world;
  std::vector<RunRecord> runs;
};
// Reads a trace file written by trace_json; throws replan::Error naming the file and field.
Trace read_trace(const std::string& path);

// The replan version string (project version and git commit when known at build time).
std::string replan_version();

}  // namespace replan
