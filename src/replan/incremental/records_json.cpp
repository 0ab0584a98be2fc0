#include "replan/incremental/records_json.hpp"

#include <cmath>
#include <limits>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/json_parse.hpp"
#include "replan/environments/world_file.hpp"

#ifndef REPLAN_VERSION
#define REPLAN_VERSION "unknown"
#endif

namespace replan {

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json point(const Vec2& p) { return nlohmann::json::array({p[0], p[1]}); }
nlohmann::json polyline(const Path<2>& path) {
  auto a = nlohmann::json::array();
  for (const auto& p : path) a.push_back(point(p));
  return a;
}

}  // namespace

std::string replan_version() { return REPLAN_VERSION; }

namespace {

using detail::JsonFields;
using nlohmann::json;

Vec2 point_from(const JsonFields& f, const json& j, const std::string& field) {
  f.array(j, field);
  if (j.size() != 2) f.fail(field, "must be a point [x, y]");
  return {f.number(j[0], field + "[0]"), f.number(j[1], field + "[1]")};
}
Path<2> polyline_from(const JsonFields& f, const json& j, const std::string& field) {
  Path<2> p;
  f.array(j, field);
  for (std::size_t i = 0; i < j.size(); ++i)
    p.push_back(point_from(f, j[i], field + "[" + std::to_string(i) + "]"));
  return p;
}
double non_negative(const JsonFields& f, const json& j, const std::string& field) {
  const double v = f.number(j, field);
  if (v < 0.0) f.fail(field, "must not be negative");
  return v;
}
// An optional number (absent in older traces).
double optional_number(const JsonFields& f, const json& o, const char* key, const std::string& field) {
  const auto it = o.find(key);
  return it == o.end() ? 0.0 : non_negative(f, *it, JsonFields::join(field, key));
}

RunOutcome outcome_from(const JsonFields& f, const json& j, const std::string& field) {
  const std::string s = f.string(j, field);
  for (auto o :
       {RunOutcome::reached_goal, RunOutcome::planning_failed, RunOutcome::query_cap, RunOutcome::collision})
    if (to_string(o) == s) return o;
  f.fail(field, "unknown outcome '" + printable(s) + "'");
}

PlanStatus status_from(const JsonFields& f, const json& j, const std::string& field) {
  const std::string s = f.string(j, field);
  for (auto st :
       {PlanStatus::solved, PlanStatus::timeout, PlanStatus::iteration_cap, PlanStatus::invalid_start,
        PlanStatus::invalid_goal, PlanStatus::unreachable, PlanStatus::invalid_path})
    if (to_string(st) == s) return st;
  f.fail(field, "unknown status '" + printable(s) + "'");
}

// One run of a trace; `field` is where it is ("runs[3]").
RunRecord run_from(const JsonFields& f, const json& j, const std::string& field) {
  constexpr int kMaxInt = std::numeric_limits<int>::max();
  const auto name = JsonFields::join;
  auto at = [&](const json& o, const char* key, const std::string& where) -> const json& {
    return f.at(o, key, where);
  };
  RunRecord r;
  f.object(j, field);
  r.seed = f.integer<std::uint64_t>(at(j, "seed", field), name(field, "seed"));
  r.outcome = outcome_from(f, at(j, "outcome", field), name(field, "outcome"));
  r.success = f.boolean(at(j, "success", field), name(field, "success"));
  r.path_length = non_negative(f, at(j, "path_length", field), name(field, "path_length"));
  r.solution_time = non_negative(f, at(j, "solution_time", field), name(field, "solution_time"));
  r.queries = f.integer<int>(at(j, "queries", field), name(field, "queries"), 0, kMaxInt);
  r.max_overrun = f.number(at(j, "max_overrun", field), name(field, "max_overrun"));
  if (const auto it = j.find("preempted"); it != j.end())  // absent in older traces
    r.preempted = f.integer<int>(*it, name(field, "preempted"), 0, r.queries);
  r.global_path = polyline_from(f, at(j, "global_path", field), name(field, "global_path"));
  const json& records = f.array(at(j, "query_records", field), name(field, "query_records"));
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& qj = records[i];
    const std::string qf = name(field, "query_records") + "[" + std::to_string(i) + "]";
    f.object(qj, qf);
    QueryRecord q;
    q.index = f.integer<int>(at(qj, "index", qf), name(qf, "index"), 0, kMaxInt);
    if (q.index != static_cast<int>(i))
      f.fail(name(qf, "index"), "must be " + std::to_string(i) + ", its position");
    q.start = point_from(f, at(qj, "start", qf), name(qf, "start"));
    q.robot_time = non_negative(f, at(qj, "robot_time", qf), name(qf, "robot_time"));
    const json& sensed = at(qj, "sensed", qf);
    const std::string sf = name(qf, "sensed");
    q.first_sensed_query = f.integer<int>(at(sensed, "first_query", sf), name(sf, "first_query"), 0, q.index);
    r.sensor_range = f.number(at(sensed, "radius", sf), name(sf, "radius"));
    if (!(r.sensor_range > 0.0)) f.fail(name(sf, "radius"), "must be positive");
    q.sensed_pieces = f.integer<std::size_t>(at(sensed, "pieces", sf), name(sf, "pieces"));
    q.planning_time = non_negative(f, at(qj, "planning_time", qf), name(qf, "planning_time"));
    q.uncounted_time = optional_number(f, qj, "uncounted_time", qf);
    q.setup_time = optional_number(f, qj, "setup_time", qf);
    q.cpu_time = optional_number(f, qj, "cpu_time", qf);
    q.overrun = f.number(at(qj, "overrun", qf), name(qf, "overrun"));
    q.status = status_from(f, at(qj, "status", qf), name(qf, "status"));
    q.iterations = f.integer<std::uint64_t>(at(qj, "iterations", qf), name(qf, "iterations"));
    q.planned = polyline_from(f, at(qj, "planned_path", qf), name(qf, "planned_path"));
    q.followed = polyline_from(f, at(qj, "followed_path", qf), name(qf, "followed_path"));
    q.followed_length = non_negative(f, at(qj, "followed_length", qf), name(qf, "followed_length"));
    r.query_records.push_back(std::move(q));
  }
  return r;
}

}  // namespace

Trace read_trace(const std::string& path) {
  const std::string text = read_file(path);  // its error names the path already
  const std::string prefix = "trace file '" + printable(path, 1000) + "'";
  const JsonFields f{prefix};
  const json j = detail::parse_json(text, prefix);
  Trace t;
  t.config = f.object(f.at(j, "config", ""), "config");
  const std::string world_toml = f.string(f.at(t.config, "world_toml", "config"), "config.world_toml");
  try {
    t.world = parse_world_toml(world_toml, path + ":config.world_toml");
  } catch (const Error& e) {
    throw Error(prefix + ": " + e.what());
  }
  const json& runs = f.array(f.at(j, "runs", ""), "runs");
  for (std::size_t k = 0; k < runs.size(); ++k)
    t.runs.push_back(run_from(f, runs[k], "runs[" + std::to_string(k) + "]"));
  return t;
}

nlohmann::json config_json(const RunSetConfig& c) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : c.planner_params) params[k] = v;
  return {
      {"world", c.world_source},
      {"world_name", c.world.name},
      {"world_seed", c.world.seed},
      {"world_toml", world_to_toml(c.world)},
      {"planner", c.planner},
      {"planner_params", params},
      {"budget", c.options.budget},
      {"max_queries", c.options.max_queries},
      {"tau", number(c.options.tau)},
      {"robot_speed", c.options.robot_speed},
      {"sensor_range", c.options.sensor_range > 0 ? c.options.sensor_range : c.world.sensor_range},
      {"runs", c.runs},
      {"seed", c.seed},
      {"replan_version", replan_version()},
      {"realtime", c.realtime.empty() ? nlohmann::json() : nlohmann::json(c.realtime)},
  };
}

nlohmann::json summary_json(const RunSetConfig& c, const Summary& s) {
  return {
      {"config", config_json(c)},
      {"runs", s.runs},
      {"successes", s.successes},
      {"success_rate", s.success_rate},
      {"median_path_length", number(s.median_path_length)},
      {"median_solution_time", number(s.median_solution_time)},
      {"median_queries", number(s.median_queries)},
      {"total_queries", s.total_queries},
      {"median_query_time", number(s.median_query_time)},
      {"max_overrun", s.max_overrun},
      {"p99_overrun", s.p99_overrun},
      {"preempted_queries", s.preempted_queries},
      {"preempted_fraction", s.preempted_fraction},
  };
}

nlohmann::json run_json(const RunRecord& r) {
  auto queries = nlohmann::json::array();
  for (const auto& q : r.query_records) {
    queries.push_back({
        {"index", q.index},
        {"start", point(q.start)},
        {"robot_time", q.robot_time},
        {"sensed",
         {{"first_query", q.first_sensed_query},
          {"last_query", q.index},
          {"radius", r.sensor_range},
          {"pieces", q.sensed_pieces}}},
        {"planning_time", q.planning_time},
        {"uncounted_time", q.uncounted_time},
        {"setup_time", q.setup_time},
        {"overrun", q.overrun},
        {"cpu_time", q.cpu_time},
        {"status", std::string(to_string(q.status))},
        {"success", q.status == PlanStatus::solved},
        {"iterations", q.iterations},
        {"planned_path", polyline(q.planned)},
        {"planned_cost", path_length(q.planned)},
        {"followed_path", polyline(q.followed)},
        {"followed_length", q.followed_length},
    });
  }
  return {
      {"seed", r.seed},
      {"outcome", std::string(to_string(r.outcome))},
      {"success", r.success},
      {"path_length", r.path_length},
      {"solution_time", r.solution_time},
      {"queries", r.queries},
      {"max_overrun", r.max_overrun},
      {"preempted", r.preempted},
      {"global_path", polyline(r.global_path)},
      {"query_records", queries},
  };
}

nlohmann::json trace_json(const RunSetConfig& c, const std::vector<RunRecord>& runs) {
  auto a = nlohmann::json::array();
  for (const auto& r : runs) a.push_back(run_json(r));
  return {{"config", config_json(c)}, {"runs", a}};
}

// The dump of {"config": ..., "runs": [...]} piece by piece: nlohmann::json orders an object's
// keys, and its compact dump of an array is its elements' dumps joined by commas.
TraceWriter::TraceWriter(const std::string& path, const RunSetConfig& config) : file_(path) {
  file_.write("{\"config\":" + config_json(config).dump() + ",\"runs\":[");
}

void TraceWriter::add(const RunRecord& run) {
  if (!first_) file_.write(",");
  first_ = false;
  file_.write(run_json(run).dump());
}

void TraceWriter::commit() {
  file_.write("]}\n");
  file_.commit();
}

}  // namespace replan
