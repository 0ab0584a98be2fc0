// CAPT on large clouds (2 million points, and a few smaller): the time to make the cloud, to filter
// it, to build the tree, the bytes the tree owns, the process's peak memory, and the query cost
// per sphere (the timed loop). Run one at a time so that the peak belongs to that cloud:
//
//   build/release/bench/replan_bench --benchmark_filter='CaptHugeCloud/cloud:0/points:2000000'
//
// Clouds: 0 a table with legs and objects (no data needed), 1 a long 0.7 x 0.7 m box at 2 cm,
// 2 MotionBenchMaker table_pick scene0001 (skips without the shared data). Each is
// make_cloud_scene's cover at the spacing that gives about the requested points; the CAPT is
// built for the Panda's radii (12-80 mm) plus the cloud's padding.
#include <benchmark/benchmark.h>

#include "capt_queries.hpp"
#include "shared_data.hpp"
#include "table_scene.hpp"

#include <sys/resource.h>

#include <cmath>
#include <ctime>

#include "replan/collision/capt.hpp"
#include "replan/collision/cloud_scene.hpp"
#include "replan/collision/point_cloud.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"

namespace replan {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// A cloud kind and the spacing that gives it about `points` points (points ~ 1 / spacing^2).
bool cloud_truth(int kind, double points, Scene& s, double& spacing) {
  const Mat3 id = rotation_from_rpy(0.0, 0.0, 0.0);
  switch (kind) {
    case 0:
      s = testing_support::table_scene();
      spacing = 0.0072 * std::sqrt(55081.0 / points);
      return true;
    case 1:  // 0.7 M points at 100 m long
      s.boxes.push_back(BoxObstacle{{}, id, Vec3{{0.35, 0.35, 50.0 * points / 702452.0}}});
      spacing = 0.02;
      return true;
    default: {
      const std::string path = bench::shared_data_path("mbm/panda/table_pick/scene0001.yaml");
      if (path.empty()) return false;
      s = load_moveit_scene(path);
      spacing = 0.02 * std::sqrt(17840.0 / points);
      return true;
    }
  }
}

// Args: cloud kind (above), points.
void BM_CaptHugeCloud(benchmark::State& state) {
  Scene truth;
  double spacing = 0.0;
  if (!cloud_truth(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)), truth, spacing)) {
    state.SkipWithError("shared MBM scene not found");
    return;
  }
  double cpu = cpu_seconds();
  Stopwatch wall;
  const CloudScene cloud = make_cloud_scene(truth, {.spacing = spacing});
  const double sample_cpu = cpu_seconds() - cpu, sample_wall = wall.seconds();
  const double rss_cloud = peak_rss_mb();

  // The filter at half the spacing: it keeps about every point, so it does the most work.
  cpu = cpu_seconds();
  wall = Stopwatch();
  const std::size_t kept = filter_point_cloud(cloud.scene.points, {.min_spacing = 0.5 * spacing}).size();
  const double filter_cpu = cpu_seconds() - cpu, filter_wall = wall.seconds();
  const double rss_filter = peak_rss_mb();

  cpu = cpu_seconds();
  wall = Stopwatch();
  const double r_min = 0.012 + cloud.padding, r_max = 0.08 + cloud.padding;
  const Capt capt(cloud.scene.points, r_min, r_max);
  const double build_cpu = cpu_seconds() - cpu, build_wall = wall.seconds();

  const CaptLayout t = capt.layout();
  bench::time_capt_queries(
      state, capt,
      bench::spheres_around(Vec3{{t.lo[0], t.lo[1], t.lo[2]}}, Vec3{{t.hi[0], t.hi[1], t.hi[2]}}, r_min,
                            r_max, std::size_t{1} << 16, 4));
  const double n = static_cast<double>(capt.size());
  state.counters["points"] = n;
  state.counters["spacing_mm"] = 1000 * spacing;
  state.counters["sample_s"] = sample_cpu;
  state.counters["sample_wall_s"] = sample_wall;
  state.counters["filter_s"] = filter_cpu;
  state.counters["filter_wall_s"] = filter_wall;
  state.counters["filter_kept"] = static_cast<double>(kept);
  state.counters["build_s"] = build_cpu;
  state.counters["build_wall_s"] = build_wall;
  state.counters["entries_per_point"] = static_cast<double>(capt.afforded_total()) / n;
  state.counters["capt_bytes_per_point"] = static_cast<double>(capt.memory_bytes()) / n;
  state.counters["capt_mb"] = static_cast<double>(capt.memory_bytes()) / (1 << 20);
  state.counters["peak_rss_cloud_mb"] = rss_cloud;
  state.counters["peak_rss_filter_mb"] = rss_filter;
  state.counters["peak_rss_mb"] = peak_rss_mb();
}
// 2 M points of each cloud, and the smaller ones of docs/measurements.md.
BENCHMARK(BM_CaptHugeCloud)
    ->ArgNames({"cloud", "points"})
    ->ArgsProduct({{0, 1, 2}, {2000000}})
    ->Args({0, 55081})
    ->Args({0, 218976})
    ->Args({0, 1100000})
    ->Args({1, 702452})
    ->Args({1, 1100000})
    ->Iterations(4000000)
    ->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace replan
