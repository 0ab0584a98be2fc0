// Arm collision checking: FK + full check of one SIMD block of Panda configurations against a
// MotionBenchMaker scene, CAPT build on ~3.6k points, CAPT query per sphere. Uses the shared
// Panda model and MBM scenes (../shared, REPLAN_SHARED_DIR); skips when they are absent.
#include <benchmark/benchmark.h>

#include "capt_queries.hpp"
#include "shared_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "replan/collision/arm_checker.hpp"
#include "replan/collision/arm_checker_kernel.hpp"
#include "replan/collision/point_cloud.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/random.hpp"

namespace replan {
namespace {

std::string shared(const std::string& rel) { return bench::shared_data_path(rel); }

struct PandaScene {
  RobotModel model;
  Scene scene;
  bool ok = false;
};

const PandaScene& panda_scene() {
  static const PandaScene s = [] {
    PandaScene p;
    const std::string urdf = shared("robots/panda/panda_spherized.urdf");
    const std::string srdf = shared("robots/panda/panda.srdf");
    const std::string yaml = shared("mbm/panda/table_pick/scene0001.yaml");
    if (urdf.empty() || srdf.empty() || yaml.empty()) return p;
    p.model = load_robot(urdf, srdf);
    p.scene = load_moveit_scene(yaml);
    p.ok = true;
    return p;
  }();
  return s;
}

Vec<7> random_q(const RobotModel& m, Rng& rng) {
  Vec<7> q;
  for (int j = 0; j < 7; ++j)
    q[j] =
        rng.uniform(m.joints[static_cast<std::size_t>(j)].lower, m.joints[static_cast<std::size_t>(j)].upper);
  return q;
}

// mode 0: random configurations (early exit as in planning); 1: collision-free
// configurations only, so every check runs to the end.
template <int W>
void BM_ArmBlock(benchmark::State& state) {
  const PandaScene& ps = panda_scene();
  if (!ps.ok) {
    state.SkipWithError("shared Panda model or MBM scene not found");
    return;
  }
  const bool free_only = state.range(0) == 1;
  const int parts = static_cast<int>(state.range(1));  // 0 all, 1 scene only, 2 self only
  const ArmChecker<7> checker(ps.model, parts == 2 ? Scene{} : ps.scene, ArmCheckerParams{32.0, parts != 1});
  const ArmCheckerKernel<7, W> kernel(checker.data());
  Rng rng(1);
  std::vector<ConfigBlock<W>> blocks(64);
  for (auto& b : blocks)
    for (int lane = 0; lane < W; ++lane) {
      Vec<7> q = random_q(ps.model, rng);
      while (free_only && !checker.state_valid(q)) q = random_q(ps.model, rng);
      ArmCheckerKernel<7, W>::set_lane(b, lane, q);
    }
  std::size_t i = 0, colliding = 0;
  for (auto _ : state) {
    const bool c = kernel.block_collides(blocks[i]);
    colliding += c;
    benchmark::DoNotOptimize(c);
    i = (i + 1) % blocks.size();
  }
  state.counters["lanes"] = W;
  // Seconds per 8 configurations (the peers' block size), whatever the lane count.
  state.counters["per_8_configs"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * W / 8.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["colliding_fraction"] =
      static_cast<double>(colliding) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * W);
}
// Args: free_only (0 random, 1 free configurations), parts (0 scene and self collision,
// 1 scene only, 2 self collision only).
#define REPLAN_ARM_BLOCK_ARGS \
  ArgNames({"free_only", "parts"})->Args({0, 0})->Args({1, 0})->Args({1, 1})->Args({1, 2})
BENCHMARK_TEMPLATE(BM_ArmBlock, 1)->REPLAN_ARM_BLOCK_ARGS;
BENCHMARK_TEMPLATE(BM_ArmBlock, 4)->REPLAN_ARM_BLOCK_ARGS;
BENCHMARK_TEMPLATE(BM_ArmBlock, 8)->REPLAN_ARM_BLOCK_ARGS;
BENCHMARK_TEMPLATE(BM_ArmBlock, 16)->REPLAN_ARM_BLOCK_ARGS;

// 8 configurations through the checker's run-time kernel (what planners call): the same
// figure in a build for one CPU and in a portable build shows what the dispatch costs.
// REPLAN_SIMD picks the kernel. Args: free_only as above.
void BM_ArmChecker8(benchmark::State& state) {
  const PandaScene& ps = panda_scene();
  if (!ps.ok) {
    state.SkipWithError("shared Panda model or MBM scene not found");
    return;
  }
  const bool free_only = state.range(0) == 1;
  const ArmChecker<7> checker(ps.model, ps.scene, ArmCheckerParams{32.0, true});
  Rng rng(1);
  std::vector<double> qs;
  for (int i = 0; i < 64 * 8; ++i) {
    Vec<7> q = random_q(ps.model, rng);
    while (free_only && !checker.state_valid(q)) q = random_q(ps.model, rng);
    for (int j = 0; j < 7; ++j) qs.push_back(q[j]);
  }
  bool free[8];
  std::size_t i = 0;
  for (auto _ : state) {
    checker.states_free(qs.data() + 7 * 8 * i, 8, free);
    benchmark::DoNotOptimize(free);
    i = (i + 1) % 64;
  }
  state.SetLabel(checker.kernel().name);
  state.counters["lanes"] = checker.kernel().lanes;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 8);
}
BENCHMARK(BM_ArmChecker8)->ArgName("free_only")->Arg(0)->Arg(1);

template <int W>
void BM_ArmFkBlock(benchmark::State& state) {
  const PandaScene& ps = panda_scene();
  if (!ps.ok) {
    state.SkipWithError("shared Panda model not found");
    return;
  }
  const SphereRobot robot(ps.model);
  Rng rng(2);
  ConfigBlock<W> b;
  for (int lane = 0; lane < W; ++lane) ArmCheckerKernel<7, W>::set_lane(b, lane, random_q(ps.model, rng));
  BodyFrames<W> f;
  std::vector<simd::F<W>> x(robot.spheres.size()), y(x.size()), z(x.size());
  for (auto _ : state) {
    forward_kinematics<W>(robot, b, f);
    sphere_centres<W>(robot, f, x.data(), y.data(), z.data());
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * W);
}
BENCHMARK_TEMPLATE(BM_ArmFkBlock, 4);
BENCHMARK_TEMPLATE(BM_ArmFkBlock, 8);
BENCHMARK_TEMPLATE(BM_ArmFkBlock, 16);

// The scene's surfaces sampled at 1 cm and thinned to a minimum spacing chosen to leave
// about 3.6k points (the peers' cloud size).
const std::vector<Vec3>& panda_cloud() {
  static const std::vector<Vec3> cloud = [] {
    const PandaScene& ps = panda_scene();
    if (!ps.ok) return std::vector<Vec3>{};
    Rng rng(3);
    const auto raw = sample_scene_surface(ps.scene, 0.01, rng);
    PointCloudFilter f;
    f.min_spacing = 0.032;
    return filter_point_cloud(raw, f);
  }();
  return cloud;
}

void BM_CaptBuild(benchmark::State& state) {
  const auto& cloud = panda_cloud();
  if (cloud.empty()) {
    state.SkipWithError("shared MBM scene not found");
    return;
  }
  const SphereRobot robot(panda_scene().model);
  std::size_t afforded = 0;
  for (auto _ : state) {
    Capt capt(cloud, robot.min_radius, robot.max_radius, 0.0, static_cast<int>(state.range(0)));
    afforded = capt.afforded_total();
    benchmark::DoNotOptimize(afforded);
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["afforded"] = static_cast<double>(afforded);
}
// Arg: points per leaf cell.
BENCHMARK(BM_CaptBuild)->ArgName("leaf_points")->Arg(8)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_CaptQuery(benchmark::State& state) {
  const auto& cloud = panda_cloud();
  if (cloud.empty()) {
    state.SkipWithError("shared MBM scene not found");
    return;
  }
  const SphereRobot robot(panda_scene().model);
  const Capt capt(cloud, robot.min_radius, robot.max_radius, 0.0, static_cast<int>(state.range(0)));
  Vec3 lo = cloud[0], hi = cloud[0];
  for (const auto& p : cloud)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  bench::time_capt_queries(state, capt,
                           bench::spheres_around(lo, hi, robot.min_radius, robot.max_radius, 4096, 4));
}
BENCHMARK(BM_CaptQuery)->ArgName("leaf_points")->Arg(8)->Arg(4);

}  // namespace
}  // namespace replan
