// Microbenchmarks of the ASAO planners (RRT*, EIT*, AORRTC) and RRT-Connect for reference:
// - FirstSolution: time to a first solution on a fully known world (manual time: the time the
//   planner recorded for its first improvement, or the 5 ms budget when it found none; each
//   iteration is one fresh query on a reused planner object, as in an incremental run);
// - SetUp: a planner made fresh for one trivial query (straight line free): what creating a
//   planner per query would cost (OMPL's set-up is 10-18 us).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/planners/kd_tree.hpp"

namespace replan {
namespace {

struct Query {
  SensedView view;
  Problem<2> problem;
};

Query fully_known(const World& w) {
  Query q{SensedView(w.bounds), {EuclideanSpace<2>(w.bounds), w.start, w.goal}};
  q.view.sense(w.boxes_at(0.0), Disc{{0.0, 0.0}, 1e3});
  return q;
}

// Anytime planners use their whole budget, so the iteration count is fixed (manual time counts
// only the time to the first solution).
constexpr double kBudget = 0.005;
constexpr int kQueries = 40;

void first_solution(benchmark::State& state, const std::string& planner_name, const World& world) {
  const Query q = fully_known(world);
  auto planner = make_planner(planner_name, {});
  std::uint64_t seed = 1;
  int unsolved = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    const PlanResult<2> r = planner->solve(q.problem, q.view, Deadline::in(kBudget), rng);
    if (r.improvements.empty()) {
      ++unsolved;
      state.SetIterationTime(kBudget);
    } else {
      state.SetIterationTime(r.improvements.front().time);
    }
  }
  state.counters["unsolved"] = unsolved;
}

void set_up(benchmark::State& state, const std::string& planner_name) {
  const Box2 bounds{{-1, -1}, {1, 1}};
  const SensedView empty(bounds);
  const Problem<2> problem{EuclideanSpace<2>(bounds), {-0.5, -0.5}, {0.5, 0.5}};
  Rng rng(1);
  for (auto _ : state) {
    auto planner = make_planner(planner_name, {});
    benchmark::DoNotOptimize(planner->solve(problem, empty, Deadline::in(1.0), rng));
  }
}

// k nearest of n uniform points in [-1, 1]^2 (EIT*'s neighbour lists: k ~ 4.08 ln n).
void BM_KdTreeKNearest(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const auto k = static_cast<std::size_t>(state.range(1));
  Rng rng(3);
  KdTree<2> tree;
  for (int i = 0; i < n; ++i)
    tree.insert({rng.uniform(-1, 1), rng.uniform(-1, 1)}, static_cast<std::uint32_t>(i));
  std::vector<KdTree<2>::Neighbour> out;
  for (auto _ : state) {
    tree.k_nearest({rng.uniform(-1, 1), rng.uniform(-1, 1)}, k, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_KdTreeKNearest)->Args({100, 20})->Args({1000, 29})->Args({10000, 38});

// AORRTC's (state, cost) query on a tree of n vertices.
void BM_KdTreeCone(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  Rng rng(4);
  KdTree<3> tree;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    tree.insert({x, y, std::hypot(x + 1, y) * rng.uniform(1.0, 1.3)}, static_cast<std::uint32_t>(i));
  }
  for (auto _ : state) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    benchmark::DoNotOptimize(tree.nearest_in_cone({x, y, std::hypot(x + 1, y) * 1.2}));
  }
}
BENCHMARK(BM_KdTreeCone)->Arg(100)->Arg(1000)->Arg(10000);

const char* const kPlanners[] = {"rrt-connect", "rrt-star", "eit-star", "aorrtc"};

int register_all() {
  for (const char* p : kPlanners) {
    const std::string name(p);
    for (const auto& [label, world] : {std::pair<std::string, World>{"random1", random_rectangles(1)},
                                       {"random2", random_rectangles(2)},
                                       {"wall-gap", wall_gap()},
                                       {"double-enclosure", double_enclosure()}})
      benchmark::RegisterBenchmark(("FirstSolution/" + name + "/" + label).c_str(),
                                   [name, world](benchmark::State& s) { first_solution(s, name, world); })
          ->UseManualTime()
          ->Iterations(kQueries)
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("SetUp/" + name).c_str(), [name](benchmark::State& s) {
      set_up(s, name);
    })->Unit(benchmark::kMicrosecond);
  }
  return 0;
}
const int registered = register_all();

}  // namespace
}  // namespace replan
