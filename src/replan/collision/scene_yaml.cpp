#include "replan/collision/scene_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"

namespace replan {

namespace {

using Ctx = YamlSource;

std::vector<double> numbers(const Ctx& ctx, const YAML::Node& n, const std::string& field,
                            std::size_t count) {
  if (!n || !n.IsSequence()) ctx.fail(field, "expected a list of " + std::to_string(count) + " numbers");
  if (n.size() != count)
    ctx.fail(field, "expected " + std::to_string(count) + " numbers, got " + std::to_string(n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      ctx.fail(field, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(v)) ctx.fail(field, "element " + std::to_string(i) + " is not finite");
    out.push_back(v);
  }
  return out;
}

RigidTransform pose(const Ctx& ctx, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) ctx.fail(field, "expected a map with 'position' and 'orientation'");
  const auto p = numbers(ctx, n["position"], field + ".position", 3);
  const auto q = numbers(ctx, n["orientation"], field + ".orientation", 4);
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(qn > 1e-9)) ctx.fail(field + ".orientation", "zero quaternion");
  return RigidTransform{rotation_from_quaternion(q[0], q[1], q[2], q[3]), Vec3{{p[0], p[1], p[2]}}};
}

}  // namespace

Scene parse_moveit_scene(const std::string& yaml, const std::string& source) {
  const Ctx ctx{"scene", source};
  const YAML::Node root = ctx.load_map(yaml);
  Scene scene;
  const YAML::Node world = root["world"];
  if (!world) return scene;  // a scene without a world: no obstacles
  if (!world.IsMap()) ctx.fail("world", "expected a map");
  const YAML::Node objects = world["collision_objects"];
  if (!objects) return scene;
  if (!objects.IsSequence()) ctx.fail("world.collision_objects", "expected a list");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const YAML::Node obj = objects[i];
    std::string field = "world.collision_objects[" + std::to_string(i) + "]";
    if (!obj.IsMap()) ctx.fail(field, "expected a map");
    if (obj["id"]) field += " (id '" + obj["id"].as<std::string>("?") + "')";
    if (obj["meshes"] && obj["meshes"].size() > 0)
      ctx.fail(field + ".meshes", "mesh objects are not supported");
    if (obj["planes"] && obj["planes"].size() > 0)
      ctx.fail(field + ".planes", "plane objects are not supported");
    RigidTransform object_pose;
    if (obj["pose"]) object_pose = pose(ctx, obj["pose"], field + ".pose");
    const YAML::Node prims = obj["primitives"];
    const YAML::Node poses = obj["primitive_poses"];
    if (!prims) continue;
    if (!prims.IsSequence()) ctx.fail(field + ".primitives", "expected a list");
    if (!poses || !poses.IsSequence() || poses.size() != prims.size())
      ctx.fail(field + ".primitive_poses",
               "expected one pose per primitive (" + std::to_string(prims.size()) + ")");
    for (std::size_t k = 0; k < prims.size(); ++k) {
      const std::string pf = field + ".primitives[" + std::to_string(k) + "]";
      const YAML::Node prim = prims[k];
      if (!prim.IsMap() || !prim["type"]) ctx.fail(pf + ".type", "missing");
      const std::string type = prim["type"].as<std::string>("");
      const RigidTransform t =
          object_pose * pose(ctx, poses[k], field + ".primitive_poses[" + std::to_string(k) + "]");
      const std::string df = pf + ".dimensions";
      auto positive = [&](const std::vector<double>& d) {
        for (double v : d)
          if (!(v > 0.0)) ctx.fail(df, "dimensions must be positive");
      };
      if (type == "box") {
        const auto d = numbers(ctx, prim["dimensions"], df, 3);
        positive(d);
        scene.boxes.push_back(BoxObstacle{t.translation, t.rotation, Vec3{{d[0] / 2, d[1] / 2, d[2] / 2}}});
      } else if (type == "cylinder") {
        const auto d = numbers(ctx, prim["dimensions"], df, 2);
        positive(d);
        scene.cylinders.push_back(CylinderObstacle{t.translation, t.rotation.column(2), d[0] / 2, d[1]});
      } else if (type == "sphere") {
        const auto d = numbers(ctx, prim["dimensions"], df, 1);
        positive(d);
        scene.spheres.push_back(SphereObstacle{t.translation, d[0]});
      } else {
        ctx.fail(pf + ".type", "unsupported primitive type '" + type + "' (box, cylinder, sphere)");
      }
    }
  }
  return scene;
}

Scene load_moveit_scene(const std::string& path) { return parse_moveit_scene(read_file(path), path); }

}  // namespace replan
