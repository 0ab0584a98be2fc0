// Exact path existence (environments/free_space.cpp, what `replan world check` and the world
// generators run) on n random rectangles with sides up to 2/sqrt(n) in [-1, 1]^2 (a quarter
// of the area covered, start and goal at free corners), and on the sweep's worst case: n/2
// full-width bars crossed by n/2 full-height ones, a lattice whose free space has n^2/4 cells.
// The cell decomposition it replaced took 6.8 s for 1000 random rectangles and 50.7 s for 2000.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "replan/core/random.hpp"
#include "replan/environments/free_space.hpp"

namespace replan {
namespace {

const Box2 kBounds{{-1.0, -1.0}, {1.0, 1.0}};
const Vec2 kStart{-0.999, -0.999}, kGoal{0.999, 0.999};

std::vector<Box2> random_rectangles(int n) {
  Rng rng(static_cast<std::uint64_t>(n));
  const double side = 2.0 / std::sqrt(static_cast<double>(n));
  std::vector<Box2> boxes;
  while (static_cast<int>(boxes.size()) < n) {
    const Vec2 c{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const Vec2 h{0.5 * side * rng.uniform01(), 0.5 * side * rng.uniform01()};
    const Box2 b{c - h, c + h};
    if (!b.contains(kStart) && !b.contains(kGoal)) boxes.push_back(b);
  }
  return boxes;
}

std::vector<Box2> lattice(int n) {
  std::vector<Box2> boxes;
  const int half = n / 2;
  for (int k = 0; k < half; ++k) {
    const double at = -0.99 + 1.98 * k / half;
    boxes.push_back({{-0.9, at}, {0.9, at + 0.5 / n}});
    boxes.push_back({{at, -0.95}, {at + 0.5 / n, 0.95}});
  }
  return boxes;
}

void path_exists_random(benchmark::State& state) {
  const auto boxes = random_rectangles(static_cast<int>(state.range(0)));
  bool exists = false;
  for (auto _ : state) benchmark::DoNotOptimize(exists = path_exists(kBounds, boxes, kStart, kGoal));
  state.counters["exists"] = exists ? 1.0 : 0.0;
}

void path_exists_lattice(benchmark::State& state) {
  const auto boxes = lattice(static_cast<int>(state.range(0)));
  bool exists = false;
  for (auto _ : state) benchmark::DoNotOptimize(exists = path_exists(kBounds, boxes, kStart, kGoal));
  state.counters["exists"] = exists ? 1.0 : 0.0;
}

}  // namespace
}  // namespace replan

BENCHMARK(replan::path_exists_random)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(replan::path_exists_lattice)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
