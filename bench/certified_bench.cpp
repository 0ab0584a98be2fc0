// Certified against discrete motion checks (ArmCheckerParams::certified) on the Panda in the
// MotionBenchMaker scenes: one motion check per iteration, edges of 0.05-1 rad (the arm
// planners' range is 1) from each problem's start and goal toward random configurations, both
// ends free. Also how many problems have a start or goal closer to contact than the certified
// check's minimum end inflation. Uses the shared Panda model and MBM problems (../shared,
// REPLAN_SHARED_DIR); skips when they are absent.
#include <benchmark/benchmark.h>

#include "shared_data.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "replan/arm/arm_planners.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/collision/arm_checker.hpp"
#include "replan/collision/arm_checker_kernel.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/random.hpp"

namespace replan {
namespace {

struct MbmEdges {
  RobotModel model;
  std::vector<Scene> scenes;
  std::vector<MotionRequest> requests;
  bool ok = false;
};

constexpr int kPerFamily = 5;

const MbmEdges& mbm_edges() {
  static const MbmEdges e = [] {
    MbmEdges m;
    const std::string urdf = bench::shared_data_path("robots/panda/panda_spherized.urdf");
    const std::string srdf = bench::shared_data_path("robots/panda/panda.srdf");
    const std::string dir = bench::shared_data_path("mbm/panda");
    if (urdf.empty() || srdf.empty() || dir.empty()) return m;
    m.model = load_robot(urdf, srdf);
    for (const MbmProblemFiles& f : list_mbm_problems(dir)) {
      m.requests.push_back(load_motion_request(f.request_file, m.model));
      m.scenes.push_back(load_moveit_scene(f.scene_file));
    }
    m.ok = true;
    return m;
  }();
  return e;
}

Vec<7> to_vec(const std::vector<double>& q) {
  Vec<7> v;
  for (int j = 0; j < 7; ++j) v[j] = q[static_cast<std::size_t>(j)];
  return v;
}

// mode 0: the discrete defaults (resolution 32, motion padding 4 mm); 1: certified, uniform,
// max_displacement = range(1) / 10 mm; 2: certified, adaptive, coarse_displacement = range(1)
// mm.
ArmCheckerParams params_for(const benchmark::State& state) {
  ArmCheckerParams p = arm_planning_checker_params();
  if (state.range(0) == 0) {
    p.certified = false;
    p.motion_padding = 0.004;
  } else if (state.range(0) == 1) {
    p.certified = true;
    p.adaptive = false;
    p.max_displacement = static_cast<double>(state.range(1)) * 1e-4;
  } else {
    p.certified = true;
    p.adaptive = true;
    p.coarse_displacement = static_cast<double>(state.range(1)) * 1e-3;
  }
  return p;
}

void BM_MbmMotionCheck(benchmark::State& state) {
  const MbmEdges& m = mbm_edges();
  if (!m.ok) {
    state.SkipWithError("shared Panda model or MBM problems not found");
    return;
  }
  const ArmCheckerParams params = params_for(state);
  // The first kPerFamily problems of each family (list_mbm_problems sorts by family, then id).
  std::vector<std::unique_ptr<ArmChecker<7>>> checkers;
  struct Edge {
    int checker;
    Vec<7> a, b;
  };
  std::vector<Edge> edges;
  Rng rng(7);
  const std::size_t per_family = m.scenes.size() / 7;
  for (std::size_t k = 0; k < m.scenes.size(); ++k) {
    if (k % per_family >= static_cast<std::size_t>(kPerFamily)) continue;
    checkers.push_back(std::make_unique<ArmChecker<7>>(m.model, m.scenes[k], params));
    const ArmChecker<7>& c = *checkers.back();
    const int ci = static_cast<int>(checkers.size()) - 1;
    for (const Vec<7>& from : {to_vec(m.requests[k].start), to_vec(m.requests[k].goal)}) {
      for (int made = 0, tries = 0; made < 32 && tries < 10000; ++tries) {
        Vec<7> to;
        for (int j = 0; j < 7; ++j)
          to[j] = rng.uniform(m.model.joints[static_cast<std::size_t>(j)].lower,
                              m.model.joints[static_cast<std::size_t>(j)].upper);
        const double len = rng.uniform(0.05, 1.0);
        to = from + (to - from) * std::min(1.0, len / distance(from, to));
        if (!c.state_valid(to)) continue;
        edges.push_back({ci, from, to});
        ++made;
      }
    }
  }
  std::size_t i = 0, valid = 0;
  double points = 0.0;
  for (auto _ : state) {
    const Edge& e = edges[i];
    const ArmChecker<7>& c = *checkers[static_cast<std::size_t>(e.checker)];
    const bool ok = c.motion_valid(e.a, e.b);
    benchmark::DoNotOptimize(ok);
    valid += ok;
    i = (i + 1) % edges.size();
  }
  // Points per edge: adaptive, the configurations the check visits (the kernel's count, early
  // exits included); otherwise what a free edge costs (motion_effort: the rake's or the grid's
  // points).
  double effort = 0.0, accepted_points = 0.0;
  std::size_t accepted = 0;
  for (const Edge& e : edges) {
    const ArmChecker<7>& c = *checkers[static_cast<std::size_t>(e.checker)];
    effort += c.motion_effort(e.a, e.b);
    if (params.certified && params.adaptive) {
      const ArmCheckerKernel<7, simd::kNativeLanes> kernel(c.data());
      int n = 0;
      const bool ok = kernel.adaptive_motion_free(e.a, e.b, &n);
      points += n;
      if (ok) accepted_points += n, ++accepted;
    }
  }
  if (!(params.certified && params.adaptive)) points = effort;
  state.counters["valid"] =
      benchmark::Counter(static_cast<double>(valid) / static_cast<double>(state.iterations()));
  state.counters["points"] = points / static_cast<double>(edges.size());
  state.counters["effort"] = effort / static_cast<double>(edges.size());
  if (accepted > 0) state.counters["points_ok"] = accepted_points / static_cast<double>(accepted);
  state.counters["edges"] = static_cast<double>(edges.size());
}
BENCHMARK(BM_MbmMotionCheck)
    ->ArgNames({"mode", "disp"})
    ->Args({0, 0})
    ->Args({1, 80})
    ->Args({2, 50})
    ->Args({2, 100})
    ->Args({2, 200})
    ->Args({2, 400})

    ->Unit(benchmark::kMicrosecond);

// Problems whose start or goal is closer to contact than the minimum end inflation (their
// motions may then fail every certified check), over all of them; timed: one pass.
void BM_MbmEndsTooClose(benchmark::State& state) {
  const MbmEdges& m = mbm_edges();
  if (!m.ok) {
    state.SkipWithError("shared Panda model or MBM problems not found");
    return;
  }
  const ArmCheckerParams certified = arm_planning_checker_params();
  int too_close = 0, invalid = 0;
  for (auto _ : state) {
    too_close = invalid = 0;
    for (std::size_t k = 0; k < m.scenes.size(); ++k) {
      ArmCheckerParams plain;
      const ArmChecker<7> exact(m.model, m.scenes[k], plain);
      ArmCheckerParams padded;
      padded.padding = certified.min_end_inflation;
      const ArmChecker<7> near(m.model, m.scenes[k], padded);
      const Vec<7> s = to_vec(m.requests[k].start), g = to_vec(m.requests[k].goal);
      if (!exact.state_valid(s) || !exact.state_valid(g)) {
        ++invalid;
        continue;
      }
      if (!near.state_valid(s) || !near.state_valid(g)) ++too_close;
    }
  }
  state.counters["problems"] = static_cast<double>(m.scenes.size());
  state.counters["invalid"] = invalid;
  state.counters["ends_too_close"] = too_close;
}
BENCHMARK(BM_MbmEndsTooClose)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace replan
