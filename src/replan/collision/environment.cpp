#include "replan/collision/environment.hpp"

#include <algorithm>
#include <cmath>

namespace replan {

namespace {

void put(float* dst, const Vec3& v) {
  for (int k = 0; k < 3; ++k) dst[k] = static_cast<float>(v[k]);
}

// Bounding sphere, padded so that float rounding never makes it smaller than the solid.
void bound(PackedObstacle& o, const Vec3& centre, double radius) {
  put(o.bound, centre);
  o.bound[3] = static_cast<float>(radius * (1 + 1e-5) + 1e-5);
}

}  // namespace

CollisionEnvironment::CollisionEnvironment(const Scene& scene, double cloud_r_min, double cloud_r_max)
    : scene_(scene) {
  struct Keyed {
    double key;
    PackedObstacle o;
  };
  std::vector<Keyed> all;
  const Vec3 base{};
  for (const auto& s : scene.spheres) {
    PackedObstacle o;
    o.kind = ObstacleKind::sphere;
    put(o.c, s.centre);
    o.e[0] = static_cast<float>(s.radius);
    bound(o, s.centre, s.radius);
    all.push_back({squared_distance(base, s), o});
  }
  for (const auto& c : scene.capsules) {
    PackedObstacle o;
    o.kind = ObstacleKind::capsule;
    put(o.c, c.a);
    const Vec3 ab = c.b - c.a;
    put(o.u, ab);
    o.e[0] = static_cast<float>(c.radius);
    const double len2 = squared_norm(ab);
    o.e[1] = len2 > 0.0 ? static_cast<float>(1.0 / len2) : 0.0f;
    bound(o, 0.5 * (c.a + c.b), 0.5 * std::sqrt(len2) + c.radius);
    all.push_back({squared_distance(base, c), o});
  }
  for (const auto& c : scene.cylinders) {
    PackedObstacle o;
    o.kind = ObstacleKind::cylinder;
    put(o.c, c.centre);
    put(o.u, c.axis * (1.0 / norm(c.axis)));
    o.e[0] = static_cast<float>(c.half_height);
    o.e[1] = static_cast<float>(c.radius);
    bound(o, c.centre, std::hypot(c.half_height, c.radius));
    all.push_back({squared_distance(base, c), o});
  }
  for (const auto& b : scene.boxes) {
    PackedObstacle o;
    o.kind = ObstacleKind::box;
    put(o.c, b.centre);
    for (int i = 0; i < 3; ++i) put(o.u + 3 * i, b.rotation.column(i));
    put(o.e, b.half_extents);
    bound(o, b.centre, norm(b.half_extents));
    all.push_back({squared_distance(base, b), o});
  }
  std::stable_sort(all.begin(), all.end(), [](const Keyed& a, const Keyed& b) { return a.key < b.key; });
  for (const auto& k : all) obstacles_.push_back(k.o);
  if (!scene.points.empty()) cloud_.emplace(scene.points, cloud_r_min, cloud_r_max, scene.point_radius);
}

}  // namespace replan
