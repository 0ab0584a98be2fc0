#include "replan/arm/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>

#include "replan/collision/scene_yaml.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"
#include "replan/core/random.hpp"
#include "replan/robots/robot_model.hpp"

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

constexpr double kL = kMaxSceneLength;
constexpr double kT = kMaxScenarioSeconds;
constexpr double kTwoPi = 2.0 * M_PI;

struct Reader {
  YamlSource src;

  YamlNode get(const YamlNode& map, std::string_view key) const { return src.child(map, key); }
  // A position or offset, m.
  double length(const YamlNode& n) const { return src.number_in(n, -kL, kL, false, "m"); }
  // A size, m: positive.
  double size(const YamlNode& n) const { return src.number_in(n, 0.0, kL, true, "m"); }
  Vec3 vec3(const std::vector<double>& v) const { return Vec3{{v[0], v[1], v[2]}}; }
  Vec3 position(const YamlNode& n) const { return vec3(src.numbers(n, 3, -kL, kL, false, "m")); }
  Vec3 sizes(const YamlNode& n) const { return vec3(src.numbers(n, 3, 0.0, kL, true, "m")); }
  Mat3 rotation(const YamlNode& map) const {
    const YamlNode n = get(map, "rpy");
    if (!n.found) return Mat3{};
    const Vec3 r = vec3(src.numbers(n, 3, -kMaxRobotValue, kMaxRobotValue, false, "rad"));
    return rotation_from_rpy(r[0], r[1], r[2]);
  }
  // A unit direction from a non-zero vector.
  Vec3 direction(const YamlNode& n) const {
    const Vec3 v = position(n);
    const double len = norm(v);
    if (!(len > 1e-9)) src.fail(n, "must not be zero (its length must exceed 1e-9)");
    return (1.0 / len) * v;
  }
  std::string name(const YamlNode& map, const std::string& fallback) const {
    const YamlNode n = get(map, "name");
    return n.found ? src.text(n, "a name (text)") : fallback;
  }
  // Joint values, rad or m: a non-empty list.
  std::vector<double> joints(const YamlNode& n) const {
    std::vector<double> v = src.numbers(n, 0, -kMaxRobotValue, kMaxRobotValue);
    if (v.empty()) src.fail(n, "empty (expected one value per joint)");
    return v;
  }
  // A whole number in [lo, hi].
  int integer(const YamlNode& n, int lo, int hi) const {
    const double v = src.number_in(n, lo, hi);
    if (v != std::floor(v)) src.fail(n, "must be a whole number, got " + YamlSource::describe(n));
    return static_cast<int>(v);
  }
};

void check_speed(const Reader& r, const YamlNode& n, double speed) {
  if (!(speed <= kMaxObstacleSpeed)) {
    std::ostringstream s;
    s << "the obstacle would move at " << speed << " m/s; at most " << kMaxObstacleSpeed << " m/s";
    r.src.fail(n, s.str());
  }
}

MovingObstacle read_obstacle(const Reader& r, const YamlNode& n) {
  r.src.expect_map(n);
  r.src.known_keys(n,
                   {"name", "shape", "half_extents", "radius", "half_height", "rpy", "waypoints", "swing"});
  MovingObstacle o;
  o.name = r.name(n, n.field);
  const YamlNode shape_node = r.get(n, "shape");
  const std::string shape = r.src.text(shape_node, "box, sphere or cylinder");
  if (shape == "box") {
    o.shape = ObstacleShape::box;
    o.half_extents = r.sizes(r.get(n, "half_extents"));
  } else if (shape == "sphere") {
    o.shape = ObstacleShape::sphere;
    o.radius = r.size(r.get(n, "radius"));
  } else if (shape == "cylinder") {
    o.shape = ObstacleShape::cylinder;
    o.radius = r.size(r.get(n, "radius"));
    o.half_height = r.size(r.get(n, "half_height"));
  } else {
    r.src.fail(shape_node, "expected box, sphere or cylinder, got " + YamlSource::describe(shape_node));
  }
  o.rotation = r.rotation(n);
  const YamlNode swing = r.get(n, "swing"), waypoints = r.get(n, "waypoints");
  if (swing.found && waypoints.found) r.src.fail(n, "give either 'waypoints' or 'swing', not both");
  if (swing.found) {
    r.src.expect_map(swing);
    r.src.known_keys(swing, {"pivot", "axis", "length", "amplitude", "period", "phase"});
    o.swings = true;
    o.swing.pivot = r.position(r.get(swing, "pivot"));
    if (const YamlNode axis = r.get(swing, "axis"); axis.found) o.swing.axis = r.direction(axis);
    o.swing.length = r.size(r.get(swing, "length"));
    o.swing.amplitude = r.src.number_in(r.get(swing, "amplitude"), -kTwoPi, kTwoPi, false, "rad");
    o.swing.period = r.src.number_in(r.get(swing, "period"), kMinSwingPeriod, kT, false, "s");
    if (const YamlNode phase = r.get(swing, "phase"); phase.found)
      o.swing.phase = r.src.number_in(phase, -kMaxRobotValue, kMaxRobotValue, false, "rad");
    check_speed(r, swing, o.max_speed());
  } else if (waypoints.found) {
    const std::size_t count = r.src.expect_list(waypoints, "a list of [t, x, y, z]");
    if (count == 0) r.src.fail(waypoints, "empty (expected a list of [t, x, y, z])");
    if (count > 100000) r.src.fail(waypoints, "more than 100000 keyframes");
    for (std::size_t i = 0; i < count; ++i) {
      const YamlNode w = r.src.item(waypoints, i);
      const std::size_t k = r.src.expect_list(w, "[t, x, y, z]");
      if (k != 4) r.src.fail(w, "expected 4 numbers [t, x, y, z], got " + std::to_string(k));
      const double t = r.src.number_in(r.src.item(w, 0), -kT, kT, false, "s");
      if (!o.waypoints.times.empty() && !(t > o.waypoints.times.back())) r.src.fail(w, "times must increase");
      o.waypoints.times.push_back(t);
      o.waypoints.centres.push_back(
          Vec3{{r.length(r.src.item(w, 1)), r.length(r.src.item(w, 2)), r.length(r.src.item(w, 3))}});
      const std::size_t j = o.waypoints.times.size() - 1;
      if (j > 0)
        check_speed(r, w,
                    distance(o.waypoints.centres[j], o.waypoints.centres[j - 1]) /
                        (o.waypoints.times[j] - o.waypoints.times[j - 1]));
    }
  } else {
    r.src.fail(n, "missing 'waypoints' or 'swing' (how the obstacle moves)");
  }
  return o;
}

void read_camera(const Reader& r, const YamlNode& c, DepthCameraParams& p) {
  r.src.expect_map(c);
  r.src.known_keys(c, {"position", "target", "up", "fov_y", "width", "height", "min_range", "max_range",
                       "noise_stddev", "noise_clamp"});
  const YamlNode position = r.get(c, "position"), target = r.get(c, "target"), up = r.get(c, "up");
  if (position.found) p.position = r.position(position);
  if (target.found) p.target = r.position(target);
  if (up.found) {
    p.up = r.position(up);
    if (!(norm(p.up) > 1e-9)) r.src.fail(up, "must not be zero (its length must exceed 1e-9)");
  }
  if (!(norm(p.target - p.position) > 0.0))
    r.src.fail(target.found     ? target
               : position.found ? position
                                : c,
               "the camera's target must differ from its position");
  if (const YamlNode n = r.get(c, "fov_y"); n.found) {
    p.fov_y = r.src.number(n);
    if (!(p.fov_y > 0.0 && p.fov_y < M_PI))
      r.src.fail(n, "must be an angle in (0, pi) rad, got " + YamlSource::describe(n));
  }
  if (const YamlNode n = r.get(c, "width"); n.found) p.width = r.integer(n, 1, 8192);
  if (const YamlNode n = r.get(c, "height"); n.found) p.height = r.integer(n, 1, 8192);
  if (const YamlNode n = r.get(c, "min_range"); n.found) p.min_range = r.size(n);
  const YamlNode max_range = r.get(c, "max_range");
  if (max_range.found) p.max_range = r.size(max_range);
  if (!(p.max_range > p.min_range))
    r.src.fail(max_range.found ? max_range : c, "the camera's max_range must exceed its min_range");
  if (const YamlNode n = r.get(c, "noise_stddev"); n.found)
    p.noise_stddev = r.src.number_in(n, 0.0, 1.0, false, "m");
  if (const YamlNode n = r.get(c, "noise_clamp"); n.found)
    p.noise_clamp = r.src.number_in(n, 0.0, 100.0, true);
  try {
    DepthCamera check(p);
  } catch (const Error& e) {
    r.src.fail(c, e.what());
  }
}

void read_variation(const Reader& r, const YamlNode& v, ScenarioVariation& var) {
  r.src.expect_map(v);
  r.src.known_keys(v, {"time_shift", "offset", "speed_scale", "size_scale", "joints"});
  auto amount = [&](const char* key, double hi, const char* unit) {
    const YamlNode n = r.get(v, key);
    return n.found ? r.src.number_in(n, 0.0, hi, false, unit) : 0.0;
  };
  var.time_shift = amount("time_shift", kT, "s");
  var.offset = amount("offset", kL, "m");
  var.speed_scale = amount("speed_scale", 1.0, "");
  var.size_scale = amount("size_scale", 1.0, "");
  var.joints = amount("joints", kMaxRobotValue, "rad");
  if (var.speed_scale >= 1.0) r.src.fail(r.get(v, "speed_scale"), "must be below 1");
  if (var.size_scale >= 1.0) r.src.fail(r.get(v, "size_scale"), "must be below 1");
}

}  // namespace

ScenarioSpec parse_scenario_yaml(const std::string& yaml, const std::string& source) {
  const Reader r{{"scenario", source}};
  const YamlNode root = r.src.load_map(yaml);
  r.src.known_keys(root, {"name", "start", "goal", "duration", "static", "obstacles", "camera", "variation"});
  ScenarioSpec spec;
  ArmScenario& s = spec.nominal;
  s.source = source;
  s.name = r.name(root, source);
  s.start = r.joints(r.get(root, "start"));
  const YamlNode goal = r.get(root, "goal");
  s.goal = r.joints(goal);
  if (s.start.size() != s.goal.size()) r.src.fail(goal, "has a different number of joints than 'start'");
  if (const YamlNode d = r.get(root, "duration"); d.found)
    s.duration = r.src.number_in(d, 0.0, kT, true, "s");
  if (const YamlNode st = r.get(root, "static"); st.found) {
    const std::size_t count = r.src.expect_list(st, "a list of boxes");
    for (std::size_t i = 0; i < count; ++i) {
      const YamlNode n = r.src.item(st, i);
      r.src.expect_map(n);
      r.src.known_keys(n, {"name", "shape", "centre", "half_extents", "rpy"});
      if (const YamlNode shape = r.get(n, "shape"); shape.found && r.src.text(shape, "box") != "box")
        r.src.fail(shape, "static obstacles are boxes, got " + YamlSource::describe(shape));
      StaticObstacle o;
      o.name = r.name(n, n.field);
      o.box.centre = r.position(r.get(n, "centre"));
      o.box.half_extents = r.sizes(r.get(n, "half_extents"));
      o.box.rotation = r.rotation(n);
      s.statics.push_back(o);
    }
  }
  if (const YamlNode obs = r.get(root, "obstacles"); obs.found) {
    const std::size_t count = r.src.expect_list(obs);
    for (std::size_t i = 0; i < count; ++i) s.obstacles.push_back(read_obstacle(r, r.src.item(obs, i)));
  }
  if (const YamlNode c = r.get(root, "camera"); c.found) read_camera(r, c, s.camera);
  if (const YamlNode v = r.get(root, "variation"); v.found) read_variation(r, v, spec.variation);
  return spec;
}

ScenarioSpec load_scenario(const std::string& name_or_path) {
  const bool is_file = name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml") ||
                       name_or_path.ends_with(".yml");
  if (!is_file) return builtin_scenario(name_or_path);
  return parse_scenario_yaml(read_file(name_or_path), name_or_path);
}

}  // namespace replan
