#include "replan/collision/primitives.hpp"

namespace replan {

bool sphere_collides(const Vec3& centre, double radius, const Scene& scene) {
  for (const auto& o : scene.spheres)
    if (sphere_collides(centre, radius, o)) return true;
  for (const auto& o : scene.capsules)
    if (sphere_collides(centre, radius, o)) return true;
  for (const auto& o : scene.cylinders)
    if (sphere_collides(centre, radius, o)) return true;
  for (const auto& o : scene.boxes)
    if (sphere_collides(centre, radius, o)) return true;
  const double reach = radius + scene.point_radius;
  for (const auto& p : scene.points)
    if (squared_distance(centre, p) <= reach * reach) return true;
  return false;
}

}  // namespace replan
