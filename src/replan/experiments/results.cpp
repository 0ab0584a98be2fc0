#include "replan/experiments/results.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "replan/core/error.hpp"
#include "replan/core/statistics.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/database.hpp"

namespace replan::experiments {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::optional<double> opt(const Statement& s, int col) {
  if (s.is_null(col)) return std::nullopt;
  return s.real(col);
}
}  // namespace

Results load_results(const std::string& db_path) {
  ResultsDatabase db = ResultsDatabase::open_existing(db_path);
  Connection& c = db.connection();
  Results r;
  r.db_path = db_path;
  {
    auto s = c.prepare(
        "SELECT name, description, file_path, file_text, config_json, config_hash, "
        "master_seed, created_utc FROM experiment");
    s.step();
    r.name = s.text(0);
    r.description = s.text(1);
    r.file_path = s.text(2);
    r.file_text = s.text(3);
    r.config_json = s.text(4);
    r.config_hash = s.text(5);
    r.master_seed = s.text(6);
    r.created_utc = s.text(7);
  }
  {
    auto s = c.prepare("SELECT id, name, display_name, label FROM planners ORDER BY id");
    while (s.step()) r.planners.push_back({s.text(1), s.text(2), s.text(3), {}});
    auto p = c.prepare("SELECT planner_id, name, value FROM planner_params ORDER BY planner_id, name");
    while (p.step())
      r.planners.at(static_cast<std::size_t>(p.integer(0))).params.emplace_back(p.text(1), p.real(2));
  }
  {
    auto s = c.prepare(
        "SELECT label, source, world_seed, world_set, representative, runs, sensor_range, "
        "world_toml, optimal_cost_lower FROM worlds ORDER BY id");
    while (s.step()) {
      StoredWorld w;
      w.label = s.text(0);
      w.source = s.text(1);
      w.world_seed = std::stoull(s.text(2));
      w.set = s.text(3);
      w.representative = s.integer(4) != 0;
      w.runs = static_cast<int>(s.integer(5));
      w.sensor_range = s.real(6);
      w.world = parse_world_toml(s.text(7), db_path + ": world '" + w.label + "'");
      w.optimal_lower = opt(s, 8);
      r.worlds.push_back(std::move(w));
    }
  }
  {
    auto s = c.prepare("SELECT seconds FROM budgets ORDER BY id");
    while (s.step()) r.budgets.push_back(s.real(0));
  }
  {
    auto s = c.prepare(
        "SELECT started_utc, replan_version, machine, jobs, shard, command FROM sessions ORDER BY id");
    while (s.step())
      r.sessions.push_back(
          {s.text(0), s.text(1), s.text(2), s.text(4), s.text(5), static_cast<int>(s.integer(3))});
  }
  for (const auto& w : r.worlds) r.expected_runs += static_cast<std::int64_t>(w.runs);
  r.expected_runs *= static_cast<std::int64_t>(r.planners.size() * r.budgets.size());
  std::map<std::int64_t, std::size_t> position;
  {
    auto s = c.prepare(
        "SELECT id, planner_id, world_id, budget_id, run_index, seed, outcome, success, "
        "path_length, solution_time, queries, max_overrun, jobs, optimal_cost_lower "
        "FROM runs ORDER BY id");
    while (s.step()) {
      StoredRun x;
      x.id = s.integer(0);
      x.planner = static_cast<int>(s.integer(1));
      x.world = static_cast<int>(s.integer(2));
      x.budget = static_cast<int>(s.integer(3));
      x.run_index = static_cast<int>(s.integer(4));
      x.seed = std::stoull(s.text(5));
      x.outcome = s.text(6);
      x.success = s.integer(7) != 0;
      x.path_length = s.real(8);
      x.solution_time = s.real(9);
      x.queries = static_cast<int>(s.integer(10));
      x.max_overrun = s.real(11);
      x.jobs = static_cast<int>(s.integer(12));
      x.optimal_lower = opt(s, 13);
      position[x.id] = r.runs.size();
      r.runs.push_back(x);
    }
  }
  r.query_times.resize(r.runs.size());
  r.query_overruns.resize(r.runs.size());
  r.query_subopt.resize(r.runs.size());
  {
    auto s =
        c.prepare("SELECT run_id, planning_time, overrun, planned_cost, optimal_cost_lower FROM queries");
    while (s.step()) {
      const std::size_t i = position.at(s.integer(0));
      r.query_times[i].push_back(s.real(1));
      r.query_overruns[i].push_back(s.real(2));
      if (!s.is_null(3) && !s.is_null(4) && s.real(4) > 0.0 && std::isfinite(s.real(4)))
        r.query_subopt[i].push_back(s.real(3) / s.real(4));
      ++r.total_queries;
    }
  }
  return r;
}

CellStats cell_stats(const Results& r, int planner, int world, int budget) {
  CellStats c;
  std::vector<double> lengths, times, queries, subopt, query_subopt, query_times, overruns;
  std::vector<RunProgress> progress;
  bool all_have_optimum = true;
  int max_query = 0;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const StoredRun& x = r.runs[i];
    if (x.planner != planner || x.world != world || x.budget != budget) continue;
    c.run_positions.push_back(i);
    ++c.runs;
    c.successes += x.success ? 1 : 0;
    lengths.push_back(x.success ? x.path_length : kInf);
    times.push_back(x.success ? x.solution_time : kInf);
    queries.push_back(x.success ? x.queries : kInf);
    if (x.optimal_lower && *x.optimal_lower > 0.0 && std::isfinite(*x.optimal_lower))
      subopt.push_back(x.success ? x.path_length / *x.optimal_lower : kInf);
    else
      all_have_optimum = false;
    // A query-capped run solved all its queries and fails after the last one.
    const int failed_at = x.outcome == "query_cap" ? x.queries + 1 : x.queries;
    progress.push_back({x.success, failed_at});
    max_query = std::max(max_query, x.success ? x.queries : failed_at);
    query_subopt.insert(query_subopt.end(), r.query_subopt[i].begin(), r.query_subopt[i].end());
    query_times.insert(query_times.end(), r.query_times[i].begin(), r.query_times[i].end());
    overruns.insert(overruns.end(), r.query_overruns[i].begin(), r.query_overruns[i].end());
    c.max_overrun = std::max(c.max_overrun, x.max_overrun);
  }
  if (c.runs > 0) c.success_rate = static_cast<double>(c.successes) / static_cast<double>(c.runs);
  c.success_ci = clopper_pearson(c.successes, c.runs);
  c.path_length = median_with_ci(lengths);
  c.solution_time = median_with_ci(times);
  c.queries = median_with_ci(queries);
  if (c.runs > 0 && all_have_optimum) c.suboptimality = median_with_ci(subopt);
  if (!query_subopt.empty()) c.query_suboptimality = median_with_ci(query_subopt);
  const auto counts = successes_at_query(progress, max_query);
  for (const long k : counts) {
    c.success_curve.push_back(static_cast<double>(k) / static_cast<double>(c.runs));
    const Interval ci = clopper_pearson(k, c.runs);
    c.curve_lo.push_back(ci.lo);
    c.curve_hi.push_back(ci.hi);
  }
  c.median_query_time = query_times.empty() ? 0.0 : median(query_times);
  c.p99_overrun = overruns.empty() ? 0.0 : quantile(overruns, 0.99);
  return c;
}

std::vector<SetStats> set_stats(const Results& r, const std::vector<int>& world_ids, int budget) {
  const std::size_t np = r.planners.size();
  std::vector<SetStats> out(np);
  std::vector<std::vector<double>> rates(np), rank_p(np), rank_t(np), rank_q(np);
  for (const int w : world_ids) {
    std::vector<double> mp(np), mt(np), mq(np);
    for (std::size_t p = 0; p < np; ++p) {
      const CellStats c = cell_stats(r, static_cast<int>(p), w, budget);
      out[p].runs += c.runs;
      out[p].successes += c.successes;
      mp[p] = c.path_length.median;
      mt[p] = c.solution_time.median;
      mq[p] = c.queries.median;
      if (c.runs > 0) rates[p].push_back(c.success_rate);
    }
    const auto rp = ranks_ascending(mp), rt = ranks_ascending(mt), rq = ranks_ascending(mq);
    for (std::size_t p = 0; p < np; ++p) {
      if (!std::isnan(rp[p])) rank_p[p].push_back(rp[p]);
      if (!std::isnan(rt[p])) rank_t[p].push_back(rt[p]);
      if (!std::isnan(rq[p])) rank_q[p].push_back(rq[p]);
    }
  }
  for (std::size_t p = 0; p < np; ++p) {
    SetStats& s = out[p];
    s.total_success = s.runs > 0 ? static_cast<double>(s.successes) / static_cast<double>(s.runs) : 0.0;
    s.total_ci = clopper_pearson(s.successes, s.runs);
    s.median_success = median_with_ci(rates[p]);
    s.rank_path = rank_p[p].empty() ? NAN : median(rank_p[p]);
    s.rank_time = rank_t[p].empty() ? NAN : median(rank_t[p]);
    s.rank_queries = rank_q[p].empty() ? NAN : median(rank_q[p]);
  }
  return out;
}

}  // namespace replan::experiments
