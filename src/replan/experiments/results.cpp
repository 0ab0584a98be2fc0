#include "replan/experiments/results.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "replan/core/error.hpp"
#include "replan/core/statistics.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/database.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/planners/problem.hpp"

namespace replan::experiments {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kMaxInt = std::numeric_limits<int>::max();

bool known_outcome(const std::string& o) {
  for (const RunOutcome k :
       {RunOutcome::reached_goal, RunOutcome::planning_failed, RunOutcome::query_cap, RunOutcome::collision})
    if (o == to_string(k)) return true;
  return false;
}
bool known_status(const std::string& s) {
  for (const PlanStatus k :
       {PlanStatus::solved, PlanStatus::timeout, PlanStatus::iteration_cap, PlanStatus::invalid_start,
        PlanStatus::invalid_goal, PlanStatus::unreachable, PlanStatus::invalid_path})
    if (s == to_string(k)) return true;
  return false;
}

// Every value is checked as it is read (ids in range, seeds numeric, outcomes known): a bad
// one is a replan::Error naming the database, the table, the row and the column.
bool has_table(Connection& c, const char* name) {
  auto s = c.prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.bind(1, std::string(name));
  s.step();
  return s.integer(0) > 0;
}

Results read_results(Connection& c, const std::string& db_path) {
  Results r;
  r.db_path = db_path;
  {
    auto s = c.prepare(
        "SELECT id, name, description, file_path, file_text, config_json, config_hash, "
        "master_seed, created_utc FROM experiment");
    s.step();
    const CheckedRow row(s, "experiment");
    r.name = row.text(1);
    r.description = row.text(2);
    r.file_path = row.text(3);
    r.file_text = row.text(4);
    r.config_json = row.text(5);
    r.config_hash = row.text(6);
    r.master_seed = std::to_string(row.seed(7));
    r.created_utc = row.text(8);
  }
  // Planners, worlds and budgets are numbered 0, 1, ... (runs name them by these ids).
  const auto expect_id = [](const CheckedRow& row, std::size_t position) {
    if (row.integer(0, 0, std::numeric_limits<std::int64_t>::max()) != static_cast<std::int64_t>(position))
      row.fail(0, "expected id " + std::to_string(position) + " (ids number the rows 0, 1, 2, ...)");
  };
  {
    auto s = c.prepare("SELECT id, name, display_name, label FROM planners ORDER BY id");
    while (s.step()) {
      const CheckedRow row(s, "planners");
      expect_id(row, r.planners.size());
      r.planners.push_back({row.text(1), row.text(2), row.text(3), {}});
    }
    auto p = c.prepare("SELECT planner_id, name, value FROM planner_params ORDER BY planner_id, name");
    while (p.step()) {
      const CheckedRow row(p, "planner_params", 2);
      const std::size_t i = static_cast<std::size_t>(row.index(0, r.planners.size()));
      r.planners[i].params.emplace_back(row.text(1), row.number(2));
    }
  }
  {
    auto s = c.prepare(
        "SELECT id, label, source, world_seed, world_set, representative, runs, sensor_range, "
        "world_toml, optimal_cost_lower FROM worlds ORDER BY id");
    while (s.step()) {
      const CheckedRow row(s, "worlds");
      expect_id(row, r.worlds.size());
      StoredWorld w;
      w.label = row.text(1);
      w.source = row.text(2);
      w.world_seed = row.seed(3);
      w.set = row.text(4);
      w.representative = row.boolean(5);
      w.runs = static_cast<int>(row.integer(6, 0, kMaxInt));
      w.sensor_range = row.nonnegative(7);
      try {
        w.world = parse_world_toml(row.text(8), "world_toml");
      } catch (const Error& e) {
        std::string why = e.what();
        const std::string prefix = "world file 'world_toml': ";
        if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
        row.fail(8, "not a valid world file: " + why);
      }
      w.optimal_lower = row.optional_number(9);
      r.worlds.push_back(std::move(w));
    }
  }
  {
    auto s = c.prepare("SELECT id, seconds FROM budgets ORDER BY id");
    while (s.step()) {
      const CheckedRow row(s, "budgets");
      expect_id(row, r.budgets.size());
      const double b = row.finite(1);
      if (!(b > 0.0)) row.fail(1, "a planning budget must be positive, found " + std::to_string(b));
      r.budgets.push_back(b);
    }
  }
  for (const auto& [table, empty] :
       {std::pair{"planners", r.planners.empty()}, std::pair{"worlds", r.worlds.empty()},
        std::pair{"budgets", r.budgets.empty()}})
    if (empty)
      throw Error("results database '" + printable(db_path) + "': table '" + table +
                  "' is empty (an experiment has at least one planner, world and budget)");
  {
    const bool realtime = has_table(c, "session_realtime");  // absent in older databases
    auto s = c.prepare(
        std::string("SELECT s.id, s.started_utc, s.replan_version, s.machine, s.jobs, s.shard, s.command, ") +
        (realtime ? "(SELECT x.realtime FROM session_realtime x WHERE x.session_id = s.id)" : "NULL") +
        " FROM sessions s ORDER BY s.id");
    while (s.step()) {
      const CheckedRow row(s, "sessions");
      r.sessions.push_back({row.text(1), row.text(2), row.text(3), row.text(5), row.text(6),
                            static_cast<int>(row.integer(4, 1, kMaxInt)),
                            s.column_type(7) == Statement::Type::null ? std::string() : row.text(7)});
    }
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
      const CheckedRow row(s, "runs");
      StoredRun x;
      x.id =
          row.integer(0, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
      x.planner = row.index(1, r.planners.size());
      x.world = row.index(2, r.worlds.size());
      x.budget = row.index(3, r.budgets.size());
      x.run_index = static_cast<int>(row.integer(4, 0, r.worlds[static_cast<std::size_t>(x.world)].runs - 1));
      x.seed = row.seed(5);
      x.outcome = row.text(6);
      if (!known_outcome(x.outcome))
        row.fail(6, "unknown outcome '" + printable(x.outcome, 60) +
                        "' (reached_goal, planning_failed, query_cap or collision)");
      x.success = row.boolean(7);
      x.path_length = row.nonnegative(8);
      x.solution_time = row.finite(9);
      x.queries = static_cast<int>(row.integer(10, 0, kMaxInt));
      x.max_overrun = row.finite(11);
      x.jobs = static_cast<int>(row.integer(12, 1, kMaxInt));
      x.optimal_lower = row.optional_number(13);
      position[x.id] = r.runs.size();
      r.runs.push_back(x);
    }
  }
  if (has_table(c, "run_timing")) {  // absent in databases written before CPU times were recorded
    auto s = c.prepare("SELECT run_id, preempted FROM run_timing");
    while (s.step()) {
      const CheckedRow row(s, "run_timing");
      const auto it = position.find(s.integer(0));
      if (s.column_type(0) != Statement::Type::integer || it == position.end())
        row.fail(0, "names no row of table 'runs'");
      StoredRun& x = r.runs[it->second];
      x.preempted = static_cast<int>(row.integer(1, 0, x.queries));
      r.timed_queries += x.queries;
      r.preempted_queries += *x.preempted;
    }
  }
  r.query_times.resize(r.runs.size());
  r.query_overruns.resize(r.runs.size());
  r.query_subopt.resize(r.runs.size());
  {
    auto s = c.prepare(
        "SELECT run_id, idx, planning_time, overrun, planned_cost, optimal_cost_lower, status, "
        "first_sensed_query FROM queries");
    while (s.step()) {
      const CheckedRow row(s, "queries", 2);
      const auto it = position.find(s.integer(0));
      if (s.column_type(0) != Statement::Type::integer || it == position.end())
        row.fail(0, "names no row of table 'runs'");
      const std::size_t i = it->second;
      const std::int64_t idx = row.integer(1, 0, r.runs[i].queries - 1);
      row.integer(7, 0, idx);  // the sensed discs are those of queries first_sensed_query ... idx
      if (!known_status(row.text(6))) row.fail(6, "unknown status '" + printable(s.text(6), 60) + "'");
      r.query_times[i].push_back(row.finite(2));
      r.query_overruns[i].push_back(row.finite(3));
      const std::optional<double> cost = row.optional_number(4), optimum = row.optional_number(5);
      if (cost && optimum && *optimum > 0.0 && std::isfinite(*optimum))
        r.query_subopt[i].push_back(*cost / *optimum);
      ++r.total_queries;
    }
  }
  // A run is stored with all its queries (one transaction): idx 0 ... queries - 1.
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    if (r.query_times[i].size() != static_cast<std::size_t>(r.runs[i].queries))
      throw Error("results database '" + printable(db_path) + "': table 'runs', row id " +
                  std::to_string(r.runs[i].id) + ", column queries: " + std::to_string(r.runs[i].queries) +
                  ", but table 'queries' holds " + std::to_string(r.query_times[i].size()) +
                  " queries of this run");
  return r;
}

}  // namespace

Results load_results(const std::string& db_path) {
  Results r;
  read_existing(db_path, [&](ResultsDatabase& db) { r = read_results(db.connection(), db_path); });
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
    if (x.preempted) {
      c.timed_queries += x.queries;
      c.preempted_queries += *x.preempted;
    }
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
