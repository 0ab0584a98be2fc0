#include "replan/incremental/records_json.hpp"

#include <cmath>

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
        {"sensed", {{"first_query", q.first_sensed_query}, {"last_query", q.index},
                    {"radius", r.sensor_range}, {"pieces", q.sensed_pieces}}},
        {"planning_time", q.planning_time},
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
