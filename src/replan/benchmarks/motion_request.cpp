#include "replan/benchmarks/motion_request.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"

namespace replan {

namespace {

// One joint value of the request: the joint's name and value, and the node of the name.
struct GivenJoint {
  std::string name;
  double value = 0.0;
  YamlNode at;
  YamlNode value_at;
};

struct LimitedJoint {
  std::string name;
  double lower = 0.0, upper = 0.0;
  bool continuous = false;
};

// What a request is read against: the planned joints (model order), the held ones, the fixed.
struct RequestJoints {
  std::string robot;
  std::vector<LimitedJoint> planned, held;
  std::set<std::string> fixed;
};

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

struct Reader {
  const YamlSource& src;
  const RequestJoints& joints;
  double tolerance;
  MotionRequest& out;
  std::vector<std::string> ignored_fixed, ignored_unknown;

  // Into the joint's limits: continuous joints wrap; within the tolerance silently, beyond
  // it with a warning.
  double limited(const GivenJoint& g, const LimitedJoint& j) {
    if (j.continuous) {
      double v = std::remainder(g.value, 2.0 * M_PI);
      return std::clamp(v, j.lower, j.upper);
    }
    const double v = std::clamp(g.value, j.lower, j.upper);
    if (std::abs(v - g.value) > tolerance) {
      std::string m = "request '" + printable(src.source) + "'";
      if (g.value_at.line > 0) m += ": line " + std::to_string(g.value_at.line);
      m += ": field '" + g.value_at.field + "': joint '" + printable(j.name, 60) +
           "': " + number_text(g.value) + " is outside its limits [" + number_text(j.lower) + ", " +
           number_text(j.upper) + "] by more than " + number_text(tolerance) + ": clamped to " +
           number_text(v);
      out.warnings.push_back(m);
    }
    return v;
  }

  void ignore(const std::string& name) {
    auto& list = joints.fixed.count(name) ? ignored_fixed : ignored_unknown;
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  }

  // Joint name -> value; returns the planned joints' values in model order. Held joints go to
  // out.held when `take_held` (the start state) and are ignored otherwise (the goal).
  std::vector<double> resolve(const std::vector<GivenJoint>& given, const YamlNode& list, bool take_held) {
    std::map<std::string, double> by_name;
    std::set<std::string> held_seen;
    std::vector<const GivenJoint*> unknown;
    for (const GivenJoint& g : given) {
      auto named = [&](const LimitedJoint& j) { return j.name == g.name; };
      auto p = std::find_if(joints.planned.begin(), joints.planned.end(), named);
      auto h = std::find_if(joints.held.begin(), joints.held.end(), named);
      if (p != joints.planned.end()) {
        if (!by_name.emplace(g.name, limited(g, *p)).second)
          src.fail(g.at.line, list.field, "joint '" + printable(g.name, 60) + "' given twice");
      } else if (h != joints.held.end()) {
        if (!held_seen.insert(g.name).second)
          src.fail(g.at.line, list.field, "joint '" + printable(g.name, 60) + "' given twice");
        if (take_held) out.held[g.name] = limited(g, *h);
      } else {
        if (!joints.fixed.count(g.name)) unknown.push_back(&g);
        ignore(g.name);
      }
    }
    std::vector<double> values;
    for (const LimitedJoint& j : joints.planned) {
      auto it = by_name.find(j.name);
      if (it == by_name.end()) {
        // A name the robot lacks is likely the missing joint misspelt: name it first.
        if (!unknown.empty())
          src.fail(unknown[0]->at.line, list.field,
                   "unknown joint '" + printable(unknown[0]->name, 60) + "' (robot '" +
                       printable(joints.robot, 60) + "'), and missing joint '" + printable(j.name, 60) + "'");
        src.fail(list, "missing joint '" + printable(j.name, 60) + "'");
      }
      values.push_back(it->second);
    }
    return values;
  }
};

// Joint values: finite, and on the robot file's scale.
double joint_value(const YamlSource& src, const YamlNode& n) {
  return src.number_in(n, -kMaxRobotValue, kMaxRobotValue);
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 20; ++i) s += (i ? ", " : "") + printable(names[i], 60);
  if (names.size() > 20) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

MotionRequest parse(const std::string& yaml, const std::string& source, const RequestJoints& joints,
                    double limit_tolerance) {
  const YamlSource src{"request", source};
  if (!(limit_tolerance >= 0.0) || !std::isfinite(limit_tolerance))
    throw Error("request '" + printable(source) +
                "': the joint limit tolerance must be finite and not negative");
  const YamlNode root = src.load_map(yaml);
  MotionRequest r;
  r.source = source;
  Reader reader{src, joints, limit_tolerance, r, {}, {}};
  if (const YamlNode g = src.child(root, "group_name"); g.found && !g.is_null())
    r.group = src.text(g, "a group name");

  const YamlNode state = src.child(root, "start_state");
  src.expect_map(state, "a map with 'joint_state'");
  const YamlNode js = src.child(state, "joint_state");
  src.expect_map(js, "a map with 'name' and 'position'");
  const YamlNode names = src.child(js, "name"), positions = src.child(js, "position");
  const std::size_t count = src.expect_list(names, "a list of joint names");
  const std::size_t values = src.expect_list(positions, "a list of numbers");
  if (count != values)
    src.fail(positions,
             "expected " + std::to_string(count) + " values (one per name), got " + std::to_string(values));
  std::vector<GivenJoint> start;
  for (std::size_t i = 0; i < count; ++i) {
    const YamlNode name = src.item(names, i);
    const YamlNode value = src.item(positions, i);
    start.push_back({src.text(name, "a joint name"), joint_value(src, value), name, value});
  }
  r.start = reader.resolve(start, js, true);

  const YamlNode goals = src.child(root, "goal_constraints");
  const std::size_t goal_count = src.expect_list(goals, "a list with one joint-space goal");
  if (goal_count != 1) src.fail(goals, "expected one goal, got " + std::to_string(goal_count));
  const YamlNode goal0 = src.item(goals, 0);
  src.expect_map(goal0, "a map with 'joint_constraints'");
  const YamlNode jc = src.child(goal0, "joint_constraints");
  const std::size_t constraints = src.expect_list(jc, "a list of {joint_name, position}");
  if (constraints == 0) src.fail(jc, "empty (expected a list of {joint_name, position})");
  std::vector<GivenJoint> goal;
  for (std::size_t i = 0; i < constraints; ++i) {
    const YamlNode c = src.item(jc, i);
    src.expect_map(c, "a map with 'joint_name' and 'position'");
    const YamlNode name = src.child(c, "joint_name");
    const YamlNode value = src.child(c, "position");
    goal.push_back({src.text(name, "a joint name"), joint_value(src, value), name, value});
  }
  r.goal = reader.resolve(goal, jc, false);

  if (!reader.ignored_fixed.empty() || !reader.ignored_unknown.empty()) {
    std::string m =
        "request '" + printable(source) + "': ignored joints of robot '" + printable(joints.robot, 60) + "'";
    if (!reader.ignored_fixed.empty()) m += "; fixed: " + joined(reader.ignored_fixed);
    if (!reader.ignored_unknown.empty()) m += "; not in the robot: " + joined(reader.ignored_unknown);
    r.warnings.insert(r.warnings.begin(), m);
  }
  return r;
}

}  // namespace

MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotModel& model, double limit_tolerance) {
  RequestJoints joints;
  joints.robot = model.name;
  for (const RobotJoint& j : model.joints) joints.planned.push_back({j.name, j.lower, j.upper, j.continuous});
  for (const HeldJoint& j : model.held) joints.held.push_back({j.name, j.lower, j.upper, j.continuous});
  joints.fixed.insert(model.fixed_joints.begin(), model.fixed_joints.end());
  return parse(yaml, source, joints, limit_tolerance);
}

MotionRequest load_motion_request(const std::string& path, const RobotModel& model, double limit_tolerance) {
  return parse_motion_request(read_file(path), path, model, limit_tolerance);
}

MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotDescription& robot, const std::string& group,
                                   double limit_tolerance) {
  const std::vector<std::string> planned = group_joints(robot, group);
  RequestJoints joints;
  joints.robot = robot.name;
  for (const DescribedJoint& j : robot.joints) {
    if (!j.movable()) {
      joints.fixed.insert(j.name);
      continue;
    }
    const LimitedJoint lj{j.name, j.lower, j.upper, j.type == UrdfJointType::continuous};
    const bool in_group = std::find(planned.begin(), planned.end(), j.name) != planned.end();
    (in_group ? joints.planned : joints.held).push_back(lj);
  }
  return parse(yaml, source, joints, limit_tolerance);
}

MotionRequest load_motion_request(const std::string& path, const RobotDescription& robot,
                                  const std::string& group, double limit_tolerance) {
  return parse_motion_request(read_file(path), path, robot, group, limit_tolerance);
}

std::string load_request_group(const std::string& path) {
  const YamlSource src{"request", path};
  const YamlNode root = src.load_map(read_file(path));
  if (const YamlNode g = src.child(root, "group_name"); g.found && !g.is_null())
    return src.text(g, "a group name");
  return "";
}

std::vector<MbmProblemFiles> list_mbm_problems(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error("problems '" + printable(dir) + "': not a directory");
  auto scan = [](const fs::path& d, const std::string& family, std::vector<MbmProblemFiles>& out) {
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.rfind("request", 0) != 0 || e.path().extension() != ".yaml") continue;
      const std::string id = name.substr(7, name.size() - 7 - 5);
      const fs::path scene = d / ("scene" + id + ".yaml");
      if (!fs::exists(scene))
        throw Error("problems '" + printable(d.string()) + "': request '" + printable(name) +
                    "' has no scene 'scene" + printable(id) + ".yaml'");
      out.push_back({family, id, e.path().string(), scene.string()});
    }
  };
  std::vector<MbmProblemFiles> out;
  scan(dir, fs::path(dir).lexically_normal().parent_path().filename().string(), out);
  if (out.empty()) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory()) scan(e.path(), e.path().filename().string(), out);
  } else {
    // A single family directory: name it after the directory itself.
    fs::path p = fs::path(dir).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    for (auto& f : out) f.family = p.filename().string();
  }
  std::sort(out.begin(), out.end(), [](const MbmProblemFiles& a, const MbmProblemFiles& b) {
    return a.family != b.family ? a.family < b.family : a.id < b.id;
  });
  if (out.empty())
    throw Error("problems '" + printable(dir) + "': no requestNNNN.yaml files in it or its subdirectories");
  return out;
}

}  // namespace replan
