#include "replan/incremental/records_json.hpp"

#include <cmath>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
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

Vec2 point_from(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
Path<2> polyline_from(const nlohmann::json& j) {
  Path<2> p;
  for (const auto& q : j) p.push_back(point_from(q));
  return p;
}

RunOutcome outcome_from(const std::string& s) {
  for (auto o :
       {RunOutcome::reached_goal, RunOutcome::planning_failed, RunOutcome::query_cap, RunOutcome::collision})
    if (to_string(o) == s) return o;
  throw Error("unknown outcome '" + s + "'");
}

PlanStatus status_from(const std::string& s) {
  for (auto st :
       {PlanStatus::solved, PlanStatus::timeout, PlanStatus::iteration_cap, PlanStatus::invalid_start,
        PlanStatus::invalid_goal, PlanStatus::unreachable, PlanStatus::invalid_path})
    if (to_string(st) == s) return st;
  throw Error("unknown status '" + s + "'");
}

RunRecord run_from(const nlohmann::json& j) {
  RunRecord r;
  r.seed = j.at("seed").get<std::uint64_t>();
  r.outcome = outcome_from(j.at("outcome").get<std::string>());
  r.success = j.at("success").get<bool>();
  r.path_length = j.at("path_length").get<double>();
  r.solution_time = j.at("solution_time").get<double>();
  r.queries = j.at("queries").get<int>();
  r.max_overrun = j.at("max_overrun").get<double>();
  r.global_path = polyline_from(j.at("global_path"));
  for (const auto& qj : j.at("query_records")) {
    QueryRecord q;
    q.index = qj.at("index").get<int>();
    q.start = point_from(qj.at("start"));
    q.robot_time = qj.at("robot_time").get<double>();
    q.first_sensed_query = qj.at("sensed").at("first_query").get<int>();
    r.sensor_range = qj.at("sensed").at("radius").get<double>();
    q.sensed_pieces = qj.at("sensed").at("pieces").get<std::size_t>();
    q.planning_time = qj.at("planning_time").get<double>();
    q.uncounted_time = qj.value("uncounted_time", 0.0);  // absent in older traces
    q.setup_time = qj.value("setup_time", 0.0);          // absent in older traces
    q.overrun = qj.at("overrun").get<double>();
    q.status = status_from(qj.at("status").get<std::string>());
    q.iterations = qj.at("iterations").get<std::uint64_t>();
    q.planned = polyline_from(qj.at("planned_path"));
    q.followed = polyline_from(qj.at("followed_path"));
    q.followed_length = qj.at("followed_length").get<double>();
    r.query_records.push_back(std::move(q));
  }
  return r;
}

}  // namespace

Trace read_trace(const std::string& path) {
  Trace t;
  const std::string text = read_file(path);  // its error names the path already
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    t.config = j.at("config");
    t.world = parse_world_toml(t.config.at("world_toml").get<std::string>(), path + ":config.world_toml");
    for (const auto& r : j.at("runs")) t.runs.push_back(run_from(r));
  } catch (const nlohmann::json::exception& e) {
    throw Error("trace file '" + path + "': " + e.what());
  } catch (const Error& e) {
    throw Error("trace file '" + path + "': " + e.what());
  }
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
      {"global_path", polyline(r.global_path)},
      {"query_records", queries},
  };
}

nlohmann::json trace_json(const RunSetConfig& c, const std::vector<RunRecord>& runs) {
  auto a = nlohmann::json::array();
  for (const auto& r : runs) a.push_back(run_json(r));
  return {{"config", config_json(c)}, {"runs", a}};
}

}  // namespace replan
