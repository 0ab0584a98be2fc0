#include "replan/robots/sphere_robot.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "replan/core/error.hpp"

namespace replan {

SphereRobot::SphereRobot(const RobotModel& model, double margin) : dof(model.dof()) {
  const std::string where = "robot '" + model.name + "' (" + model.urdf_file + ")";
  if (dof > kMaxArmJoints)
    throw Error(where + ": " + std::to_string(dof) + " movable joints; at most " +
                std::to_string(kMaxArmJoints));
  if (model.spheres.size() > static_cast<std::size_t>(kMaxArmSpheres))
    throw Error(where + ": " + std::to_string(model.spheres.size()) + " spheres; at most " +
                std::to_string(kMaxArmSpheres));
  for (const RobotJoint& j : model.joints) {
    Joint c{};
    for (int k = 0; k < 9; ++k) c.r[k] = static_cast<float>(j.origin.rotation.m[static_cast<std::size_t>(k)]);
    for (int k = 0; k < 3; ++k) c.t[k] = static_cast<float>(j.origin.translation[k]);
    c.parent = j.parent_body;
    c.prismatic = j.type == JointType::prismatic;
    c.permutation = true;
    for (int b = 0; b < 3; ++b) {
      int nonzero = 0;
      for (int a = 0; a < 3; ++a) {
        const double v = j.origin.rotation(a, b);
        if (std::abs(std::abs(v) - 1.0) < 1e-12) {
          c.perm[b] = a;
          c.sign[b] = v > 0 ? 1.0f : -1.0f;
          ++nonzero;
        } else if (std::abs(v) > 1e-12) {
          nonzero = 2;
        }
      }
      if (nonzero != 1) c.permutation = false;
    }
    joints.push_back(c);
    lower.push_back(j.lower);
    upper.push_back(j.upper);
  }
  std::map<int, int> compiled;  // model link -> links index
  min_radius = 1e300;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const RobotLink& ml = model.links[l];
    if (ml.sphere_count == 0) continue;
    Link c{};
    c.body = ml.body;
    c.first = static_cast<int>(spheres.size());
    c.count = ml.sphere_count;
    for (int k = 0; k < 3; ++k) c.bc[k] = static_cast<float>(ml.bound_centre[k]);
    c.br = static_cast<float>(ml.bound_radius + 2 * margin);
    for (int i = 0; i < ml.sphere_count; ++i) {
      const RobotSphere& s = model.spheres[static_cast<std::size_t>(ml.first_sphere + i)];
      const double r = s.radius + margin;
      spheres.push_back(Sphere{static_cast<float>(s.centre[0]), static_cast<float>(s.centre[1]),
                               static_cast<float>(s.centre[2]), static_cast<float>(r)});
      min_radius = std::min(min_radius, r);
      max_radius = std::max(max_radius, r);
    }
    compiled[static_cast<int>(l)] = static_cast<int>(links.size());
    links.push_back(c);
  }
  if (links.size() > static_cast<std::size_t>(kMaxArmLinks))
    throw Error(where + ": " + std::to_string(links.size()) + " links with spheres; at most " +
                std::to_string(kMaxArmLinks));
  for (const auto& [a, b] : model.self_pairs) self_pairs.emplace_back(compiled.at(a), compiled.at(b));
}

}  // namespace replan
