#include "replan/arm/motion_audit.hpp"

#include <algorithm>
#include <cmath>

#include "replan/core/error.hpp"

namespace replan {

namespace {

// An upper bound on how far any sphere centre can be from any joint axis: the lengths of all
// joint offsets plus the farthest sphere from its body's origin. A joint turning by dq moves
// every point by at most lever * |dq|.
double lever_arm(const RobotModel& m) {
  double l = 0.0;
  for (const RobotJoint& j : m.joints) l += norm(j.origin.translation);
  double far = 0.0;
  for (const RobotSphere& s : m.spheres) far = std::max(far, norm(s.centre));
  return l + far;
}

}  // namespace

MotionAudit audit_motion(const RobotModel& model, const ArmScenario& scenario,
                         const std::vector<TimedConfig>& knots, double max_step) {
  if (!(max_step > 0.0)) throw Error("motion audit: max_step must be positive");
  MotionAudit a;
  if (knots.empty()) return a;
  const std::size_t dof = static_cast<std::size_t>(model.dof());
  for (const TimedConfig& k : knots)
    if (k.q.size() != dof) throw Error("motion audit: a knot has the wrong number of joints");
  const double lever = lever_arm(model);
  const double obstacle_speed = scenario.max_obstacle_speed();
  std::vector<Vec3> centres(model.spheres.size());
  std::vector<double> q(dof);
  bool in_contact = false;

  auto sample = [&](double t, double dt) {
    model.sphere_centres(q.data(), centres.data());
    // The truth at time t, obstacle by obstacle, exactly.
    double worst = 1e300;
    std::size_t worst_sphere = 0;
    const std::string* worst_name = nullptr;
    auto consider = [&](double d, std::size_t sphere, const std::string& name) {
      if (d < worst) worst = d, worst_sphere = sphere, worst_name = &name;
    };
    for (const StaticObstacle& o : scenario.statics)
      for (std::size_t i = 0; i < centres.size(); ++i)
        consider(std::sqrt(squared_distance(centres[i], o.box)) - model.spheres[i].radius, i, o.name);
    for (const MovingObstacle& o : scenario.obstacles) {
      const Vec3 c = o.centre_at(t);
      const BoxObstacle box{c, o.rotation, o.half_extents};
      const SphereObstacle ball{c, o.radius};
      const CylinderObstacle cyl{c, o.rotation.column(2), o.half_height, o.radius};
      for (std::size_t i = 0; i < centres.size(); ++i) {
        double d2 = 0.0;
        switch (o.shape) {
          case ObstacleShape::box:
            d2 = squared_distance(centres[i], box);
            break;
          case ObstacleShape::sphere:
            d2 = squared_distance(centres[i], ball);
            break;
          case ObstacleShape::cylinder:
            d2 = squared_distance(centres[i], cyl);
            break;
        }
        consider(std::sqrt(d2) - model.spheres[i].radius, i, o.name);
      }
    }
    ++a.samples;
    a.min_clearance = std::min(a.min_clearance, worst);
    const bool hit = worst <= 0.0;
    if (hit) {
      a.colliding_time += dt;
      if (!in_contact) {
        ++a.collisions;
        if (a.first_collision_time < 0.0) {
          a.first_collision_time = t;
          const int link = model.spheres[worst_sphere].link;
          a.first_collision = "link '" + model.links[static_cast<std::size_t>(link)].name + "' with '" +
                              (worst_name ? *worst_name : std::string("?")) + "'";
        }
      }
    }
    in_contact = hit;
  };

  q = knots.front().q;
  sample(knots.front().t, 0.0);
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const TimedConfig& p = knots[k - 1];
    const TimedConfig& n = knots[k];
    const double dt = n.t - p.t;
    if (!(dt >= 0.0)) throw Error("motion audit: knot times must not decrease");
    double dq = 0.0;
    for (std::size_t j = 0; j < dof; ++j) dq += std::abs(n.q[j] - p.q[j]);
    const double move = std::max(lever * dq, obstacle_speed * dt);
    const int steps = std::max(1, static_cast<int>(std::ceil(move / max_step)));
    for (int s = 1; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      for (std::size_t j = 0; j < dof; ++j) q[j] = p.q[j] + u * (n.q[j] - p.q[j]);
      sample(p.t + u * dt, dt / steps);
    }
  }
  return a;
}

}  // namespace replan
