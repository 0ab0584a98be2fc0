#pragma once
// Obstacle primitives in double precision and the exact sphere tests against them: the
// definition of "in collision" for the arm. Obstacles are closed: touching is a collision.
// The SIMD checker compiles float copies of these (collision/environment.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "replan/geometry/rigid_transform.hpp"

namespace replan {

struct SphereObstacle {
  Vec3 centre{};
  double radius = 0.0;
};

// All points within `radius` of the segment a-b.
struct CapsuleObstacle {
  Vec3 a{}, b{};
  double radius = 0.0;
};

// A solid right circular cylinder: its axis runs through `centre` along the unit `axis`,
// half_height each way; flat caps. Exact, not a capsule.
struct CylinderObstacle {
  Vec3 centre{};
  Vec3 axis{{0, 0, 1}};
  double half_height = 0.0;
  double radius = 0.0;
};

// An oriented box: local frame rotation (columns are the box axes in the world), half sizes.
struct BoxObstacle {
  Vec3 centre{};
  Mat3 rotation;
  Vec3 half_extents{};
};

// Squared distance from point p to each solid (0 inside).
inline double squared_distance(const Vec3& p, const SphereObstacle& s) {
  const double d = std::max(0.0, distance(p, s.centre) - s.radius);
  return d * d;
}
inline double squared_distance(const Vec3& p, const CapsuleObstacle& c) {
  const Vec3 ab = c.b - c.a;
  const double len2 = squared_norm(ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - c.a, ab) / len2, 0.0, 1.0) : 0.0;
  const double d = std::max(0.0, distance(p, c.a + t * ab) - c.radius);
  return d * d;
}
inline double squared_distance(const Vec3& p, const CylinderObstacle& c) {
  const Vec3 v = p - c.centre;
  const double t = dot(v, c.axis);
  const double rho = norm(v - t * c.axis);
  const double dz = std::max(0.0, std::abs(t) - c.half_height);
  const double dr = std::max(0.0, rho - c.radius);
  return dz * dz + dr * dr;
}
inline double squared_distance(const Vec3& p, const BoxObstacle& b) {
  const Vec3 local = transpose(b.rotation) * (p - b.centre);
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = std::max(0.0, std::abs(local[i]) - b.half_extents[i]);
    s += d * d;
  }
  return s;
}

// A sphere (centre, radius) collides with a solid iff its centre lies within radius of it.
template <class Obstacle>
bool sphere_collides(const Vec3& centre, double radius, const Obstacle& o) {
  return squared_distance(centre, o) <= radius * radius;
}

// A world of obstacles: primitives plus an optional point cloud (points of radius
// point_radius), all in the robot's base frame.
struct Scene {
  std::vector<SphereObstacle> spheres;
  std::vector<CapsuleObstacle> capsules;
  std::vector<CylinderObstacle> cylinders;
  std::vector<BoxObstacle> boxes;
  std::vector<Vec3> points;
  double point_radius = 0.0;

  std::size_t primitive_count() const {
    return spheres.size() + capsules.size() + cylinders.size() + boxes.size();
  }
};

// Exact: does a sphere collide with anything in the scene (brute force over every primitive
// and point)?
bool sphere_collides(const Vec3& centre, double radius, const Scene& scene);

}  // namespace replan
