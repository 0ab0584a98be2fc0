// Microbenchmarks of RRT^X's plan reuse: one query right after an obstacle update.
// Wall Gap: the robot at the start has sensed the wall around the start-goal line (a disc at
// (0, 0.1)), so the straight line is blocked and the graph grows with N samples, its best path
// slipping under the sensed part of the wall. A second disc at (0, -0.05) then reveals the wall
// below (and the gap): every edge through the newly seen wall collides. Each benchmark
// iteration copies the grown graph (untimed) and runs the next query as RRT^X (initial): change
// detection, orphaning, the rewiring cascade, until the robot vertex has a path again. Manual
// time = that query's wall time including change detection; counters: detect_us (change
// detection alone, which the simulator does not count by default), rechecked (edges rechecked),
// orphaned-path cost before/after, edges, vertices, samples drawn by the repair query.
#include <benchmark/benchmark.h>

#include "replan/environments/builtin_worlds.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/planners/rrtx.hpp"

namespace replan {
namespace {

using Planner = RrtX<2, SensedView>;

struct Scenario {
  Planner grown;
  SensedView after;  // the view after the second sensing
  Problem<2> second;
};

Scenario make_scenario(std::uint64_t samples) {
  const World w = wall_gap();
  RrtXParams p;
  p.max_iterations = samples;
  Scenario s{Planner(p), SensedView(w.bounds), {EuclideanSpace<2>(w.bounds), w.start, w.goal}};
  SensedView first(w.bounds);
  first.sense(w.boxes_at(0.0), Disc{w.start, w.sensor_range});
  first.sense(w.boxes_at(0.0), Disc{{0.0, 0.1}, w.sensor_range});
  Rng rng(1);
  s.grown.solve(s.second, first, Deadline::never(), rng);
  s.after = first;
  s.after.sense(w.boxes_at(0.0), Disc{{0.0, -0.05}, w.sensor_range});
  return s;
}

void query_after_update(benchmark::State& state) {
  const Scenario s = make_scenario(static_cast<std::uint64_t>(state.range(0)));
  double detect = 0.0, rechecked = 0.0, iterations = 0.0, solved = 0.0;
  std::int64_t n = 0;
  for (auto _ : state) {
    Planner planner = s.grown;  // untimed: manual time covers only the query
    RrtXParams p = planner.params();
    p.stop_at_first_solution = true;  // RRT^X (initial): until the robot has a path again
    p.max_iterations = 100000;
    planner.set_params(p);
    Rng rng(static_cast<std::uint64_t>(n) + 2);
    const Stopwatch clock;
    const PlanResult<2> r = planner.solve(s.second, s.after, Deadline::in(1.0), rng);
    state.SetIterationTime(clock.seconds());
    benchmark::DoNotOptimize(r.cost);
    solved += r.solved() ? 1.0 : 0.0;
    detect += planner.last_change_detection_seconds();
    rechecked += static_cast<double>(planner.last_rechecked_edges());
    iterations += static_cast<double>(r.iterations);
    ++n;
    if (n == 1) {
      state.counters["vertices"] = static_cast<double>(planner.size());
      state.counters["edges"] = static_cast<double>(planner.edge_count());
    }
  }
  state.counters["detect_us"] = 1e6 * detect / static_cast<double>(n);
  state.counters["rechecked"] = rechecked / static_cast<double>(n);
  state.counters["samples"] = iterations / static_cast<double>(n);
  state.counters["solved"] = solved / static_cast<double>(n);
}

}  // namespace
}  // namespace replan

BENCHMARK(replan::query_after_update)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(8000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(30);
