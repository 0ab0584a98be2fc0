#include "replan/benchmarks/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "replan/core/random.hpp"
#include "replan/core/statistics.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/oracle/oracle.hpp"

namespace replan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string world_label(const World& w) { return w.seed ? w.name + " #" + std::to_string(w.seed) : w.name; }

// The sensed views of an incremental run's queries whose straight line is blocked.
void add_sensed_queries(const World& world, const std::string& group, int per_world, std::uint64_t seed,
                        std::vector<ConvergenceQuery>& out) {
  // Iteration-capped and with a generous budget, so the run (and the queries) are the same on
  // every machine.
  auto planner = make_planner("rrt-connect-smoothed", {{"max_iterations", 200000}});
  SimulationOptions options;
  options.budget = 10.0;
  const RunRecord run = simulate_run(world, *planner, options, seed);
  std::vector<ConvergenceQuery> blocked;
  for (const QueryRecord& q : run.query_records) {
    SensedView view(world.bounds);
    for (int j = q.first_sensed_query; j <= q.index; ++j) {
      const QueryRecord& at = run.query_records[static_cast<std::size_t>(j)];
      view.sense(world.boxes_at(at.robot_time), Disc{at.start, run.sensor_range});
    }
    if (view.motion_valid(q.start, world.goal)) continue;
    blocked.push_back({world_label(world) + " q" + std::to_string(q.index), group, "sensed", std::move(view),
                       Problem<2>{EuclideanSpace<2>(world.bounds), q.start, world.goal}});
  }
  // Spread the picks over the run: first, then evenly.
  const int n = static_cast<int>(blocked.size());
  const int take = std::min(per_world, n);
  for (int i = 0; i < take; ++i) out.push_back(std::move(blocked[static_cast<std::size_t>(i * n / take)]));
}

// Cost of the best solution found by time t (inf if none yet).
double cost_at(const std::vector<Improvement>& imp, double t) {
  double c = kInf;
  for (const auto& i : imp) {
    if (i.time > t) break;
    c = i.cost;
  }
  return c;
}

double time_to(const std::vector<Improvement>& imp, double cost) {
  for (const auto& i : imp)
    if (i.cost <= cost) return i.time;
  return kInf;
}

struct Solve {
  std::size_t query;
  std::string planner;
  bool solved;
  std::vector<Improvement> improvements;
};

std::string format_ratio(double r) {
  if (!std::isfinite(r)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", r);
  return buf;
}

}  // namespace

std::vector<ConvergenceQuery> convergence_queries(const ConvergenceOptions& options, int sensed_per_world) {
  std::vector<World> worlds{wall_gap(), double_enclosure()};
  for (int s = 1; s <= options.random_worlds; ++s)
    worlds.push_back(random_rectangles(static_cast<std::uint64_t>(s)));
  std::vector<ConvergenceQuery> out;
  for (const World& w : worlds) {
    const std::string group =
        w.seed ? "random (" + std::to_string(options.random_worlds) + " worlds)" : w.name;
    SensedView full(w.bounds);
    full.sense(w.boxes_at(0.0), Disc{{0.0, 0.0}, 1e3});
    if (!full.motion_valid(w.start, w.goal))
      out.push_back({world_label(w), group, "full", std::move(full),
                     Problem<2>{EuclideanSpace<2>(w.bounds), w.start, w.goal}});
    add_sensed_queries(w, group, sensed_per_world, derive_seed(options.seed, w.seed), out);
  }
  return out;
}

std::vector<ConvergenceCell> run_convergence(
    std::vector<ConvergenceQuery>& queries, const ConvergenceOptions& options,
    const std::function<bool(const ConvergenceQuery&, const Path<2>&)>& valid,
    const std::function<void(const std::string&)>& progress) {
  std::vector<Solve> solves;
  std::map<std::string, int> invalid;
  std::vector<double> best(queries.size(), kInf);
  for (const std::string& name : options.planners) {
    auto planner = make_planner(name, {});
    for (std::size_t qi = 0; qi < queries.size(); ++qi) {
      const ConvergenceQuery& q = queries[qi];
      for (int s = 0; s < options.seeds; ++s) {
        Rng rng(derive_seed(options.seed, qi * 1000003u + static_cast<std::uint64_t>(s)));
        PlanResult<2> r = planner->solve(q.problem, q.view, Deadline::in(options.budget), rng);
        if (r.status == PlanStatus::invalid_path)
          ++invalid[name];  // rejected by the planner's own re-check (OMPL bridge)
        if (r.solved() && !valid(q, r.path)) {
          ++invalid[name];
          r.status = PlanStatus::timeout;  // an invalid path counts as no solution
          r.improvements.clear();
        }
        if (r.solved()) best[qi] = std::min(best[qi], r.cost);
        solves.push_back({qi, name, r.solved(), std::move(r.improvements)});
      }
      if (progress) progress(name + " " + q.world + " " + q.knowledge);
    }
  }
  for (std::size_t qi = 0; qi < queries.size(); ++qi) {
    if (options.reference) {
      queries[qi].best_known = options.reference(queries[qi]);
    } else {
      const OracleResult o =
          optimal_query_cost(queries[qi].view, queries[qi].problem.start, queries[qi].problem.goal);
      if (o.reachable()) best[qi] = std::min(best[qi], o.upper);
      queries[qi].best_known = best[qi];
    }
  }

  std::vector<ConvergenceCell> cells;
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index;
  struct Samples {
    std::vector<double> first, to_tolerance;
    std::vector<std::vector<double>> at;
    int solved = 0;
  };
  std::vector<Samples> samples;
  for (const Solve& s : solves) {
    const ConvergenceQuery& q = queries[s.query];
    const auto key = std::make_tuple(q.group, q.knowledge, s.planner);
    auto [it, fresh] = index.try_emplace(key, cells.size());
    if (fresh) {
      cells.push_back({q.group, q.knowledge, s.planner, 0, 0.0, 0.0, {}, 0.0, 0});
      samples.push_back({{}, {}, std::vector<std::vector<double>>(options.checkpoints.size()), 0});
    }
    ConvergenceCell& c = cells[it->second];
    Samples& m = samples[it->second];
    ++c.solves;
    m.solved += s.solved;
    m.first.push_back(s.improvements.empty() ? kInf : s.improvements.front().time);
    for (std::size_t k = 0; k < options.checkpoints.size(); ++k)
      m.at[k].push_back(cost_at(s.improvements, options.checkpoints[k]) / q.best_known);
    m.to_tolerance.push_back(time_to(s.improvements, options.tolerance * q.best_known));
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ConvergenceCell& c = cells[i];
    Samples& m = samples[i];
    c.success = c.solves ? static_cast<double>(m.solved) / c.solves : 0.0;
    c.median_first_time = median(m.first);
    for (auto& v : m.at) c.median_ratio_at.push_back(median(v));
    c.median_time_to_tolerance = median(m.to_tolerance);
    c.invalid = invalid.count(c.planner) ? invalid.at(c.planner) : 0;
  }
  return cells;
}

std::string convergence_markdown(const std::vector<ConvergenceCell>& cells,
                                 const ConvergenceOptions& options) {
  std::ostringstream o;
  o << "| world | knowledge | planner | solved | first solution |";
  for (double t : options.checkpoints) o << " cost/best at " << format_duration(t) << " |";
  o << " time to " << options.tolerance << "x best |\n|---|---|---|---|---|";
  for (std::size_t k = 0; k < options.checkpoints.size(); ++k) o << "---|";
  o << "---|\n";
  for (const ConvergenceCell& c : cells) {
    char solved[32];
    std::snprintf(solved, sizeof solved, "%.0f%%", 100.0 * c.success);
    o << "| " << c.group << " | " << c.knowledge << " | " << find_planner(c.planner).display_name << " | "
      << solved << " | " << format_duration(c.median_first_time) << " |";
    for (double r : c.median_ratio_at) o << " " << format_ratio(r) << " |";
    o << " " << format_duration(c.median_time_to_tolerance) << " |\n";
  }
  return o.str();
}

bool path_valid_in_query(const ConvergenceQuery& query, const Path<2>& path) {
  if (path.empty()) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!query.view.motion_valid(path[i - 1], path[i])) return false;
  return path.front() == query.problem.start && path.back() == query.problem.goal;
}

std::string format_duration(double s) {
  if (!std::isfinite(s)) return "-";
  char buf[32];
  if (s < 1e-3)
    std::snprintf(buf, sizeof buf, "%.1f us", s * 1e6);
  else
    std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
  return buf;
}

}  // namespace replan
