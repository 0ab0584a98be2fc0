// How far each planner of the 2D catalog overruns its deadline: one query per benchmark
// iteration on a problem without a solution (the goal walled in, so every query runs to its
// deadline), all parameters at their defaults, at budgets of 0.1, 1 and 10 ms; and RRT^X's
// first query after a wall cuts its graph (8000 samples), where the repair is the work.
// Manual time = the query's wall time, less what it does not count (uncounted_seconds, as the
// simulator: RRT^X's change detection, the OMPL bridge's teardown). Counters, in microseconds
// over the iterations:
// - overrun_med_us / overrun_max_us: wall time from the deadline to the return (includes
//   preemption by other processes: measure on an idle machine);
// - cpu_overrun_med_us / cpu_overrun_max_us: a bound on the CPU time the planner spent after
//   the deadline, read by a watcher thread woken at the deadline (plus how late it woke), which
//   preemption does not inflate (tests/support/overrun_probe.hpp, shared with the tests);
//   watcher_late_max_us is its slack (how late the watcher read, at worst).
// The oracle ignores the budget by design and is left out.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "overrun_probe.hpp"
#include "unsolvable_problem.hpp"

#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/planners/rrtx.hpp"

namespace replan {
namespace {

// measure_overrun(budget, f): f(deadline) returns the seconds it did not count against the
// budget (uncounted_seconds: RRT^X's change detection, the OMPL bridge's teardown), taken off
// as the simulator does.
using testing_overrun::measure_overrun;
using testing_overrun::Overrun;

void report(benchmark::State& state, std::vector<double> wall, std::vector<double> cpu, double late) {
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  if (wall.empty()) return;
  state.counters["overrun_max_us"] = 1e6 * *std::max_element(wall.begin(), wall.end());
  state.counters["cpu_overrun_max_us"] = 1e6 * *std::max_element(cpu.begin(), cpu.end());
  state.counters["overrun_med_us"] = 1e6 * median(wall);
  state.counters["cpu_overrun_med_us"] = 1e6 * median(cpu);
  state.counters["watcher_late_max_us"] = 1e6 * late;  // the slack in cpu_overrun_max_us
}

void catalog_planner(benchmark::State& state, const std::string& name) {
  const double budget = static_cast<double>(state.range(0)) * 1e-6;
  auto planner = make_planner(name, {});
  const testing_support::Unsolvable& u = testing_support::unsolvable();
  std::vector<double> wall, cpu;
  double late = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const Overrun o = measure_overrun(budget, [&](const Deadline& d) {
      planner->begin_run();
      Rng rng(seed++);
      return planner->solve(u.problem, u.view, d, rng).uncounted_seconds;
    });
    state.SetIterationTime(o.query);
    wall.push_back(o.wall);
    cpu.push_back(o.cpu);
    late = std::max(late, o.late);
  }
  report(state, wall, cpu, late);
}

// RRT^X after a wall appears across its graph (open at the right end): the query repairs.
void rrtx_repair(benchmark::State& state) {
  using Planner = RrtX<2, SensedView>;
  const double budget = static_cast<double>(state.range(0)) * 1e-6;
  const Problem<2> problem{EuclideanSpace<2>(Box2{{-1.0, -1.0}, {1.0, 1.0}}), {-0.8, -0.8}, {0.8, 0.8}};
  const std::vector<Box2> before{{{-0.5, 0.3}, {-0.3, 0.5}}, {{0.2, -0.6}, {0.4, -0.4}}};
  std::vector<Box2> after = before;
  after.push_back({{-1.0, -0.02}, {0.6, 0.02}});
  SensedView v0, v1;
  v0.sense(before, Disc{{0.0, 0.0}, 100.0});
  v1.sense(after, Disc{{0.0, 0.0}, 100.0});
  RrtXParams p;
  p.max_iterations = 8000;
  Planner grown(p);
  Rng rng(21);
  grown.solve(problem, v0, Deadline::never(), rng);
  p.max_iterations = 0;
  grown.set_params(p);
  std::vector<double> wall, cpu;
  double late = 0.0;
  for (auto _ : state) {
    Planner planner = grown;  // untimed
    Rng r = rng;
    const Overrun o = measure_overrun(
        budget, [&](const Deadline& d) { return planner.solve(problem, v1, d, r).uncounted_seconds; });
    state.SetIterationTime(o.query);
    wall.push_back(o.wall);
    cpu.push_back(o.cpu);
    late = std::max(late, o.late);
  }
  report(state, wall, cpu, late);
}

[[maybe_unused]] const bool registered = [] {
  for (const PlannerSpec& spec : planner_catalog()) {
    if (spec.name == "oracle") continue;
    benchmark::RegisterBenchmark(("deadline/" + spec.name).c_str(), catalog_planner, spec.name)
        ->Arg(100)
        ->Arg(1000)
        ->Arg(10000)
        ->ArgName("budget_us")
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("deadline/rrtx_repair_after_a_wall", rrtx_repair)
      ->Arg(1000)
      ->Arg(10000)
      ->ArgName("budget_us")
      ->UseManualTime()
      ->Iterations(20)
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
}  // namespace replan
