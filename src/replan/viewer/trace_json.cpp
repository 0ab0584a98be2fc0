#include "replan/viewer/trace_json.hpp"

#include <cmath>
#include <cstdint>

#include "replan/incremental/records_json.hpp"

namespace replan {

namespace {

// Rounded to 0.1 mm / 0.1 mrad: the trace stays small and the viewer needs no more.
double r4(double v) { return std::round(v * 1e4) / 1e4; }

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({r4(v[0]), r4(v[1]), r4(v[2])}); }

nlohmann::json rotation(const Mat3& m) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : m.m) a.push_back(r4(x));
  return a;
}

nlohmann::json shape(const MovingObstacle& o) {
  nlohmann::json j{{"name", o.name}};
  switch (o.shape) {
    case ObstacleShape::box:
      j["shape"] = "box", j["half_extents"] = vec(o.half_extents);
      break;
    case ObstacleShape::sphere:
      j["shape"] = "sphere", j["radius"] = r4(o.radius);
      break;
    case ObstacleShape::cylinder:
      j["shape"] = "cylinder", j["radius"] = r4(o.radius), j["half_height"] = r4(o.half_height);
      break;
  }
  return j;
}

}  // namespace

nlohmann::json scenario_spec_json(const ScenarioSpec& spec) {
  const ArmScenario& s = spec.nominal;
  nlohmann::json statics = nlohmann::json::array(), obstacles = nlohmann::json::array();
  for (const StaticObstacle& o : s.statics)
    statics.push_back({{"centre", vec(o.box.centre)},
                       {"half", vec(o.box.half_extents)},
                       {"rotation", rotation(o.box.rotation)}});
  for (const MovingObstacle& o : s.obstacles) {
    nlohmann::json j = shape(o);
    j["rotation"] = rotation(o.rotation);
    if (o.swings) {
      j["swing"] = {vec(o.swing.pivot), vec(o.swing.axis), o.swing.length,
                    o.swing.amplitude,  o.swing.period,    o.swing.phase};
    } else {
      nlohmann::json w = nlohmann::json::array();
      for (std::size_t i = 0; i < o.waypoints.times.size(); ++i)
        w.push_back({o.waypoints.times[i], vec(o.waypoints.centres[i])});
      j["waypoints"] = w;
    }
    obstacles.push_back(j);
  }
  const DepthCameraParams& c = s.camera;
  const ScenarioVariation& v = spec.variation;
  return {{"start", s.start},
          {"goal", s.goal},
          {"duration", s.duration},
          {"statics", statics},
          {"obstacles", obstacles},
          {"camera",
           {vec(c.position), vec(c.target), vec(c.up), c.fov_y, c.width, c.height, c.min_range, c.max_range,
            c.noise_stddev, c.noise_clamp}},
          {"variation", {v.time_shift, v.offset, v.speed_scale, v.size_scale, v.joints}}};
}

nlohmann::json arm_params_json(const ArmReplanningParams& p) {
  nlohmann::json planner_params = nlohmann::json::object();
  for (const auto& [k, v] : p.planner_params) planner_params[k] = v;
  nlohmann::json j = {{"planner", p.planner}, {"planner_params", planner_params}};
  // Every field of the replanning parameter table, as its type (so no field can be left out).
  const ParamValues values = replanning_param_values(p);
  for (const ParamSpec& spec : replanning_param_specs()) {
    const double v = values.at(spec.name);
    if (spec.type == ParamType::boolean)
      j[spec.name] = v != 0.0;
    else if (spec.type == ParamType::integer)
      j[spec.name] = static_cast<std::int64_t>(v);
    else
      j[spec.name] = v;
  }
  j["resolution"] = p.checker.resolution;
  j["motion_padding"] = p.checker.motion_padding;
  j["certified"] = p.checker.certified;
  j["adaptive"] = p.checker.adaptive;
  j["coarse_displacement"] = p.checker.coarse_displacement;
  j["max_displacement"] = p.checker.max_displacement;
  return j;
}

nlohmann::json arm_summary_json(const ArmRunResult& r, const ArmReplanningParams& params) {
  return {{"scenario", r.scenario},
          {"planner", r.planner},
          {"seed", r.seed},
          {"replan_version", replan_version()},
          {"reached_goal", r.reached_goal},
          {"collisions", r.audit.collisions},
          {"time_to_goal", r.time_to_goal},
          {"stopped_time", r.stopped_time},
          {"path_length", r.path_length},
          {"planning_time_p50", r.planning_p50},
          {"planning_time_p99", r.planning_p99},
          {"cycle_time_p50", r.cycle_p50},
          {"cycle_time_p99", r.cycle_p99},
          {"cycle_time_max", r.cycle_max},
          {"capt_time_p50", r.capt_p50},
          {"filter_time_p50", r.filter_p50},
          {"cloud_points_p50", r.points_p50},
          {"cycles", r.cycles},
          {"failed_plans", r.failed_plans},
          {"evasions", r.evasions},
          {"sensor_padding", r.sensor_padding},
          {"speed_padding", r.speed_padding},
          {"max_obstacle_speed", r.max_obstacle_speed},
          {"min_clearance", r.audit.min_clearance},
          {"colliding_time", r.audit.colliding_time},
          {"first_collision", r.audit.first_collision},
          {"first_collision_time", r.audit.first_collision_time},
          {"audit_samples", r.audit.samples},
          {"params", arm_params_json(params)}};
}

nlohmann::json arm_trace_json(const ArmRunResult& r, const ArmScenario& scenario, const RobotModel& robot,
                              const ArmReplanningParams& params) {
  nlohmann::json radii = nlohmann::json::array(), links = nlohmann::json::array(),
                 names = nlohmann::json::array();
  for (const RobotSphere& s : robot.spheres) radii.push_back(r4(s.radius)), links.push_back(s.link);
  for (const RobotLink& l : robot.links) names.push_back(l.name);
  nlohmann::json statics = nlohmann::json::array();
  for (const StaticObstacle& o : scenario.statics)
    statics.push_back({{"name", o.name},
                       {"shape", "box"},
                       {"half_extents", vec(o.box.half_extents)},
                       {"centre", vec(o.box.centre)},
                       {"rotation", rotation(o.box.rotation)}});
  nlohmann::json obstacles = nlohmann::json::array();
  for (const MovingObstacle& o : scenario.obstacles) obstacles.push_back(shape(o));

  nlohmann::json frames = nlohmann::json::array();
  std::vector<Vec3> centres(robot.spheres.size());
  for (const ArmFrame& f : r.frames) {
    robot.sphere_centres(f.q.data(), centres.data());
    nlohmann::json q = nlohmann::json::array(), spheres = nlohmann::json::array(),
                   poses = nlohmann::json::array(), ee = nlohmann::json::array();
    for (double v : f.q) q.push_back(r4(v));
    for (const Vec3& c : centres)
      for (int i = 0; i < 3; ++i) spheres.push_back(r4(c[i]));
    for (const MovingObstacle& o : scenario.obstacles) {
      const Vec3 c = o.centre_at(f.t);
      nlohmann::json pose{r4(c[0]), r4(c[1]), r4(c[2])};
      for (double x : o.rotation.m) pose.push_back(r4(x));
      poses.push_back(pose);
    }
    for (const Vec3& p : f.plan_ee) ee.push_back(vec(p));
    nlohmann::json frame{{"t", r4(f.t)},
                         {"q", q},
                         {"spheres", spheres},
                         {"obstacles", poses},
                         {"status", std::string(to_string(f.status))},
                         {"plan_ee", ee}};
    if (!f.cloud.empty()) {
      nlohmann::json cloud = nlohmann::json::array();
      for (const Vec3& p : f.cloud)
        for (int i = 0; i < 3; ++i) cloud.push_back(r4(p[i]));
      frame["cloud"] = cloud;
    }
    frames.push_back(frame);
  }
  return {{"format", "replan-arm-trace"},
          {"version", 1},
          {"replan_version", replan_version()},
          {"scenario", r.scenario},
          {"planner", r.planner},
          {"seed", r.seed},
          {"control_period", params.control_period},
          {"robot",
           {{"name", robot.name}, {"sphere_radii", radii}, {"sphere_links", links}, {"link_names", names}}},
          {"static_obstacles", statics},
          {"obstacles", obstacles},
          {"frames", frames},
          {"summary", arm_summary_json(r, params)}};
}

}  // namespace replan
