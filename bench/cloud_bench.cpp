// Point-cloud scenes on the MotionBenchMaker problems (scene0001 of each family): points,
// padding, and the times to sample, filter and build CAPT. Skips when the shared scenes are
// absent (../shared, REPLAN_SHARED_DIR).
#include <benchmark/benchmark.h>

#include "shared_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>

#include "replan/collision/capt.hpp"
#include "replan/collision/cloud_scene.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/deadline.hpp"

namespace replan {
namespace {

const char* const kFamilies[] = {"bookshelf_small", "bookshelf_tall",  "bookshelf_thin", "box", "cage",
                                 "table_pick",      "table_under_pick"};

std::string mbm_scene(int family) {
  return bench::shared_data_path(std::string("mbm/panda/") + kFamilies[family] + "/scene0001.yaml");
}

CloudSceneParams config(int k) {
  switch (k) {
    case 0:
      return {.spacing = 0.02};
    case 1:
      return {.points_per_object = 10000};
    case 2:
      return {.points_per_object = 10000, .filter_spacing = 0.01};
    default:
      return {.spacing = 0.02, .fill_radius = 0.012};
  }
}

// Args: family (0-6, kFamilies order), config (0: spacing 2 cm; 1: 10k points per object;
// 2: 10k per object filtered to 1 cm; 3: 2 cm with the inside filled for spheres >= 1.2 cm).
void BM_CloudScene(benchmark::State& state) {
  const std::string path = mbm_scene(static_cast<int>(state.range(0)));
  if (path.empty()) {
    state.SkipWithError("shared MBM scene not found");
    return;
  }
  const Scene truth = load_moveit_scene(path);
  const CloudSceneParams params = config(static_cast<int>(state.range(1)));
  double sample = 0, filter = 0, build = 0;
  CloudScene cloud;
  std::size_t afforded = 0;
  for (auto _ : state) {
    cloud = make_cloud_scene(truth, params);
    const Stopwatch sw;
    // The Panda's sphere radii (12-80 mm), padded.
    const Capt capt(cloud.scene.points, 0.012 + cloud.padding, 0.08 + cloud.padding);
    build += sw.seconds();
    afforded = capt.afforded_total();
    sample += cloud.sample_seconds;
    filter += cloud.filter_seconds;
  }
  const double n = static_cast<double>(state.iterations());
  state.SetLabel(kFamilies[state.range(0)]);
  state.counters["primitives"] = static_cast<double>(truth.primitive_count());
  state.counters["raw"] = static_cast<double>(cloud.raw_points);
  state.counters["kept"] = static_cast<double>(cloud.kept_points);
  state.counters["padding_mm"] = 1000 * cloud.padding;
  state.counters["sample_ms"] = 1000 * sample / n;
  state.counters["filter_ms"] = 1000 * filter / n;
  state.counters["capt_ms"] = 1000 * build / n;
  state.counters["afforded"] = static_cast<double>(afforded);
}
BENCHMARK(BM_CloudScene)
    ->ArgNames({"family", "config"})
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0, 1, 2, 3}})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace replan
