#include "replan/benchmarks/motion_request.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"

namespace replan {

namespace {

using Ctx = YamlSource;

double number(const Ctx& ctx, const YAML::Node& n, const std::string& field) { return ctx.number(n, field); }

std::string text(const Ctx& ctx, const YAML::Node& n, const std::string& field) {
  if (!n || !n.IsScalar()) ctx.fail(field, "expected a joint name");
  return n.Scalar();
}

// Joint name -> value, checked against the model; returns values in model order.
std::vector<double> resolve(const Ctx& ctx, const std::vector<std::pair<std::string, double>>& given,
                            const std::string& field, const RobotModel& model) {
  std::map<std::string, double> by_name;
  for (const auto& [name, value] : given) {
    // An init-capture: clang 14 cannot capture a structured binding (the fuzz build, docs/fuzzing.md).
    const bool known = std::any_of(model.joints.begin(), model.joints.end(),
                                   [&, &name = name](const RobotJoint& j) { return j.name == name; });
    if (!known) {
      if (ignored_request_joint(name)) continue;
      ctx.fail(field, "unknown joint '" + name + "' (robot '" + model.name + "')");
    }
    if (!by_name.emplace(name, value).second) ctx.fail(field, "joint '" + name + "' given twice");
  }
  std::vector<double> out;
  for (const RobotJoint& j : model.joints) {
    auto it = by_name.find(j.name);
    if (it == by_name.end()) ctx.fail(field, "missing joint '" + j.name + "'");
    out.push_back(it->second);
  }
  return out;
}

}  // namespace

bool ignored_request_joint(const std::string& name) { return name.find("finger") != std::string::npos; }

MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotModel& model) {
  const Ctx ctx{"request", source};
  const YAML::Node root = ctx.load_map(yaml);
  MotionRequest r;
  r.source = source;

  const YAML::Node js = root["start_state"]["joint_state"];
  if (!js || !js.IsMap())
    ctx.fail("start_state.joint_state", "missing (expected a map with 'name' and 'position')");
  const YAML::Node names = js["name"], positions = js["position"];
  if (!names || !names.IsSequence())
    ctx.fail("start_state.joint_state.name", "expected a list of joint names");
  if (!positions || !positions.IsSequence())
    ctx.fail("start_state.joint_state.position", "expected a list of numbers");
  if (names.size() != positions.size())
    ctx.fail("start_state.joint_state.position", "expected " + std::to_string(names.size()) +
                                                     " values (one per name), got " +
                                                     std::to_string(positions.size()));
  std::vector<std::pair<std::string, double>> start;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string f = "start_state.joint_state";
    start.emplace_back(text(ctx, names[i], f + ".name[" + std::to_string(i) + "]"),
                       number(ctx, positions[i], f + ".position[" + std::to_string(i) + "]"));
  }
  r.start = resolve(ctx, start, "start_state.joint_state", model);

  const YAML::Node goals = root["goal_constraints"];
  if (!goals || !goals.IsSequence() || goals.size() == 0)
    ctx.fail("goal_constraints", "missing (expected a list with one joint-space goal)");
  if (goals.size() != 1)
    ctx.fail("goal_constraints", "expected one goal, got " + std::to_string(goals.size()));
  const YAML::Node jc = goals[0]["joint_constraints"];
  if (!jc || !jc.IsSequence() || jc.size() == 0)
    ctx.fail("goal_constraints[0].joint_constraints", "missing (expected a list of {joint_name, position})");
  std::vector<std::pair<std::string, double>> goal;
  for (std::size_t i = 0; i < jc.size(); ++i) {
    const std::string f = "goal_constraints[0].joint_constraints[" + std::to_string(i) + "]";
    if (!jc[i].IsMap()) ctx.fail(f, "expected a map with 'joint_name' and 'position'");
    goal.emplace_back(text(ctx, jc[i]["joint_name"], f + ".joint_name"),
                      number(ctx, jc[i]["position"], f + ".position"));
  }
  r.goal = resolve(ctx, goal, "goal_constraints[0].joint_constraints", model);
  return r;
}

MotionRequest load_motion_request(const std::string& path, const RobotModel& model) {
  return parse_motion_request(read_file(path), path, model);
}

std::vector<MbmProblemFiles> list_mbm_problems(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error("problems '" + dir + "': not a directory");
  auto scan = [](const fs::path& d, const std::string& family, std::vector<MbmProblemFiles>& out) {
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.rfind("request", 0) != 0 || e.path().extension() != ".yaml") continue;
      const std::string id = name.substr(7, name.size() - 7 - 5);
      const fs::path scene = d / ("scene" + id + ".yaml");
      if (!fs::exists(scene))
        throw Error("problems '" + d.string() + "': request '" + name + "' has no scene 'scene" + id +
                    ".yaml'");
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
    throw Error("problems '" + dir + "': no requestNNNN.yaml files in it or its subdirectories");
  return out;
}

}  // namespace replan
