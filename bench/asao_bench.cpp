// Microbenchmarks of the ASAO planners (RRT*, EIT*, AORRTC) and RRT-Connect for reference:
// - FirstSolution: time to a first solution on a fully known world (manual time: the time the
//   planner recorded for its first improvement, or the 5 ms budget when it found none; each
//   iteration is one fresh query on a reused planner object, as in an incremental run);
// - SetUp: a planner made fresh for one trivial query (straight line free): what creating a
//   planner per query would cost (OMPL's set-up is 10-18 us).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "replan/environments/builtin_worlds.hpp"
#include "replan/planners/catalog.hpp"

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

const char* const kPlanners[] = {"rrt-connect", "rrt-star", "eit-star", "aorrtc"};

int register_all() {
  for (const char* p : kPlanners) {
    const std::string name(p);
    for (const auto& [label, world] :
         {std::pair<std::string, World>{"random1", random_rectangles(1)},
          {"random2", random_rectangles(2)},
          {"wall-gap", wall_gap()},
          {"double-enclosure", double_enclosure()}})
      benchmark::RegisterBenchmark(("FirstSolution/" + name + "/" + label).c_str(),
                                   [name, world](benchmark::State& s) { first_solution(s, name, world); })
          ->UseManualTime()
          ->Iterations(kQueries)
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("SetUp/" + name).c_str(),
                                 [name](benchmark::State& s) { set_up(s, name); })
        ->Unit(benchmark::kMicrosecond);
  }
  return 0;
}
const int registered = register_all();

}  // namespace
}  // namespace replan
