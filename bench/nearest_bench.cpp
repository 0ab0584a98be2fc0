// Nearest-neighbour index policies (planners/nearest_index.hpp): the linear scan against the
// k-d tree, in 2D and in the arm's 7-D.
// - NearestGrow: RRT-Connect's access pattern, one insertion and one nearest query per vertex
//   while a tree grows from empty to n vertices (time per vertex);
// - TreeGrow: the same through Tree<2> (states, parents and the index), against a tree that
//   scans its own states (no separate index): what the index policy costs RRT-Connect in 2D;
// - RrtConnect2D: whole RRT-Connect queries on fully known 2D worlds with either policy;
// - RrtConnectArm: whole RRT-Connect queries on a MotionBenchMaker Panda problem (skipped when
//   the shared Panda files are absent, as in arm_bench.cpp).
#include <benchmark/benchmark.h>

#include "shared_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "replan/arm/arm_planners.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/planners/kd_tree.hpp"
#include "replan/planners/linear_index.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/tree.hpp"

namespace replan {
namespace {

template <int K>
Vec<K> uniform_point(Rng& rng) {
  Vec<K> p;
  for (int i = 0; i < K; ++i) p[i] = rng.uniform(-1.0, 1.0);
  return p;
}

template <class Index, int K>
void BM_NearestGrow(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Rng rng(1);
  std::vector<Vec<K>> pts(n), queries(n);
  for (auto& p : pts) p = uniform_point<K>(rng);
  for (auto& q : queries) q = uniform_point<K>(rng);
  Index index;
  index.reserve(n);
  for (auto _ : state) {
    index.clear();
    index.insert(pts[0], 0);
    for (std::size_t i = 1; i < n; ++i) {
      benchmark::DoNotOptimize(index.nearest(queries[i]));
      index.insert(pts[i], static_cast<std::uint32_t>(i));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
#define REPLAN_GROW_ARGS \
  Arg(30)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Arg(10000)->Unit(benchmark::kMicrosecond)
BENCHMARK_TEMPLATE(BM_NearestGrow, LinearIndex<2>, 2)->REPLAN_GROW_ARGS;
BENCHMARK_TEMPLATE(BM_NearestGrow, KdTree<2>, 2)->REPLAN_GROW_ARGS;
BENCHMARK_TEMPLATE(BM_NearestGrow, LinearIndex<7>, 7)->REPLAN_GROW_ARGS;
BENCHMARK_TEMPLATE(BM_NearestGrow, KdTree<7>, 7)->REPLAN_GROW_ARGS;

// A tree that scans its own states, without an index object.
struct ScanningTree {
  std::vector<Vec<2>> states;
  std::vector<std::uint32_t> parents;
  void clear() {
    states.clear();
    parents.clear();
  }
  void reserve(std::size_t n) {
    states.reserve(n);
    parents.reserve(n);
  }
  std::uint32_t add(const Vec<2>& s, std::uint32_t parent) {
    states.push_back(s);
    parents.push_back(parent);
    return static_cast<std::uint32_t>(states.size() - 1);
  }
  std::uint32_t nearest(const Vec<2>& q) const {
    std::uint32_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < states.size(); ++i) {
      const double d = squared_distance(states[i], q);
      if (d < best_d) {
        best_d = d;
        best = static_cast<std::uint32_t>(i);
      }
    }
    return best;
  }
};

template <class T>
void BM_TreeGrow(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Rng rng(1);
  std::vector<Vec<2>> pts(n), queries(n);
  for (auto& p : pts) p = uniform_point<2>(rng);
  for (auto& q : queries) q = uniform_point<2>(rng);
  T tree;
  tree.reserve(n);
  for (auto _ : state) {
    tree.clear();
    tree.add(pts[0], 0);
    for (std::size_t i = 1; i < n; ++i) tree.add(pts[i], tree.nearest(queries[i]));
    benchmark::DoNotOptimize(tree.nearest(queries[0]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK_TEMPLATE(BM_TreeGrow, ScanningTree)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_TreeGrow, Tree<2>)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

template <template <int> class Index>
void BM_RrtConnect2D(benchmark::State& state) {
  // 0: the double enclosure (large trees); 1-3: random rectangle worlds.
  const World world = state.range(0) == 0 ? double_enclosure()
                                          : random_rectangles(static_cast<std::uint64_t>(state.range(0)));
  SensedView view(world.bounds);
  view.sense(world.boxes_at(0.0), Disc{{0.0, 0.0}, 1e3});
  const Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};
  RrtConnect<2, SensedView, Index> planner;
  std::uint64_t seed = 1, vertices = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    const PlanResult<2> r = planner.solve(problem, view, Deadline::in(1.0), rng);
    vertices += r.iterations;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["iterations"] =
      benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kAvgIterations);
}
BENCHMARK_TEMPLATE(BM_RrtConnect2D, LinearIndex)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RrtConnect2D, KdTree)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

std::string shared(const std::string& rel) { return bench::shared_data_path(rel); }

template <template <int> class Index>
void BM_RrtConnectArm(benchmark::State& state) {
  const std::string family = state.range(0) == 0 ? "table_pick" : "bookshelf_small";
  const std::string urdf = shared("robots/panda/panda_spherized.urdf");
  const std::string srdf = shared("robots/panda/panda.srdf");
  const std::string scene_file = shared("mbm/panda/" + family + "/scene0001.yaml");
  const std::string request_file = shared("mbm/panda/" + family + "/request0001.yaml");
  if (urdf.empty() || srdf.empty() || scene_file.empty() || request_file.empty()) {
    state.SkipWithError("shared Panda model or MBM problem missing");
    return;
  }
  const RobotModel model = load_robot(urdf, srdf);
  const Scene scene = load_moveit_scene(scene_file);
  const MotionRequest request = load_motion_request(request_file, model);
  const ArmChecker<7> checker(model, scene, arm_planning_checker_params());
  const Problem<7> problem = arm_problem(checker, request.start, request.goal);
  RrtConnect<7, ArmChecker<7>, Index> planner(RrtConnectParams{.range = 1.0});
  std::uint64_t seed = 1, vertices = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    const PlanResult<7> r = planner.solve(problem, checker, Deadline::in(1.0), rng);
    vertices += r.iterations;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["iterations"] =
      benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kAvgIterations);
}
BENCHMARK_TEMPLATE(BM_RrtConnectArm, LinearIndex)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RrtConnectArm, KdTree)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace replan
