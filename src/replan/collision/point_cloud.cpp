#include "replan/collision/point_cloud.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "replan/core/error.hpp"

namespace replan {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    return static_cast<std::size_t>((c[0] * 73856093) ^ (c[1] * 19349663) ^ (c[2] * 83492791));
  }
};

Vec3 unit_sphere_point(Rng& rng) {
  const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2 * M_PI);
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  return Vec3{{s * std::cos(phi), s * std::sin(phi), z}};
}

std::size_t count_for(double area, double spacing) {
  return static_cast<std::size_t>(std::max(1.0, std::round(area / (spacing * spacing))));
}

}  // namespace

std::vector<Vec3> filter_point_cloud(const std::vector<Vec3>& points, const PointCloudFilter& f) {
  if (!(f.min_spacing >= 0.0) || !(f.min_range >= 0.0) || !(f.max_range >= f.min_range))
    throw Error("point cloud filter: need min_spacing >= 0 and 0 <= min_range <= max_range");
  std::vector<Vec3> kept;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::size_t>, CellHash> grid;
  const double s = f.min_spacing, s2 = s * s;
  for (const Vec3& p : points) {
    const double r2 = squared_distance(p, f.origin);
    if (r2 < f.min_range * f.min_range || r2 > f.max_range * f.max_range) continue;
    if (s <= 0.0) {
      kept.push_back(p);
      continue;
    }
    std::array<std::int64_t, 3> c;
    for (int d = 0; d < 3; ++d)
      c[static_cast<std::size_t>(d)] = static_cast<std::int64_t>(std::floor(p[d] / s));
    bool close = false;
    for (int dx = -1; dx <= 1 && !close; ++dx)
      for (int dy = -1; dy <= 1 && !close; ++dy)
        for (int dz = -1; dz <= 1 && !close; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t k : it->second)
            if (squared_distance(kept[k], p) < s2) {
              close = true;
              break;
            }
        }
    if (close) continue;
    grid[c].push_back(kept.size());
    kept.push_back(p);
  }
  return kept;
}

std::vector<Vec3> sample_scene_surface(const Scene& scene, double spacing, Rng& rng) {
  if (!(spacing > 0.0)) throw Error("surface sampling: spacing must be positive");
  std::vector<Vec3> out;
  for (const auto& s : scene.spheres) {
    const std::size_t n = count_for(4 * M_PI * s.radius * s.radius, spacing);
    for (std::size_t i = 0; i < n; ++i) out.push_back(s.centre + s.radius * unit_sphere_point(rng));
  }
  for (const auto& b : scene.boxes) {
    const Vec3& h = b.half_extents;
    const double areas[3] = {4 * h[1] * h[2], 4 * h[0] * h[2], 4 * h[0] * h[1]};  // one face per axis
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t n = count_for(areas[axis], spacing);
      for (int side = -1; side <= 1; side += 2)
        for (std::size_t i = 0; i < n; ++i) {
          Vec3 l;
          for (int d = 0; d < 3; ++d) l[d] = d == axis ? side * h[d] : rng.uniform(-h[d], h[d]);
          out.push_back(b.rotation * l + b.centre);
        }
    }
  }
  for (const auto& c : scene.cylinders) {
    const Mat3 frame = rotation_with_z_axis(c.axis);
    const std::size_t side = count_for(2 * M_PI * c.radius * 2 * c.half_height, spacing);
    for (std::size_t i = 0; i < side; ++i) {
      const double phi = rng.uniform(0.0, 2 * M_PI);
      const Vec3 l{
          {c.radius * std::cos(phi), c.radius * std::sin(phi), rng.uniform(-c.half_height, c.half_height)}};
      out.push_back(frame * l + c.centre);
    }
    const std::size_t cap = count_for(M_PI * c.radius * c.radius, spacing);
    for (int end = -1; end <= 1; end += 2)
      for (std::size_t i = 0; i < cap; ++i) {
        const double phi = rng.uniform(0.0, 2 * M_PI), rho = c.radius * std::sqrt(rng.uniform01());
        const Vec3 l{{rho * std::cos(phi), rho * std::sin(phi), end * c.half_height}};
        out.push_back(frame * l + c.centre);
      }
  }
  for (const auto& c : scene.capsules) {
    const Vec3 ab = c.b - c.a;
    const double len = norm(ab);
    const Vec3 axis = len > 0 ? ab * (1.0 / len) : Vec3{{0, 0, 1}};
    const Mat3 frame = rotation_with_z_axis(axis);
    const std::size_t side = count_for(2 * M_PI * c.radius * len, spacing);
    for (std::size_t i = 0; i < side; ++i) {
      const double phi = rng.uniform(0.0, 2 * M_PI);
      out.push_back(
          frame * Vec3{{c.radius * std::cos(phi), c.radius * std::sin(phi), rng.uniform(0.0, len)}} + c.a);
    }
    const std::size_t caps = count_for(4 * M_PI * c.radius * c.radius, spacing);
    for (std::size_t i = 0; i < caps; ++i) {
      const Vec3 u = unit_sphere_point(rng);
      out.push_back(dot(u, axis) >= 0 ? c.b + c.radius * u : c.a + c.radius * u);
    }
  }
  return out;
}

}  // namespace replan
