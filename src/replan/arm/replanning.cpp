#include "replan/arm/replanning.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "replan/arm/replanning_cloud_filter.hpp"
#include "replan/arm/replanning_executor.hpp"
#include "replan/arm/replanning_log.hpp"
#include "replan/arm/replanning_map.hpp"
#include "replan/arm/replanning_planner.hpp"
#include "replan/arm/replanning_sensor.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"

namespace replan {

std::string_view to_string(ArmStatus s) {
  switch (s) {
    case ArmStatus::moving:
      return "moving";
    case ArmStatus::holding:
      return "holding";
    case ArmStatus::reached:
      return "reached";
  }
  return "unknown";
}

namespace {

// The working range extends this far beyond the camera's target (m): the far side of the
// workspace the arm sweeps.
constexpr double kWorkingRangeBeyondTarget = 0.5;
// A pixel's footprint on a surface inclined by a to the ray grows as 1 / cos(a): 1.5 covers
// surfaces up to ~48 degrees from facing the camera.
constexpr double kFootprintSlantFactor = 1.5;

}  // namespace

double default_sensor_padding(const DepthCameraParams& camera, const ArmReplanningParams& params) {
  const DepthCamera cam(camera);
  const double range = distance(camera.position, camera.target) + kWorkingRangeBeyondTarget;
  return kFootprintSlantFactor * cam.pixel_pitch() * range + params.cloud_spacing +
         camera.noise_clamp * camera.noise_stddev;
}

namespace {

void check_params(const ArmReplanningParams& p) {
  // Every parameter finite and in a range that keeps the loop's arithmetic sane (cycle counts,
  // shadow points per ray, audit samples); the ranges are far beyond any useful setting.
  auto in = [](double v, double lo, double hi, bool lo_open, const char* name, const char* unit) {
    if ((lo_open ? v > lo : v >= lo) && v <= hi) return;
    std::ostringstream s;
    s << "arm replanning: parameter '" << name << "' must be in " << (lo_open ? "(" : "[") << lo << ", " << hi
      << "]" << unit << " (got " << v << ")";
    throw Error(s.str());
  };
  in(p.control_period, 1e-3, 1.0, false, "control_period", " s");
  in(p.planning_budget, 0.0, kMaxScenarioSeconds, true, "planning_budget", " s");
  in(p.audit_step, 1e-5, 1.0, false, "audit_step", " m");
  in(p.planning_iterations, 0.0, 1e9, false, "planning_iterations", "");
  in(p.obstacle_speed_bound, 0.0, 10 * kMaxObstacleSpeed, false, "obstacle_speed_bound", " m/s");
  in(p.cloud_spacing, 0.0, kMaxSceneLength, false, "cloud_spacing", " m");
  in(p.self_filter_margin, 0.0, kMaxSceneLength, false, "self_filter_margin", " m");
  in(p.static_filter_margin, 0.0, kMaxSceneLength, false, "static_filter_margin", " m");
  in(p.shadow_depth, 0.0, kMaxSceneLength, false, "shadow_depth", " m");
  if (p.shadow_depth > 0.0) {
    in(p.shadow_spacing, 0.0, kMaxSceneLength, true, "shadow_spacing", " m");
    if (!(p.shadow_depth / p.shadow_spacing <= 1000.0))
      throw Error(
          "arm replanning: parameters 'shadow_depth' / 'shadow_spacing' must be at most 1000 (shadow "
          "points per ray)");
  }
  if (p.sensor_padding >= 0.0 || !std::isfinite(p.sensor_padding))
    in(p.sensor_padding, 0.0, kMaxSceneLength, false, "sensor_padding", " m (< 0: derived from the camera)");
  in(p.speed_padding_periods, 0.0, 1000.0, false, "speed_padding_periods", "");
  in(p.evade_samples, 1.0, 100000.0, false, "evade_samples", "");
}

// A scenario built in code (or varied) as a file would be bounded: a duration the loop can
// count in cycles, obstacles that move at a bounded speed (the audit samples by it).
void check_scenario(const ArmScenario& s) {
  const std::string where = "scenario '" + printable(s.name) + "'";
  if (!(s.duration > 0.0 && s.duration <= kMaxScenarioSeconds))
    throw Error(where + ": duration must be in (0, " + std::to_string(static_cast<int>(kMaxScenarioSeconds)) +
                "] s");
  for (const MovingObstacle& o : s.obstacles) {
    // A variation scales a file's speeds by less than 2.
    if (!(o.max_speed() <= 2 * kMaxObstacleSpeed))
      throw Error(where + ": obstacle '" + printable(o.name) + "' moves faster than " +
                  std::to_string(static_cast<int>(2 * kMaxObstacleSpeed)) + " m/s");
    if (o.swings && !(o.swing.period >= kMinSwingPeriod / 2))
      throw Error(where + ": obstacle '" + printable(o.name) + "' swings with a period below " +
                  std::to_string(kMinSwingPeriod / 2) + " s");
  }
}

}  // namespace

namespace {

// Any finite value is accepted here: check_params checks the ranges, also of structs filled
// in code.
const ParamTable<ArmReplanningParams>& replanning_table() {
  using P = ArmReplanningParams;
  constexpr double big = std::numeric_limits<double>::max();
  static const ParamTable<P> t =
      ParamTable<P>()
          .add<&P::control_period>("control_period", -big, big, "s per control period")
          .add<&P::planning_budget>("planning_budget", -big, big, "s of wall time per plan")
          .add<&P::planning_iterations>("planning_iterations", -big, big,
                                        "> 0: stop each plan after this many planner iterations")
          .add<&P::obstacle_speed_bound>("obstacle_speed_bound", -big, big,
                                         "m/s the map assumes obstacles never exceed")
          .add<&P::cloud_spacing>("cloud_spacing", -big, big,
                                  "m: kept cloud points are at least this far apart")
          .add<&P::self_filter_margin>("self_filter_margin", -big, big,
                                       "m: points this close to a robot sphere are the robot")
          .add<&P::static_filter_margin>("static_filter_margin", -big, big,
                                         "m: points this close to the table are the table")
          .add<&P::shadow_depth>("shadow_depth", -big, big, "m behind each seen point assumed occupied")
          .add<&P::shadow_spacing>("shadow_spacing", -big, big, "m between shadow points along a ray")
          .add<&P::sensor_padding>("sensor_padding", -big, big, "m; < 0: derived from the camera")
          .add<&P::audit_step>("audit_step", -big, big, "m: the audit's largest motion between samples")
          .add<&P::speed_padding_periods>("speed_padding_periods", -big, big,
                                          "periods of obstacle motion the map pads the cloud by")
          .add<&P::evade_samples>("evade_samples", -big, big,
                                  "configurations sampled within one period's reach")
          .add<&P::evade>("evade", 0, 1,
                          "1 = inside the padded map, move to the sampled configuration of most clearance")
          .add<&P::record_cloud>("record_cloud", 0, 1, "1 = trace frames carry the filtered cloud");
  return t;
}

}  // namespace

const std::vector<ParamSpec>& replanning_param_specs() {
  static const std::vector<ParamSpec> specs = replanning_table().specs();
  return specs;
}

ParamValues replanning_param_values(const ArmReplanningParams& p) { return replanning_table().values(p); }

const std::vector<std::string>& replanning_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ParamSpec& s : replanning_table().specs()) v.push_back(s.name);
    return v;
  }();
  return names;
}

void set_replanning_param(ArmReplanningParams& p, const std::string& name, double value,
                          const std::string& where) {
  for (const ParamSpec& s : replanning_table().specs()) {
    if (s.name != name) continue;
    if (!std::isfinite(value)) throw Error(where + ": replanning parameter '" + name + "' must be finite");
    if (s.type == ParamType::boolean && value != 0.0 && value != 1.0)
      throw Error(where + ": replanning parameter '" + name + "' must be 0 or 1");
    replanning_table().set(p, name, value);
    return;
  }
  std::string known;
  for (const std::string& n : replanning_param_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error(where + ": unknown replanning parameter '" + name + "' (known: " + known + ")");
}

namespace {

std::vector<double> velocity_limits(const RobotModel& robot) {
  std::vector<double> vmax;
  for (const RobotJoint& j : robot.joints) {
    if (!(j.velocity > 0.0))
      throw Error("arm replanning: joint '" + j.name + "' of '" + robot.urdf_file +
                  "' has no velocity limit");
    vmax.push_back(j.velocity);
  }
  return vmax;
}

template <int D>
Vec<D> to_vec(const std::vector<double>& q) {
  Vec<D> v{};
  for (int j = 0; j < D; ++j) v[j] = q[static_cast<std::size_t>(j)];
  return v;
}

// The start and the goal within the joint limits and clear of the known geometry.
template <int D>
void check_endpoints(const RobotModel& robot, const ArmScenario& scenario, const Scene& known,
                     const ArmReplanningParams& params) {
  const std::size_t dof = static_cast<std::size_t>(D);
  if (scenario.start.size() != dof || scenario.goal.size() != dof)
    throw Error("scenario '" + scenario.name + "': start and goal need " + std::to_string(D) +
                " joint values");
  ArmCheckerParams plain;
  plain.resolution = params.checker.resolution;
  const ArmChecker<D> table_only(robot, known, plain);
  if (!table_only.state_valid(to_vec<D>(scenario.start)))
    throw Error("scenario '" + scenario.name + "': the start is out of the joint limits or collides");
  if (!table_only.state_valid(to_vec<D>(scenario.goal)))
    throw Error("scenario '" + scenario.name + "': the goal is out of the joint limits or collides");
}

template <class F>
double timed(F&& f) {
  const Stopwatch watch;
  f();
  return watch.seconds();
}

// The loop for a robot of D joints: sensor -> cloud filter -> map -> plan -> log -> executor.
template <int D>
ArmRunResult run_pipeline(const RobotModel& robot, const ArmScenario& scenario,
                          const ArmReplanningParams& params, std::uint64_t seed) {
  const std::vector<double> vmax = velocity_limits(robot);
  const Scene known = scenario.static_scene();
  check_endpoints<D>(robot, scenario, known, params);
  const double T = params.control_period;
  const double sensor_padding =
      params.sensor_padding >= 0.0 ? params.sensor_padding : default_sensor_padding(scenario.camera, params);
  const double speed_padding = params.obstacle_speed_bound * params.speed_padding_periods * T;

  ArmMap<D> map(robot, known, params.checker, sensor_padding, speed_padding);
  ArmPlanStage<D> planner(params, vmax, derive_seed(seed, 1));
  ArmSensor sensor(robot, scenario.camera, derive_seed(seed, 2));
  const CloudFilter filter(params, known, scenario.camera.position);
  ArmRunLog log(robot, params.record_cloud);
  ArmRunRecord& rec = log.record();
  rec.scenario = scenario.name;
  rec.planner = params.planner;
  rec.seed = seed;
  rec.control_period = T;
  rec.duration = scenario.duration;
  rec.sensor_padding = sensor_padding;
  rec.speed_padding = speed_padding;
  rec.max_obstacle_speed = scenario.max_obstacle_speed();
  ArmExecutor executor(scenario.start, scenario.goal, rec.executed);

  const long max_cycles = static_cast<long>(std::ceil(scenario.duration / T));
  for (long k = 0; k < max_cycles; ++k) {
    const double tk = static_cast<double>(k) * T, tn = tk + T;
    executor.begin(tk, tn);
    ArmCycle c;
    c.t = tk;
    c.holding = executor.holding();
    c.reached = executor.arrives();
    std::vector<Vec3>& cloud = sensor.capture(scenario.scene_at(tk), executor.q_now());
    c.raw_points = cloud.size();
    c.filter_seconds = timed([&] { filter.apply(cloud, sensor.robot_spheres(), map.points()); });
    c.points = map.points().size();
    c.capt_seconds = timed([&] { map.build(); });
    const ArmPlanOutcome plan = planner.plan(map, executor.q_next(), tn, scenario.goal, executor.next());
    c.planned = plan.planned;
    c.status = plan.status;
    c.evaded = plan.evaded;
    c.new_motion = plan.new_motion;
    c.plan_cost = plan.cost;
    c.plan_seconds = plan.seconds;
    c.cycle_seconds = c.filter_seconds + c.capt_seconds + c.plan_seconds;
    log.cycle(c, executor.q_now(), executor.path(), map.points());
    if (executor.advance()) {
      log.arrival(executor.arrival_time(), scenario.goal);
      break;
    }
  }
  rec.audit = audit_motion(robot, scenario, rec.executed, params.audit_step);

  ArmRunResult r;
  static_cast<ArmRunSummary&>(r) = summarize(rec);
  static_cast<ArmRunRecord&>(r) = std::move(rec);
  return r;
}

}  // namespace

ArmRunResult run_arm_replanning(const RobotModel& robot, const ArmScenario& scenario,
                                const ArmReplanningParams& params, std::uint64_t seed) {
  check_params(params);
  check_scenario(scenario);
  return dispatch_arm_dim(robot.dof(), "arm replanning: robot '" + robot.name + "'", [&](auto dim) {
    return run_pipeline<decltype(dim)::value>(robot, scenario, params, seed);
  });
}

}  // namespace replan
