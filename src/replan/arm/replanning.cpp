#include "replan/arm/replanning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "replan/collision/point_cloud.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"
#include "replan/core/statistics.hpp"

namespace replan {

std::string_view to_string(ArmStatus s) {
  switch (s) {
    case ArmStatus::moving: return "moving";
    case ArmStatus::holding: return "holding";
    case ArmStatus::reached: return "reached";
  }
  return "unknown";
}

double default_sensor_padding(const DepthCameraParams& camera, const ArmReplanningParams& params) {
  const DepthCamera cam(camera);
  const double range = distance(camera.position, camera.target) + 0.5;
  return 1.5 * cam.pixel_pitch() * range + params.cloud_spacing + camera.noise_clamp * camera.noise_stddev;
}

namespace {

using Knots = std::vector<TimedConfig>;

std::vector<double> config_at(const Knots& k, double t) {
  if (t <= k.front().t) return k.front().q;
  if (t >= k.back().t) return k.back().q;
  std::size_t i = 1;
  while (k[i].t < t) ++i;
  const double u = (t - k[i - 1].t) / (k[i].t - k[i - 1].t);
  std::vector<double> q(k[i].q.size());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = k[i - 1].q[j] + u * (k[i].q[j] - k[i - 1].q[j]);
  return q;
}

// Where to go when the arm is inside the padded map: among configurations sampled within one
// period's reach, one whose end keeps the best clearance level that beats the start's, over a
// motion no closer than the start's level. Not found: nothing within reach does better.
struct Evasion {
  bool found = false;
  Vec<kArmDof> target{};
};

Evasion evade(ArmChecker7& checker, const Vec<kArmDof>& from, const std::vector<double>& reach,
              const std::vector<double>& levels, std::vector<Vec<kArmDof>>& samples, Rng& rng) {
  std::size_t start_level = levels.size();  // the best level `from` is valid at (none: size)
  for (std::size_t i = 0; i < levels.size() && start_level == levels.size(); ++i) {
    checker.set_cloud_padding(levels[i]);
    if (checker.state_valid(from)) start_level = i;
  }
  if (start_level == 0) return {};
  const auto& robot = checker.robot();
  for (Vec<kArmDof>& q : samples)
    for (int j = 0; j < kArmDof; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      q[j] = std::clamp(from[j] + rng.uniform(-reach[jj], reach[jj]), static_cast<double>(robot.lower[jj]),
                        static_cast<double>(robot.upper[jj]));
    }
  // A motion leaves a start that is valid at no level through colliding states: only the end counts.
  const double motion_level = start_level < levels.size() ? levels[start_level] : -1.0;
  for (std::size_t i = 0; i < start_level; ++i)
    for (const Vec<kArmDof>& q : samples) {
      checker.set_cloud_padding(levels[i]);
      if (!checker.state_valid(q)) continue;
      if (motion_level >= 0.0) {
        checker.set_cloud_padding(motion_level);
        if (!checker.motion_valid(from, q)) continue;
      }
      return {true, q};
    }
  return {};
}

// The path timed at the joint velocity limits: each segment takes as long as its slowest joint.
Knots timed_path(const Path<kArmDof>& path, double t0, const std::vector<double>& vmax) {
  Knots k;
  double t = t0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      double dt = 0.0;
      for (int j = 0; j < kArmDof; ++j)
        dt = std::max(dt, std::abs(path[i][j] - path[i - 1][j]) / vmax[static_cast<std::size_t>(j)]);
      if (dt <= 0.0) continue;  // a repeated waypoint
      t += dt;
    }
    k.push_back({t, std::vector<double>(path[i].x.begin(), path[i].x.end())});
  }
  return k;
}

double percentile(const std::vector<double>& v, double p) { return v.empty() ? 0.0 : quantile(v, p); }

Vec<kArmDof> to_vec(const std::vector<double>& q) {
  Vec<kArmDof> v{};
  for (int j = 0; j < kArmDof; ++j) v[j] = q[static_cast<std::size_t>(j)];
  return v;
}

bool same_config(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t j = 0; j < a.size(); ++j)
    if (std::abs(a[j] - b[j]) > 1e-9) return false;
  return true;
}

// The hand's position (the tool centre point link, else the last link).
class HandPoint {
 public:
  explicit HandPoint(const RobotModel& m) : model_(m), frames_(static_cast<std::size_t>(m.bodies())) {
    link_ = m.link_index("fr3_hand_tcp");
    if (link_ < 0) link_ = m.link_index("panda_hand_tcp");
    if (link_ < 0) link_ = static_cast<int>(m.links.size()) - 1;
  }
  Vec3 at(const std::vector<double>& q) {
    model_.body_frames(q.data(), frames_.data());
    const RobotLink& l = model_.links[static_cast<std::size_t>(link_)];
    return (frames_[static_cast<std::size_t>(l.body)] * l.pose).translation;
  }

 private:
  const RobotModel& model_;
  std::vector<RigidTransform> frames_;
  int link_ = 0;
};

// The hand along the rest of the path from time `from`, a point every 0.1 rad.
std::vector<Vec3> hand_path(const Knots& k, double from, HandPoint& hand) {
  std::vector<double> prev = config_at(k, from), q(prev.size());
  std::vector<Vec3> out{hand.at(prev)};
  for (const TimedConfig& knot : k) {
    if (knot.t <= from) continue;
    double d = 0.0;
    for (std::size_t j = 0; j < q.size(); ++j) d += (knot.q[j] - prev[j]) * (knot.q[j] - prev[j]);
    const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(d) / 0.1)));
    for (int s = 1; s <= n; ++s) {
      const double u = static_cast<double>(s) / n;
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = prev[j] + u * (knot.q[j] - prev[j]);
      out.push_back(hand.at(q));
    }
    prev = knot.q;
  }
  return out;
}

void check_params(const ArmReplanningParams& p) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw Error(std::string("arm replanning: parameter '") + name + "' must be positive and finite");
  };
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw Error(std::string("arm replanning: parameter '") + name + "' must be non-negative and finite");
  };
  positive(p.control_period, "control_period");
  positive(p.planning_budget, "planning_budget");
  positive(p.audit_step, "audit_step");
  non_negative(p.planning_iterations, "planning_iterations");
  non_negative(p.obstacle_speed_bound, "obstacle_speed_bound");
  non_negative(p.cloud_spacing, "cloud_spacing");
  non_negative(p.self_filter_margin, "self_filter_margin");
  non_negative(p.static_filter_margin, "static_filter_margin");
  non_negative(p.shadow_depth, "shadow_depth");
  if (p.shadow_depth > 0.0) positive(p.shadow_spacing, "shadow_spacing");
  non_negative(p.speed_padding_periods, "speed_padding_periods");
  if (!(p.evade_samples >= 1.0 && p.evade_samples <= 100000.0))
    throw Error("arm replanning: parameter 'evade_samples' must be in [1, 100000]");
  if (p.control_period > 1.0) throw Error("arm replanning: parameter 'control_period' must be at most 1 s");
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
          .add<&P::obstacle_speed_bound>("obstacle_speed_bound", -big, big, "m/s the map assumes obstacles never exceed")
          .add<&P::cloud_spacing>("cloud_spacing", -big, big, "m: kept cloud points are at least this far apart")
          .add<&P::self_filter_margin>("self_filter_margin", -big, big, "m: points this close to a robot sphere are the robot")
          .add<&P::static_filter_margin>("static_filter_margin", -big, big, "m: points this close to the table are the table")
          .add<&P::shadow_depth>("shadow_depth", -big, big, "m behind each seen point assumed occupied")
          .add<&P::shadow_spacing>("shadow_spacing", -big, big, "m between shadow points along a ray")
          .add<&P::sensor_padding>("sensor_padding", -big, big, "m; < 0: derived from the camera")
          .add<&P::audit_step>("audit_step", -big, big, "m: the audit's largest motion between samples")
          .add<&P::speed_padding_periods>("speed_padding_periods", -big, big,
                                          "periods of obstacle motion the map pads the cloud by")
          .add<&P::evade_samples>("evade_samples", -big, big, "configurations sampled within one period's reach")
          .add<&P::evade>("evade", 0, 1, "1 = inside the padded map, move to the sampled configuration of most clearance")
          .add<&P::record_cloud>("record_cloud", 0, 1, "1 = trace frames carry the filtered cloud");
  return t;
}

}  // namespace

const std::vector<std::string>& replanning_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ParamSpec& s : replanning_table().specs()) v.push_back(s.name);
    return v;
  }();
  return names;
}

void set_replanning_param(ArmReplanningParams& p, const std::string& name, double value, const std::string& where) {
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

ArmRunResult run_arm_replanning(const RobotModel& robot, const ArmScenario& scenario,
                                const ArmReplanningParams& params, std::uint64_t seed) {
  check_params(params);
  if (robot.dof() != kArmDof)
    throw Error("arm replanning: robot '" + robot.name + "' has " + std::to_string(robot.dof()) + " joints, need 7");
  std::vector<double> vmax;
  for (const RobotJoint& j : robot.joints) {
    if (!(j.velocity > 0.0))
      throw Error("arm replanning: joint '" + j.name + "' of '" + robot.urdf_file + "' has no velocity limit");
    vmax.push_back(j.velocity);
  }
  const std::size_t dof = static_cast<std::size_t>(kArmDof);
  if (scenario.start.size() != dof || scenario.goal.size() != dof)
    throw Error("scenario '" + scenario.name + "': start and goal need 7 joint values");

  ArmRunResult r;
  r.scenario = scenario.name;
  r.planner = params.planner;
  r.seed = seed;
  r.max_obstacle_speed = scenario.max_obstacle_speed();
  const double T = params.control_period;
  r.sensor_padding = params.sensor_padding >= 0.0 ? params.sensor_padding
                                                  : default_sensor_padding(scenario.camera, params);
  r.speed_padding = params.obstacle_speed_bound * params.speed_padding_periods * T;

  const Scene known = scenario.static_scene();
  {
    ArmCheckerParams plain;
    plain.resolution = params.checker.resolution;
    const ArmChecker7 table_only(robot, known, plain);
    if (!table_only.state_valid(to_vec(scenario.start)))
      throw Error("scenario '" + scenario.name + "': the start is out of the joint limits or collides");
    if (!table_only.state_valid(to_vec(scenario.goal)))
      throw Error("scenario '" + scenario.name + "': the goal is out of the joint limits or collides");
  }
  ArmCheckerParams full = params.checker;
  full.cloud_padding = r.sensor_padding + r.speed_padding;
  full.cloud_padding_min = 0.0;  // evasion grades clearance down to the bare cloud
  ArmChecker7 checker(robot, known, full);
  // Clearance levels for evasion, best first: the planning padding, then less.
  const std::vector<double> levels = {full.cloud_padding, r.sensor_padding + 0.5 * r.speed_padding,
                                      r.sensor_padding, 0.5 * r.sensor_padding, 0.0};
  std::vector<double> reach;  // per joint, within one period at the velocity limits
  for (double v : vmax) reach.push_back(0.95 * v * T);
  std::vector<Vec<kArmDof>> samples(static_cast<std::size_t>(params.evade_samples));

  ParamValues overrides = params.planner_params;
  if (params.planning_iterations > 0) overrides["max_iterations"] = params.planning_iterations;
  std::unique_ptr<ArmPlanner> planner = make_arm_planner(params.planner, overrides);
  const DepthCamera camera(scenario.camera);
  Rng plan_rng(derive_seed(seed, 1)), noise_rng(derive_seed(seed, 2));
  HandPoint hand(robot);

  std::vector<Vec3> centres(robot.spheres.size()), cloud;
  std::vector<double> radii;
  for (const RobotSphere& s : robot.spheres) radii.push_back(s.radius);
  Scene map = known;
  Knots cur{{0.0, scenario.start}};  // the first period: holding while the first plan is made
  r.executed.push_back(cur.front());
  std::vector<double> plan_times, cycle_times, capt_times, filter_times, point_counts;

  auto self_filter = [&](std::vector<Vec3>& pts) {
    remove_points_near_spheres(pts, centres.data(), radii.data(), centres.size(), params.self_filter_margin);
    remove_points_near_scene(pts, known, params.static_filter_margin);
  };

  const long max_cycles = static_cast<long>(std::ceil(scenario.duration / T));
  for (long k = 0; k < max_cycles; ++k) {
    const double tk = static_cast<double>(k) * T, tn = tk + T;
    const std::vector<double> q_now = config_at(cur, tk);
    const std::vector<double> q_next = config_at(cur, tn);
    const bool holding = cur.size() == 1;

    // 1. Sense the true world at t_k.
    robot.sphere_centres(q_now.data(), centres.data());
    camera.capture(scenario.scene_at(tk), centres.data(), radii.data(), centres.size(), noise_rng, cloud);
    ArmCycle c;
    c.t = tk;
    c.raw_points = cloud.size();

    // 2. Filter: the robot, the table, spacing, then shadows behind what is seen (from the
    // thinned points: the spacing is part of the sensor padding), and spacing again.
    const Stopwatch filter_watch;
    self_filter(cloud);
    PointCloudFilter spacing;
    spacing.min_spacing = params.cloud_spacing;
    spacing.origin = scenario.camera.position;
    map.points = filter_point_cloud(cloud, spacing);
    if (params.shadow_depth > 0.0) {
      const int n = static_cast<int>(std::floor(params.shadow_depth / params.shadow_spacing));
      cloud.clear();
      for (const Vec3& p : map.points) {
        const Vec3 ray = p - scenario.camera.position;
        const Vec3 dir = (1.0 / norm(ray)) * ray;
        for (int i = 1; i <= n; ++i) cloud.push_back(p + (i * params.shadow_spacing) * dir);
      }
      self_filter(cloud);
      cloud.insert(cloud.end(), map.points.begin(), map.points.end());
      map.points = filter_point_cloud(cloud, spacing);
    }
    c.filter_seconds = filter_watch.seconds();
    c.points = map.points.size();

    // 3. CAPT.
    const Stopwatch capt_watch;
    checker.set_scene(map);
    c.capt_seconds = capt_watch.seconds();

    // 4. Plan from where the arm will be at t_{k+1}.
    Knots next{{tn, q_next}};
    const bool at_goal = same_config(q_next, scenario.goal);
    if (!at_goal) {
      c.planned = true;
      const Stopwatch plan_watch;
      checker.set_cloud_padding(levels.front());
      if (params.evade && !checker.state_valid(to_vec(q_next))) {
        c.status = PlanStatus::invalid_start;
        const Evasion e = evade(checker, to_vec(q_next), reach, levels, samples, plan_rng);
        checker.set_cloud_padding(levels.front());
        if (e.found) {
          c.evaded = true;
          ++r.evasions;
          next = timed_path(Path<kArmDof>{to_vec(q_next), e.target}, tn, vmax);
        }
      } else {
        const Problem<kArmDof> problem = arm_problem(checker, q_next, scenario.goal);
        const double budget = params.planning_iterations > 0 ? 1.0 : params.planning_budget;
        const PlanResult<kArmDof> res = planner->solve(problem, checker, Deadline::in(budget), plan_rng);
        c.status = res.status;
        if (res.solved()) {
          c.plan_cost = res.cost;
          next = timed_path(res.path, tn, vmax);
        }
      }
      c.plan_seconds = plan_watch.seconds();
      if (!c.evaded && next.size() == 1) ++r.failed_plans;
      plan_times.push_back(c.plan_seconds);
    }
    c.cycle_seconds = c.filter_seconds + c.capt_seconds + c.plan_seconds;
    cycle_times.push_back(c.cycle_seconds);
    capt_times.push_back(c.capt_seconds);
    filter_times.push_back(c.filter_seconds);
    point_counts.push_back(static_cast<double>(c.points));
    r.cycle_log.push_back(c);

    // The trace frame at t_k: the arm, and the path it is following.
    ArmFrame f;
    f.t = tk;
    f.q = q_now;
    f.status = holding ? ArmStatus::holding : ArmStatus::moving;
    f.plan_ee = hand_path(cur, tk, hand);
    if (params.record_cloud) f.cloud = map.points;
    r.frames.push_back(std::move(f));

    // 5. Execute [t_k, t_{k+1}] along the current plan.
    if (holding && k > 0) r.stopped_time += T;
    const bool reaches = !holding && cur.back().t <= tn && same_config(cur.back().q, scenario.goal);
    for (const TimedConfig& knot : cur)
      if (knot.t > tk && knot.t < tn) r.executed.push_back(knot);
    if (reaches) {
      if (r.executed.back().t < cur.back().t) r.executed.push_back(cur.back());
      r.reached_goal = true;
      r.time_to_goal = cur.back().t;
      ArmFrame last;
      last.t = cur.back().t;
      last.q = scenario.goal;
      last.status = ArmStatus::reached;
      r.frames.push_back(std::move(last));
      break;
    }
    r.executed.push_back({tn, q_next});
    cur = std::move(next);
  }
  if (!r.reached_goal) r.time_to_goal = scenario.duration;

  r.cycles = r.cycle_log.size();
  for (std::size_t i = 1; i < r.executed.size(); ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < dof; ++j) {
      const double d = r.executed[i].q[j] - r.executed[i - 1].q[j];
      s += d * d;
    }
    r.path_length += std::sqrt(s);
  }
  r.planning_p50 = percentile(plan_times, 0.5);
  r.planning_p99 = percentile(plan_times, 0.99);
  r.cycle_p50 = percentile(cycle_times, 0.5);
  r.cycle_p99 = percentile(cycle_times, 0.99);
  r.cycle_max = cycle_times.empty() ? 0.0 : *std::max_element(cycle_times.begin(), cycle_times.end());
  r.capt_p50 = percentile(capt_times, 0.5);
  r.filter_p50 = percentile(filter_times, 0.5);
  r.points_p50 = percentile(point_counts, 0.5);
  r.audit = audit_motion(robot, scenario, r.executed, params.audit_step);
  return r;
}

}  // namespace replan
