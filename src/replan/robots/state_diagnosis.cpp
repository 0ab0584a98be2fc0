#include "replan/robots/state_diagnosis.hpp"

#include <cmath>
#include <sstream>

#include "replan/core/error.hpp"

namespace replan {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string point_text(const Vec3& p) {
  return "(" + number_text(p[0]) + ", " + number_text(p[1]) + ", " + number_text(p[2]) + ")";
}

// The first object of `objects` that the sphere touches: "box 3" etc., or "".
template <class Obstacle>
std::string first_hit(const Vec3& c, double r, const std::vector<Obstacle>& objects, const char* kind) {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (sphere_collides(c, r, objects[i])) return std::string(kind) + " " + std::to_string(i);
  return "";
}

}  // namespace

std::string explain_invalid_state(const RobotModel& model, const Scene& scene, const std::vector<double>& q) {
  if (q.size() != static_cast<std::size_t>(model.dof()))
    throw Error("robot '" + printable(model.name, 60) + "': a state of " + std::to_string(q.size()) +
                " values; the model has " + std::to_string(model.dof()) + " joints");
  for (std::size_t j = 0; j < q.size(); ++j) {
    const RobotJoint& joint = model.joints[j];
    if (!(q[j] >= joint.lower && q[j] <= joint.upper))
      return "joint '" + printable(joint.name, 60) + "' is out of its limits: " + number_text(q[j]) +
             " not in [" + number_text(joint.lower) + ", " + number_text(joint.upper) + "]";
  }
  std::vector<Vec3> centres(model.spheres.size());
  model.sphere_centres(q.data(), centres.data());
  auto link_name = [&](int l) {
    return "'" + printable(model.links[static_cast<std::size_t>(l)].name, 60) + "'";
  };

  for (const auto& [la, lb] : model.self_pairs) {
    const RobotLink& a = model.links[static_cast<std::size_t>(la)];
    const RobotLink& b = model.links[static_cast<std::size_t>(lb)];
    for (int i = a.first_sphere; i < a.first_sphere + a.sphere_count; ++i)
      for (int k = b.first_sphere; k < b.first_sphere + b.sphere_count; ++k) {
        const auto si = static_cast<std::size_t>(i), sk = static_cast<std::size_t>(k);
        const double r = model.spheres[si].radius + model.spheres[sk].radius;
        const double d = distance(centres[si], centres[sk]);
        if (d <= r)
          return "self collision: links " + link_name(la) + " and " + link_name(lb) + " overlap by " +
                 number_text(r - d) + " m";
      }
  }

  for (std::size_t i = 0; i < model.spheres.size(); ++i) {
    const Vec3& c = centres[i];
    const double r = model.spheres[i].radius;
    std::string hit = first_hit(c, r, scene.spheres, "sphere");
    if (hit.empty()) hit = first_hit(c, r, scene.capsules, "capsule");
    if (hit.empty()) hit = first_hit(c, r, scene.cylinders, "cylinder");
    if (hit.empty()) hit = first_hit(c, r, scene.boxes, "box");
    if (hit.empty())
      for (std::size_t p = 0; p < scene.points.size(); ++p)
        if (distance(c, scene.points[p]) <= r + scene.point_radius) {
          hit = "cloud point " + std::to_string(p) + " at " + point_text(scene.points[p]);
          break;
        }
    if (!hit.empty())
      return "environment collision: link " + link_name(model.spheres[i].link) + " (sphere at " +
             point_text(c) + ", radius " + number_text(r) + ") touches " + hit;
  }
  return "";
}

}  // namespace replan
