// The simulated depth camera of the arm's replanning loop: one frame (160x120 rays by
// default) of replan's FR3 at a table with a few moving-obstacle primitives, then the self
// filter and the table filter. The simulator calls this every 20 ms of simulated time.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "replan/arm/depth_camera.hpp"
#include "replan/core/deadline.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {
namespace {

struct Setup {
  RobotModel model;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  Scene scene;  // table + obstacles
  Scene table;  // the known static geometry
};

const Setup& setup() {
  static const Setup s = [] {
    Setup r;
    const std::string dir = std::string(REPLAN_SOURCE_DIR) + "/robots/fr3/";
    r.model = load_robot(dir + "fr3.urdf", dir + "fr3.srdf");
    const double q[7] = {0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8};  // reaching over the table
    r.centres.resize(r.model.spheres.size());
    r.model.sphere_centres(q, r.centres.data());
    for (const RobotSphere& sp : r.model.spheres) r.radii.push_back(sp.radius);
    BoxObstacle table{Vec3{{0.5, 0.0, -0.02}}, Mat3{}, Vec3{{0.6, 0.8, 0.02}}};
    r.table.boxes.push_back(table);
    r.scene.boxes.push_back(table);
    r.scene.boxes.push_back(
        {Vec3{{0.55, 0.25, 0.3}}, rotation_from_rpy(0.2, 0.1, 0.5), Vec3{{0.08, 0.1, 0.06}}});
    r.scene.spheres.push_back({Vec3{{0.45, -0.3, 0.4}}, 0.08});
    r.scene.cylinders.push_back({Vec3{{0.7, -0.05, 0.15}}, Vec3{{0, 0, 1}}, 0.15, 0.05});
    r.scene.capsules.push_back({Vec3{{0.3, 0.4, 0.5}}, Vec3{{0.5, 0.4, 0.6}}, 0.04});
    return r;
  }();
  return s;
}

// Args: noise stddev in mm.
void BM_DepthCameraCapture(benchmark::State& state) {
  const Setup& s = setup();
  DepthCameraParams p;
  p.noise_stddev = 1e-3 * static_cast<double>(state.range(0));
  const DepthCamera camera(p);
  Rng rng(1);
  std::vector<Vec3> cloud;
  std::size_t raw = 0, kept = 0;
  double capture = 0, self = 0, table = 0;
  for (auto _ : state) {
    Stopwatch sw;
    camera.capture(s.scene, s.centres.data(), s.radii.data(), s.centres.size(), rng, cloud);
    capture += sw.seconds();
    raw = cloud.size();
    sw = Stopwatch();
    remove_points_near_spheres(cloud, s.centres.data(), s.radii.data(), s.centres.size(), 0.02);
    self += sw.seconds();
    sw = Stopwatch();
    remove_points_near_scene(cloud, s.table, 0.01);
    table += sw.seconds();
    kept = cloud.size();
    benchmark::DoNotOptimize(cloud.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rays"] = static_cast<double>(p.width * p.height);
  state.counters["robot_spheres"] = static_cast<double>(s.centres.size());
  state.counters["primitives"] = static_cast<double>(s.scene.primitive_count());
  state.counters["raw_points"] = static_cast<double>(raw);
  state.counters["kept_points"] = static_cast<double>(kept);
  state.counters["capture_ms"] = 1000 * capture / n;
  state.counters["self_filter_ms"] = 1000 * self / n;
  state.counters["table_filter_ms"] = 1000 * table / n;
}
BENCHMARK(BM_DepthCameraCapture)->ArgName("noise_mm")->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace replan
