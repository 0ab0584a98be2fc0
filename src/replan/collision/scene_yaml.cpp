#include "replan/collision/scene_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/yaml_source.hpp"

namespace replan {

namespace {

constexpr double kL = kMaxSceneLength;

// A pose {position: [x, y, z], orientation: [x, y, z, w]}; the quaternion is normalised.
RigidTransform pose(const YamlSource& src, const YamlNode& n) {
  src.expect_map(n, "a map with 'position' and 'orientation'");
  const auto p = src.numbers(src.child(n, "position"), 3, -kL, kL, false, "m");
  const YamlNode on = src.child(n, "orientation");
  auto q = src.numbers(on, 4, -1e300, 1e300);
  double m = 0.0;  // scaled first: the squares of large components overflow
  for (double v : q) m = std::max(m, std::abs(v));
  double qn = 0.0;
  if (m > 0.0) {
    for (double& v : q) v /= m;
    qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  }
  if (!(m * qn > 1e-9)) src.fail(on, "zero quaternion (its norm must exceed 1e-9)");
  for (double& v : q) v /= qn;
  return RigidTransform{rotation_from_quaternion(q[0], q[1], q[2], q[3]), Vec3{{p[0], p[1], p[2]}}};
}

// Meshes and planes are not supported: absent, null or an empty list only.
void unsupported(const YamlSource& src, const YamlNode& obj, const char* key, const char* what) {
  const YamlNode n = src.child(obj, key);
  if (!n.found || n.is_null() || (n.node.IsSequence() && n.node.size() == 0)) return;
  src.fail(n, std::string(what) + " objects are not supported (box, cylinder and sphere primitives only)");
}

}  // namespace

Scene parse_moveit_scene(const std::string& yaml, const std::string& source) {
  const YamlSource src{"scene", source};
  const YamlNode root = src.load_map(yaml);
  Scene scene;
  const YamlNode world = src.child(root, "world");
  if (!world.found) return scene;  // a scene without a world: no obstacles
  src.expect_map(world);
  const YamlNode objects = src.child(world, "collision_objects");
  if (!objects.found) return scene;
  const std::size_t count = src.expect_list(objects);
  for (std::size_t i = 0; i < count; ++i) {
    YamlNode obj = src.item(objects, i);
    src.expect_map(obj);
    if (const YamlNode id = src.child(obj, "id"); id.found)
      obj.field += " (id '" + printable(src.text(id, "an id (text)"), 60) + "')";
    unsupported(src, obj, "meshes", "mesh");
    unsupported(src, obj, "planes", "plane");
    RigidTransform object_pose;
    if (const YamlNode p = src.child(obj, "pose"); p.found) object_pose = pose(src, p);
    const YamlNode prims = src.child(obj, "primitives");
    if (!prims.found) continue;
    const std::size_t n = src.expect_list(prims);
    const YamlNode poses = src.child(obj, "primitive_poses");
    const std::string one_each = "a list of one pose per primitive (" + std::to_string(n) + ")";
    if (src.expect_list(poses, one_each) != n)
      src.fail(poses, "expected " + one_each + ", got " + std::to_string(poses.node.size()));
    for (std::size_t k = 0; k < n; ++k) {
      const YamlNode prim = src.item(prims, k);
      src.expect_map(prim, "a map with 'type' and 'dimensions'");
      const std::string type = src.text(src.child(prim, "type"), "a primitive type (box, cylinder, sphere)");
      const RigidTransform t = object_pose * pose(src, src.item(poses, k));
      const YamlNode dims = src.child(prim, "dimensions");
      // Every dimension positive and at most kMaxSceneLength.
      auto sizes = [&](std::size_t c) { return src.numbers(dims, c, 0.0, kL, true, "m"); };
      if (type == "box") {
        const auto d = sizes(3);
        scene.boxes.push_back(BoxObstacle{t.translation, t.rotation, Vec3{{d[0] / 2, d[1] / 2, d[2] / 2}}});
      } else if (type == "cylinder") {
        const auto d = sizes(2);
        scene.cylinders.push_back(CylinderObstacle{t.translation, t.rotation.column(2), d[0] / 2, d[1]});
      } else if (type == "sphere") {
        const auto d = sizes(1);
        scene.spheres.push_back(SphereObstacle{t.translation, d[0]});
      } else {
        src.fail(src.child(prim, "type"),
                 "unsupported primitive type '" + printable(type, 60) + "' (box, cylinder, sphere)");
      }
    }
  }
  return scene;
}

Scene load_moveit_scene(const std::string& path) { return parse_moveit_scene(read_file(path), path); }

}  // namespace replan
