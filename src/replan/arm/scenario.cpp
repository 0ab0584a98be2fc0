#include "replan/arm/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"
#include "replan/core/random.hpp"

namespace replan {

Vec3 MovingObstacle::centre_at(double t) const {
  if (swings) {
    const double angle = swing.amplitude * std::sin(2.0 * M_PI * t / swing.period + swing.phase);
    // Hanging straight down at angle 0, turned about the axis through the pivot.
    return swing.pivot + rotation_about(swing.axis, angle) * Vec3{{0, 0, -swing.length}};
  }
  const auto& ts = waypoints.times;
  if (t <= ts.front()) return waypoints.centres.front();
  if (t >= ts.back()) return waypoints.centres.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  const double u = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
  return waypoints.centres[i - 1] + u * (waypoints.centres[i] - waypoints.centres[i - 1]);
}

double MovingObstacle::max_speed() const {
  if (swings) return swing.length * std::abs(swing.amplitude) * 2.0 * M_PI / swing.period;
  double v = 0.0;
  for (std::size_t i = 1; i < waypoints.times.size(); ++i)
    v = std::max(v, distance(waypoints.centres[i], waypoints.centres[i - 1]) /
                        (waypoints.times[i] - waypoints.times[i - 1]));
  return v;
}

double MovingObstacle::extent() const {
  switch (shape) {
    case ObstacleShape::sphere:
      return radius;
    case ObstacleShape::box:
      return norm(half_extents);
    case ObstacleShape::cylinder:
      return std::hypot(radius, half_height);
  }
  return 0.0;
}

Scene ArmScenario::static_scene() const {
  Scene s;
  for (const StaticObstacle& o : statics) s.boxes.push_back(o.box);
  return s;
}

Scene ArmScenario::scene_at(double t) const {
  Scene s = static_scene();
  for (const MovingObstacle& o : obstacles) {
    const Vec3 c = o.centre_at(t);
    switch (o.shape) {
      case ObstacleShape::sphere:
        s.spheres.push_back({c, o.radius});
        break;
      case ObstacleShape::box:
        s.boxes.push_back({c, o.rotation, o.half_extents});
        break;
      case ObstacleShape::cylinder:
        s.cylinders.push_back({c, o.rotation.column(2), o.half_height, o.radius});
        break;
    }
  }
  return s;
}

double ArmScenario::max_obstacle_speed() const {
  double v = 0.0;
  for (const MovingObstacle& o : obstacles) v = std::max(v, o.max_speed());
  return v;
}

ArmScenario vary_scenario(const ScenarioSpec& spec, std::uint64_t seed) {
  ArmScenario s = spec.nominal;
  if (seed == 0) return s;
  const ScenarioVariation& v = spec.variation;
  Rng rng(derive_seed(seed, 0xA4D));
  auto draw = [&](double half) { return half > 0.0 ? rng.uniform(-half, half) : 0.0; };
  for (MovingObstacle& o : s.obstacles) {
    const double shift = draw(v.time_shift);
    const Vec3 off{{draw(v.offset), draw(v.offset), draw(v.offset)}};
    const double speed = 1.0 + draw(v.speed_scale);
    const double size = 1.0 + draw(v.size_scale);
    o.half_extents = size * o.half_extents;
    o.radius *= size;
    o.half_height *= size;
    if (o.swings) {
      o.swing.pivot = o.swing.pivot + off;
      o.swing.period /= speed;
      o.swing.phase += 2.0 * M_PI * shift / o.swing.period;
    } else {
      const double t0 = o.waypoints.times.front();
      for (double& t : o.waypoints.times) t = t0 + shift + (t - t0) / speed;
      for (Vec3& c : o.waypoints.centres) c = c + off;
    }
  }
  for (double& q : s.start) q += draw(v.joints);
  for (double& q : s.goal) q += draw(v.joints);
  s.name += "#" + std::to_string(seed);
  return s;
}

namespace {

// The FR3 at a table: the table top is z = 0 in front of the robot (x from 0.25 m), the base
// stands behind its edge. Start and goal are reaching poses 52 degrees to either side, the
// hand 0.2 m above the table; the direct motion sweeps the hand through x ~ 0.6, y = 0.
ArmScenario table_setup(const std::string& name) {
  ArmScenario s;
  s.name = name;
  s.source = "built-in";
  s.start = {0.9, 0.35, 0.0, -1.9, 0.0, 2.25, 0.785};
  s.goal = {-0.9, 0.35, 0.0, -1.9, 0.0, 2.25, 0.785};
  s.duration = 10.0;
  StaticObstacle table;
  table.name = "table";
  table.box.centre = Vec3{{0.7, 0.0, -0.03}};
  table.box.half_extents = Vec3{{0.42, 0.8, 0.03}};
  s.statics.push_back(table);
  // Above and behind the robot's left shoulder, looking down at the workspace.
  s.camera.position = Vec3{{1.7, 0.3, 1.3}};
  s.camera.target = Vec3{{0.45, 0.0, 0.2}};
  s.camera.fov_y = 1.1;
  return s;
}

MovingObstacle box(const std::string& name, const Vec3& half) {
  MovingObstacle o;
  o.name = name;
  o.shape = ObstacleShape::box;
  o.half_extents = half;
  return o;
}

ScenarioSpec box_crossing() {
  ScenarioSpec spec{table_setup("box-crossing"), {}};
  // A 20 cm box carried along the hand's way at 0.3 m/s, 0.17-0.37 m above the table: it starts
  // in the middle of the direct sweep and leaves over the goal, so the arm must pass over or
  // round it, or follow it. (It moves away from the arm, so holding behind it is safe.)
  MovingObstacle o = box("carried box", Vec3{{0.1, 0.1, 0.1}});
  o.waypoints.times = {0.0, 4.5};
  o.waypoints.centres = {Vec3{{0.70, 0.05, 0.27}}, Vec3{{0.70, -1.3, 0.27}}};
  spec.nominal.obstacles.push_back(o);
  spec.variation = {1.0, 0.04, 0.3, 0.15, 0.05};
  return spec;
}

ScenarioSpec swinging_sphere() {
  ScenarioSpec spec{table_setup("swinging-sphere"), {}};
  // A 12 cm ball on a 0.65 m pendulum swinging across the path (0.46 m/s at the bottom).
  MovingObstacle o;
  o.name = "swinging ball";
  o.shape = ObstacleShape::sphere;
  o.radius = 0.12;
  o.swings = true;
  o.swing.pivot = Vec3{{0.70, 0.0, 0.95}};
  o.swing.axis = Vec3{{1, 0, 0}};
  o.swing.length = 0.65;
  o.swing.amplitude = 0.4;
  o.swing.period = 4.0;
  spec.nominal.obstacles.push_back(o);
  spec.variation = {1.5, 0.04, 0.2, 0.15, 0.05};
  return spec;
}

ScenarioSpec blocking_box() {
  ScenarioSpec spec{table_setup("blocking-box"), {}};
  // A 60 cm tall box slides into the middle of the path (0.4 m/s), stops there for 2.5 s and
  // leaves away from the robot: the arm must go round it or wait.
  MovingObstacle o = box("blocking box", Vec3{{0.08, 0.1, 0.3}});
  o.waypoints.times = {0.0, 0.2, 2.7, 3.7};
  o.waypoints.centres = {Vec3{{0.70, 0.0, 0.3}}, Vec3{{0.62, 0.0, 0.3}}, Vec3{{0.62, 0.0, 0.3}},
                         Vec3{{1.12, 0.0, 0.3}}};
  spec.nominal.obstacles.push_back(o);
  spec.variation = {0.1, 0.04, 0.2, 0.1, 0.05};
  return spec;
}

}  // namespace

const std::vector<std::string>& builtin_scenario_names() {
  static const std::vector<std::string> names = {"box-crossing", "swinging-sphere", "blocking-box"};
  return names;
}

ScenarioSpec builtin_scenario(const std::string& name) {
  if (name == "box-crossing") return box_crossing();
  if (name == "swinging-sphere") return swinging_sphere();
  if (name == "blocking-box") return blocking_box();
  std::string known;
  for (const std::string& n : builtin_scenario_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown arm scenario '" + name + "' (built-in: " + known + "; or give a scenario .yaml file)");
}

// ---- YAML -------------------------------------------------------------------------------

namespace {

struct Reader {
  YamlSource src;

  double number(const YAML::Node& n, const std::string& field) const { return src.number(n, field); }
  double positive(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (!(v > 0.0)) src.fail(field, "must be positive");
    return v;
  }
  double optional(const YAML::Node& map, const char* key, double fallback, const std::string& field) const {
    return map[key] ? number(map[key], field + "." + key) : fallback;
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t count) const {
    if (!n || !n.IsSequence()) src.fail(field, "expected a list of " + std::to_string(count) + " numbers");
    if (count != 0 && n.size() != count)
      src.fail(field, "expected " + std::to_string(count) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
    return v;
  }
  Vec3 vec3(const YAML::Node& n, const std::string& field) const {
    const std::vector<double> v = numbers(n, field, 3);
    return Vec3{{v[0], v[1], v[2]}};
  }
  Mat3 rotation(const YAML::Node& map, const std::string& field) const {
    if (!map["rpy"]) return Mat3{};
    const Vec3 r = vec3(map["rpy"], field + ".rpy");
    return rotation_from_rpy(r[0], r[1], r[2]);
  }
  void known_keys(const YAML::Node& map, const std::string& field,
                  std::initializer_list<const char*> keys) const {
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::find_if(keys.begin(), keys.end(), [&](const char* x) { return k == x; }) == keys.end())
        src.fail(field.empty() ? k : field + "." + k, "unknown field");
    }
  }
};

MovingObstacle read_obstacle(const Reader& r, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) r.src.fail(field, "expected a map");
  r.known_keys(n, field,
               {"name", "shape", "half_extents", "radius", "half_height", "rpy", "waypoints", "swing"});
  MovingObstacle o;
  o.name = n["name"] ? n["name"].as<std::string>() : field;
  const std::string shape = n["shape"] ? n["shape"].as<std::string>() : "";
  if (shape == "box") {
    o.shape = ObstacleShape::box;
    o.half_extents = r.vec3(n["half_extents"], field + ".half_extents");
    for (int i = 0; i < 3; ++i)
      if (!(o.half_extents[i] > 0.0)) r.src.fail(field + ".half_extents", "must be positive");
  } else if (shape == "sphere") {
    o.shape = ObstacleShape::sphere;
    o.radius = r.positive(n["radius"], field + ".radius");
  } else if (shape == "cylinder") {
    o.shape = ObstacleShape::cylinder;
    o.radius = r.positive(n["radius"], field + ".radius");
    o.half_height = r.positive(n["half_height"], field + ".half_height");
  } else {
    r.src.fail(field + ".shape", "expected box, sphere or cylinder");
  }
  o.rotation = r.rotation(n, field);
  if (n["waypoints"] && n["swing"]) r.src.fail(field, "give either 'waypoints' or 'swing', not both");
  if (n["swing"]) {
    const YAML::Node s = n["swing"];
    const std::string f = field + ".swing";
    if (!s.IsMap()) r.src.fail(f, "expected a map");
    r.known_keys(s, f, {"pivot", "axis", "length", "amplitude", "period", "phase"});
    o.swings = true;
    o.swing.pivot = r.vec3(s["pivot"], f + ".pivot");
    if (s["axis"]) o.swing.axis = r.vec3(s["axis"], f + ".axis");
    const double len = norm(o.swing.axis);
    if (!(len > 1e-9)) r.src.fail(f + ".axis", "must not be zero");
    o.swing.axis = (1.0 / len) * o.swing.axis;
    o.swing.length = r.positive(s["length"], f + ".length");
    o.swing.amplitude = r.number(s["amplitude"], f + ".amplitude");
    o.swing.period = r.positive(s["period"], f + ".period");
    o.swing.phase = r.optional(s, "phase", 0.0, f);
  } else if (n["waypoints"]) {
    const YAML::Node w = n["waypoints"];
    const std::string f = field + ".waypoints";
    if (!w.IsSequence() || w.size() == 0) r.src.fail(f, "expected a list of [t, x, y, z]");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string fi = f + "[" + std::to_string(i) + "]";
      const std::vector<double> v = r.numbers(w[i], fi, 4);
      if (!o.waypoints.times.empty() && !(v[0] > o.waypoints.times.back()))
        r.src.fail(fi, "times must increase");
      o.waypoints.times.push_back(v[0]);
      o.waypoints.centres.push_back(Vec3{{v[1], v[2], v[3]}});
    }
  } else {
    r.src.fail(field, "missing 'waypoints' or 'swing' (how the obstacle moves)");
  }
  return o;
}

}  // namespace

ScenarioSpec parse_scenario_yaml(const std::string& yaml, const std::string& source) {
  const Reader r{{"scenario", source}};
  const YAML::Node root = r.src.load_map(yaml);
  r.known_keys(root, "", {"name", "start", "goal", "duration", "static", "obstacles", "camera", "variation"});
  ScenarioSpec spec;
  ArmScenario& s = spec.nominal;
  s.source = source;
  s.name = root["name"] ? root["name"].as<std::string>() : source;
  s.start = r.numbers(root["start"], "start", 0);
  s.goal = r.numbers(root["goal"], "goal", 0);
  if (s.start.size() != s.goal.size()) r.src.fail("goal", "has a different number of joints than 'start'");
  s.duration = root["duration"] ? r.positive(root["duration"], "duration") : 10.0;
  if (root["static"]) {
    const YAML::Node st = root["static"];
    if (!st.IsSequence()) r.src.fail("static", "expected a list of boxes");
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::string f = "static[" + std::to_string(i) + "]";
      const YAML::Node n = st[i];
      if (!n.IsMap()) r.src.fail(f, "expected a map");
      r.known_keys(n, f, {"name", "shape", "centre", "half_extents", "rpy"});
      if (n["shape"] && n["shape"].as<std::string>() != "box")
        r.src.fail(f + ".shape", "static obstacles are boxes");
      StaticObstacle o;
      o.name = n["name"] ? n["name"].as<std::string>() : f;
      o.box.centre = r.vec3(n["centre"], f + ".centre");
      o.box.half_extents = r.vec3(n["half_extents"], f + ".half_extents");
      for (int k = 0; k < 3; ++k)
        if (!(o.box.half_extents[k] > 0.0)) r.src.fail(f + ".half_extents", "must be positive");
      o.box.rotation = r.rotation(n, f);
      s.statics.push_back(o);
    }
  }
  const YAML::Node obs = root["obstacles"];
  if (obs && !obs.IsSequence()) r.src.fail("obstacles", "expected a list");
  if (obs)
    for (std::size_t i = 0; i < obs.size(); ++i)
      s.obstacles.push_back(read_obstacle(r, obs[i], "obstacles[" + std::to_string(i) + "]"));
  if (root["camera"]) {
    const YAML::Node c = root["camera"];
    if (!c.IsMap()) r.src.fail("camera", "expected a map");
    r.known_keys(c, "camera",
                 {"position", "target", "up", "fov_y", "width", "height", "min_range", "max_range",
                  "noise_stddev", "noise_clamp"});
    DepthCameraParams& p = s.camera;
    if (c["position"]) p.position = r.vec3(c["position"], "camera.position");
    if (c["target"]) p.target = r.vec3(c["target"], "camera.target");
    if (c["up"]) p.up = r.vec3(c["up"], "camera.up");
    p.fov_y = r.optional(c, "fov_y", p.fov_y, "camera");
    p.width = static_cast<int>(r.optional(c, "width", p.width, "camera"));
    p.height = static_cast<int>(r.optional(c, "height", p.height, "camera"));
    p.min_range = r.optional(c, "min_range", p.min_range, "camera");
    p.max_range = r.optional(c, "max_range", p.max_range, "camera");
    p.noise_stddev = r.optional(c, "noise_stddev", p.noise_stddev, "camera");
    p.noise_clamp = r.optional(c, "noise_clamp", p.noise_clamp, "camera");
    try {
      DepthCamera check(p);
    } catch (const Error& e) {
      throw Error("scenario '" + source + "': " + e.what());
    }
  }
  if (root["variation"]) {
    const YAML::Node v = root["variation"];
    if (!v.IsMap()) r.src.fail("variation", "expected a map");
    r.known_keys(v, "variation", {"time_shift", "offset", "speed_scale", "size_scale", "joints"});
    ScenarioVariation& var = spec.variation;
    var.time_shift = r.optional(v, "time_shift", 0.0, "variation");
    var.offset = r.optional(v, "offset", 0.0, "variation");
    var.speed_scale = r.optional(v, "speed_scale", 0.0, "variation");
    var.size_scale = r.optional(v, "size_scale", 0.0, "variation");
    var.joints = r.optional(v, "joints", 0.0, "variation");
    for (double x : {var.time_shift, var.offset, var.speed_scale, var.size_scale, var.joints})
      if (x < 0.0) r.src.fail("variation", "amounts must not be negative");
    if (var.speed_scale >= 1.0) r.src.fail("variation.speed_scale", "must be below 1");
    if (var.size_scale >= 1.0) r.src.fail("variation.size_scale", "must be below 1");
  }
  return spec;
}

ScenarioSpec load_scenario(const std::string& name_or_path) {
  const bool is_file = name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml") ||
                       name_or_path.ends_with(".yml");
  if (!is_file) return builtin_scenario(name_or_path);
  return parse_scenario_yaml(read_file(name_or_path), name_or_path);
}

}  // namespace replan
