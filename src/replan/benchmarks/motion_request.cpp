#include "replan/benchmarks/motion_request.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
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
};

// Joint name -> value, checked against the model; returns values in model order.
std::vector<double> resolve(const YamlSource& src, const std::vector<GivenJoint>& given, const YamlNode& list,
                            const RobotModel& model) {
  std::map<std::string, double> by_name;
  for (const GivenJoint& g : given) {
    const bool known = std::any_of(model.joints.begin(), model.joints.end(),
                                   [&](const RobotJoint& j) { return j.name == g.name; });
    if (!known) {
      if (ignored_request_joint(g.name)) continue;
      src.fail(g.at.line, list.field,
               "unknown joint '" + printable(g.name, 60) + "' (robot '" + printable(model.name, 60) + "')");
    }
    if (!by_name.emplace(g.name, g.value).second)
      src.fail(g.at.line, list.field, "joint '" + printable(g.name, 60) + "' given twice");
  }
  std::vector<double> out;
  for (const RobotJoint& j : model.joints) {
    auto it = by_name.find(j.name);
    if (it == by_name.end()) src.fail(list, "missing joint '" + printable(j.name, 60) + "'");
    out.push_back(it->second);
  }
  return out;
}

// Joint values: finite, and on the robot file's scale.
double joint_value(const YamlSource& src, const YamlNode& n) {
  return src.number_in(n, -kMaxRobotValue, kMaxRobotValue);
}

}  // namespace

bool ignored_request_joint(const std::string& name) { return name.find("finger") != std::string::npos; }

MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotModel& model) {
  const YamlSource src{"request", source};
  const YamlNode root = src.load_map(yaml);
  MotionRequest r;
  r.source = source;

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
    start.push_back({src.text(name, "a joint name"), joint_value(src, src.item(positions, i)), name});
  }
  r.start = resolve(src, start, js, model);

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
    goal.push_back({src.text(name, "a joint name"), joint_value(src, src.child(c, "position")), name});
  }
  r.goal = resolve(src, goal, jc, model);
  return r;
}

MotionRequest load_motion_request(const std::string& path, const RobotModel& model) {
  return parse_motion_request(read_file(path), path, model);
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
