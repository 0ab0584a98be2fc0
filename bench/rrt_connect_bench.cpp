// Microbenchmarks of one RRT-Connect query and of the sensed-view motion check, the two costs
// that decide how much planning fits in a millisecond budget. Every query benchmark reuses one
// planner object (its trees keep their memory) and seeds a fresh Rng per iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/planners/rrt_connect.hpp"

namespace replan {
namespace {

using Planner = RrtConnect<2, SensedView>;

[[noreturn]] void abort_setup(const char* why) {
  std::fprintf(stderr, "benchmark setup invalid: %s\n", why);
  std::abort();
}

struct Scenario {
  SensedView view;
  Problem<2> problem;
};

// Wall Gap as the robot knows it after sensing at the start and 0.075 further toward the wall:
// the wall near the start-goal line is known, so the straight line is blocked.
Scenario sensed_wall_gap() {
  const World w = wall_gap();
  Scenario s{SensedView(w.bounds), {EuclideanSpace<2>(w.bounds), w.start, w.goal}};
  const Vec2 toward_wall{w.start[0] + 0.075, w.start[1]};
  for (const Vec2& c : {w.start, toward_wall}) s.view.sense(w.boxes_at(0), {c, w.sensor_range});
  if (s.view.motion_valid(w.start, w.goal)) abort_setup("wall-gap: straight line not blocked");
  return s;
}

// random_rectangles(1) with every rectangle known whole: a disc around each one.
Scenario sensed_random_world() {
  const World w = random_rectangles(1);
  Scenario s{SensedView(w.bounds), {EuclideanSpace<2>(w.bounds), w.start, w.goal}};
  const auto boxes = w.boxes_at(0);
  for (const auto& b : boxes) s.view.sense(boxes, {b.center(), 0.5 * norm(b.size()) * (1 + 1e-9)});
  for (const auto& b : boxes)
    if (s.view.state_valid(b.center()) || s.view.state_valid(b.lo) || s.view.state_valid(b.hi))
      abort_setup("random world: a rectangle is not fully sensed");
  return s;
}

// The goal sealed by a ring of four rectangles, all known: no solution exists.
Scenario sealed_goal() {
  const Box2 bounds{{-1, -1}, {1, 1}};
  Scenario s{SensedView(bounds), {EuclideanSpace<2>(bounds), {-0.5, 0.0}, {0.5, 0.0}}};
  s.view.sense({{{0.3, -0.2}, {0.7, -0.15}},
                {{0.3, 0.15}, {0.7, 0.2}},
                {{0.3, -0.2}, {0.35, 0.2}},
                {{0.65, -0.2}, {0.7, 0.2}}},
               {{0, 0}, 3.0});
  return s;
}

// A fully known wall across the whole height between start and goal: both trees grow until
// the deadline, so a long budget builds large trees (the worst case for the per-iteration
// cost that bounds the overrun).
Scenario separating_wall() {
  const Box2 bounds{{-1, -1}, {1, 1}};
  Scenario s{SensedView(bounds), {EuclideanSpace<2>(bounds), {-0.5, 0.0}, {0.5, 0.0}}};
  s.view.sense({{{-0.05, -1.0}, {0.05, 1.0}}}, {{0, 0}, 3.0});
  return s;
}

// Double Enclosure with every wall known: the start tree must leave its enclosure backwards
// and the goal tree its own, the hardest single query of the built-in worlds.
Scenario known_double_enclosure() {
  const World w = double_enclosure();
  Scenario s{SensedView(w.bounds), {EuclideanSpace<2>(w.bounds), w.start, w.goal}};
  s.view.sense(w.boxes_at(0), {{0, 0}, 3.0});
  return s;
}

RrtConnectParams params_for(bool smoothed) {
  RrtConnectParams p;
  p.simplify = smoothed;
  p.simplifier.smoothing_passes = smoothed ? 2 : 0;
  return p;
}

// One solved query per iteration; state.range(0) = 1 for the smoothed variant.
void run_queries(benchmark::State& state, const Scenario& s) {
  Planner planner(params_for(state.range(0) != 0));
  std::uint64_t seed = 1, iterations = 0;
  double cost = 0.0;
  for (auto _ : state) {
    Rng rng(seed++);
    const PlanResult<2> r = planner.solve(s.problem, s.view, Deadline::in(1.0), rng);
    if (!r.solved()) {
      state.SkipWithError("query not solved within 1 s");
      break;
    }
    iterations += r.iterations;
    cost += r.cost;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["path_cost"] = benchmark::Counter(cost, benchmark::Counter::kAvgIterations);
  state.SetLabel(state.range(0) ? "smoothed" : "plain");
}

void BM_QueryWallGapSensed(benchmark::State& state) {
  static const Scenario s = sensed_wall_gap();
  run_queries(state, s);
}
BENCHMARK(BM_QueryWallGapSensed)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_QueryRandomWorldSensed(benchmark::State& state) {
  static const Scenario s = sensed_random_world();
  run_queries(state, s);
}
BENCHMARK(BM_QueryRandomWorldSensed)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_QueryDoubleEnclosureKnown(benchmark::State& state) {
  static const Scenario s = known_double_enclosure();
  run_queries(state, s);
}
BENCHMARK(BM_QueryDoubleEnclosureKnown)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Motion checks on RRT-like segments (length up to the 0.3 extension range) in a view of 100
// random discs over random_rectangles(1)'s 20 rectangles; state.range(0) = disc radius in
// thousandths (100 = the world's sensor range; 300 senses more pieces).
void BM_MotionValid(benchmark::State& state) {
  const World w = random_rectangles(1);
  SensedView view(w.bounds);
  Rng rng(11);
  const double radius = static_cast<double>(state.range(0)) * 1e-3;
  for (int k = 0; k < 100; ++k) view.sense(w.boxes_at(0), {{rng.uniform(-1, 1), rng.uniform(-1, 1)}, radius});
  std::vector<std::pair<Vec2, Vec2>> segments(4096);
  for (auto& [a, b] : segments) {
    a = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double angle = rng.uniform(0, 2 * M_PI), len = rng.uniform(0, 0.3);
    b = {std::clamp(a[0] + len * std::cos(angle), -1.0, 1.0),
         std::clamp(a[1] + len * std::sin(angle), -1.0, 1.0)};
  }
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const auto& [a, b] = segments[i++ & (segments.size() - 1)];
    const bool ok = view.motion_valid(a, b);
    valid += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["pieces"] = static_cast<double>(view.piece_count());
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MotionValid)->Arg(100)->Arg(300)->Unit(benchmark::kNanosecond);

// A query that cannot succeed: how far past its deadline does it return? state.range(0) is
// the scenario (0: sealed goal, nothing grows; 1: separating wall, both trees grow),
// state.range(1) the budget in milliseconds.
void BM_TimeoutQueryOverrun(benchmark::State& state) {
  static const Scenario sealed = sealed_goal(), wall = separating_wall();
  const Scenario& s = state.range(0) == 0 ? sealed : wall;
  const double budget = static_cast<double>(state.range(1)) * 1e-3;
  Planner planner;
  std::uint64_t seed = 1;
  double sum_us = 0.0, max_us = 0.0;
  for (auto _ : state) {
    Rng rng(seed++);
    const Stopwatch watch;  // started before the deadline: the overrun is never understated
    const Deadline deadline = Deadline::in(budget);
    const PlanResult<2> r = planner.solve(s.problem, s.view, deadline, rng);
    const double overrun_us = (watch.seconds() - budget) * 1e6;
    if (r.status != PlanStatus::timeout) {
      state.SkipWithError("the sealed-goal query did not time out");
      break;
    }
    sum_us += overrun_us;
    max_us = std::max(max_us, overrun_us);
  }
  state.counters["overrun_us"] = benchmark::Counter(sum_us, benchmark::Counter::kAvgIterations);
  state.counters["overrun_us_max"] = max_us;
  state.SetLabel(state.range(0) == 0 ? "sealed goal" : "separating wall");
}
BENCHMARK(BM_TimeoutQueryOverrun)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 10})
    ->Args({1, 100})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace replan
