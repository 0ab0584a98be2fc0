// Robot models (spherized URDF): parse_urdf (robots/robot_model.hpp). A parsed model's indices
// hold together (every body, link, sphere and self-collision pair in range), its limits are
// ordered, and forward kinematics runs at the lower limits.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "replan/robots/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  RobotModel m;
  if (!fuzz::clean([&] { m = parse_urdf(fuzz::text_of(data, size), "fuzz.urdf"); })) return 0;
  if (m.dof() < 1 || m.spheres.empty()) fuzz::invalid("a model without joints or spheres");
  for (const RobotJoint& j : m.joints)
    if (!(j.lower < j.upper)) fuzz::invalid("joint '" + j.name + "': lower limit not below upper");
  int next_sphere = 0;
  for (const RobotLink& l : m.links) {
    if (l.body < 0 || l.body >= m.bodies()) fuzz::invalid("link '" + l.name + "': body out of range");
    if (l.first_sphere != next_sphere || l.sphere_count < 0)
      fuzz::invalid("link '" + l.name + "': spheres not grouped by link");
    next_sphere += l.sphere_count;
  }
  if (next_sphere != static_cast<int>(m.spheres.size()))
    fuzz::invalid("sphere count differs from the links'");
  for (const RobotSphere& s : m.spheres)
    if (s.link < 0 || s.link >= static_cast<int>(m.links.size())) fuzz::invalid("sphere: link out of range");
  for (const auto& [a, b] : m.self_pairs)
    if (a < 0 || b < 0 || a >= static_cast<int>(m.links.size()) || b >= static_cast<int>(m.links.size()))
      fuzz::invalid("self-collision pair out of range");
  std::vector<double> q;
  for (const RobotJoint& j : m.joints) q.push_back(j.lower);
  std::vector<RigidTransform> frames(static_cast<std::size_t>(m.bodies()));
  std::vector<Vec3> centres(m.spheres.size());
  m.body_frames(q.data(), frames.data());
  m.sphere_centres(q.data(), centres.data());
  return 0;
}
