#include "replan/arm/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "replan/core/error.hpp"

namespace replan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxPixels = 8192;  // per side; keeps width*height and its buffers sane

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string vec_text(const Vec3& v) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

[[noreturn]] void fail(const char* field, const std::string& problem, const std::string& got) {
  throw Error(std::string("depth camera: field '") + field + "' " + problem + " (got " + got + ")");
}

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void validate(const DepthCameraParams& p) {
  if (!finite(p.position)) fail("position", "must be finite", vec_text(p.position));
  if (!finite(p.target)) fail("target", "must be finite", vec_text(p.target));
  if (!finite(p.up)) fail("up", "must be finite", vec_text(p.up));
  if (!(norm(p.target - p.position) > 0.0)) fail("target", "must differ from 'position'", vec_text(p.target));
  if (!(norm(p.up) > 0.0)) fail("up", "must be a non-zero vector", vec_text(p.up));
  if (!(std::isfinite(p.fov_y) && p.fov_y > 0.0 && p.fov_y < std::numbers::pi))
    fail("fov_y", "must be an angle in (0, pi) rad", number(p.fov_y));
  if (p.width <= 0) fail("width", "must be a positive integer", std::to_string(p.width));
  if (p.height <= 0) fail("height", "must be a positive integer", std::to_string(p.height));
  if (p.width > kMaxPixels)
    fail("width", "must be at most " + std::to_string(kMaxPixels), std::to_string(p.width));
  if (p.height > kMaxPixels)
    fail("height", "must be at most " + std::to_string(kMaxPixels), std::to_string(p.height));
  if (!(std::isfinite(p.min_range) && p.min_range > 0.0))
    fail("min_range", "must be a positive finite length", number(p.min_range));
  if (!(std::isfinite(p.max_range) && p.max_range > p.min_range))
    fail("max_range", "must be finite and greater than 'min_range' (" + number(p.min_range) + ")",
         number(p.max_range));
  if (!(std::isfinite(p.noise_stddev) && p.noise_stddev >= 0.0))
    fail("noise_stddev", "must be a finite length >= 0", number(p.noise_stddev));
  if (!(std::isfinite(p.noise_clamp) && p.noise_clamp > 0.0))
    fail("noise_clamp", "must be a positive finite number of standard deviations", number(p.noise_clamp));
}

Vec3 unit(const Vec3& v) { return v * (1.0 / norm(v)); }

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

// The interval of ray parameters t (origin o, unit direction d) inside a solid; empty when
// t_in > t_out.
struct Interval {
  double t_in = kInf, t_out = -kInf;
};

// Sphere: oc = o - centre (constant for a frame).
inline Interval ray_sphere(const Vec3& oc, double r2, const Vec3& d) {
  const double b = dot(oc, d);
  const double m2 = squared_norm(oc - b * d);  // squared distance of the line from the centre
  if (m2 > r2) return {};
  const double half = std::sqrt(r2 - m2);
  return {-b - half, -b + half};
}

// Box in its local frame: ol = local origin, dl = local direction.
inline Interval ray_box(const Vec3& ol, const Vec3& dl, const Vec3& h) {
  double t0 = -kInf, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (dl[i] == 0.0) {
      if (std::abs(ol[i]) > h[i]) return {};
      continue;
    }
    const double inv = 1.0 / dl[i];
    double a = (-h[i] - ol[i]) * inv, b = (h[i] - ol[i]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return {};
  }
  return {t0, t1};
}

// Cylinder with flat caps: axis unit a; oa, op = the origin's axial and radial parts relative
// to the centre (constant for a frame).
inline Interval ray_cylinder(double oa, const Vec3& op, const Vec3& a, double half_height, double r2,
                             const Vec3& d) {
  const double da = dot(d, a);
  const Vec3 dp = d - da * a;
  double t0 = -kInf, t1 = kInf;
  // between the caps: |oa + t da| <= half_height
  if (da == 0.0) {
    if (std::abs(oa) > half_height) return {};
  } else {
    const double inv = 1.0 / da;
    double lo = (-half_height - oa) * inv, hi = (half_height - oa) * inv;
    if (lo > hi) std::swap(lo, hi);
    t0 = lo, t1 = hi;
  }
  // within the radius: |op + t dp|^2 <= r^2
  const double A = squared_norm(dp);
  if (A < 1e-300) {
    if (squared_norm(op) > r2) return {};
  } else {
    const double tm = -dot(op, dp) / A;            // closest approach to the axis
    const double m2 = squared_norm(op + tm * dp);  // its squared distance
    if (m2 > r2) return {};
    const double half = std::sqrt((r2 - m2) / A);
    t0 = std::max(t0, tm - half);
    t1 = std::min(t1, tm + half);
  }
  if (t0 > t1) return {};
  return {t0, t1};
}

// A bounding sphere's columns [c0, c1] and rows [r0, r1] of the image (conservative by one
// pixel); empty when c0 > c1 or r0 > r1.
struct PixelRect {
  int c0 = 0, c1 = -1, r0 = 0, r1 = -1;
};

// Range of slopes s/z over a disc of centre (s, z) and radius R (the sphere seen in one image
// axis), for the points with z > 0.
bool slope_range(double s, double z, double R, double& lo, double& hi) {
  const double L2 = s * s + z * z;
  if (L2 <= R * R) {  // the camera is inside the disc: every direction
    lo = -kInf, hi = kInf;
    return true;
  }
  const double phi = std::atan2(s, z), alpha = std::asin(R / std::sqrt(L2));
  const double a = phi - alpha, b = phi + alpha, quarter = std::numbers::pi / 2;
  if (a >= quarter || b <= -quarter) return false;  // all behind the camera
  lo = a <= -quarter ? -kInf : std::tan(a);
  hi = b >= quarter ? kInf : std::tan(b);
  return true;
}

int clamp_index(double v, int n) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(n))); }

}  // namespace

DepthCamera::DepthCamera(const DepthCameraParams& p) : params_(p) {
  validate(p);
  forward_ = unit(p.target - p.position);
  const Vec3 up_dir = unit(p.up);
  const Vec3 side = cross(forward_, up_dir);
  if (norm(side) < 1e-9)
    fail("up",
         "must not be parallel to the view direction (target - position = " +
             vec_text(p.target - p.position) + ")",
         vec_text(p.up));
  right_ = unit(side);
  up_ = cross(right_, forward_);
  focal_ = 0.5 * p.height / std::tan(0.5 * p.fov_y);
  const std::size_t w = static_cast<std::size_t>(p.width), h = static_cast<std::size_t>(p.height);
  directions_.resize(w * h);
  for (std::size_t row = 0; row < h; ++row)
    for (std::size_t col = 0; col < w; ++col) {
      const double u = (static_cast<double>(col) + 0.5 - 0.5 * p.width) / focal_;
      const double v = (static_cast<double>(row) + 0.5 - 0.5 * p.height) / focal_;
      directions_[row * w + col] = unit(forward_ + u * right_ - v * up_);
    }
  pixel_pitch_ = 0.0;
  for (std::size_t row = 0; row < h; ++row)
    for (std::size_t col = 0; col < w; ++col) {
      const Vec3& d = directions_[row * w + col];
      if (col + 1 < w)
        pixel_pitch_ = std::max(pixel_pitch_, angle_between(d, directions_[row * w + col + 1]));
      if (row + 1 < h)
        pixel_pitch_ = std::max(pixel_pitch_, angle_between(d, directions_[(row + 1) * w + col]));
    }
  if (w == 1 && h == 1) pixel_pitch_ = 2.0 * std::atan(0.5 / focal_);  // no neighbours: one pixel's width
}

void DepthCamera::capture(const Scene& scene, const Vec3* robot_centres, const double* robot_radii,
                          std::size_t robot_spheres, Rng& rng, std::vector<Vec3>& points) const {
  const int W = params_.width, H = params_.height;
  const std::size_t w = static_cast<std::size_t>(W);
  const Vec3 o = params_.position;
  // Per-pixel nearest hit distance, kept in points[k][0] until the final pass (no other buffer).
  points.resize(directions_.size());
  for (Vec3& p : points) p[0] = kInf;
  const double reach = params_.max_range + params_.noise_clamp * params_.noise_stddev;

  // Pixels whose rays may meet a sphere (c, R): its projected bounding rectangle.
  const auto rect = [&](const Vec3& c, double R) {
    PixelRect r;
    const Vec3 v = c - o;
    if (norm(v) - R > reach) return r;
    const double x = dot(v, right_), y = dot(v, up_), z = dot(v, forward_);
    double ulo, uhi, ylo, yhi;
    if (!slope_range(x, z, R, ulo, uhi) || !slope_range(y, z, R, ylo, yhi)) return r;
    // column col has u = (col + 0.5 - W/2) / f; row has y/z = -(row + 0.5 - H/2) / f
    r.c0 = std::max(0, clamp_index(std::floor(ulo * focal_ + 0.5 * W - 0.5) - 1, W));
    r.c1 = std::min(W - 1, clamp_index(std::ceil(uhi * focal_ + 0.5 * W - 0.5) + 1, W));
    r.r0 = std::max(0, clamp_index(std::floor(-yhi * focal_ + 0.5 * H - 0.5) - 1, H));
    r.r1 = std::min(H - 1, clamp_index(std::ceil(-ylo * focal_ + 0.5 * H - 0.5) + 1, H));
    return r;
  };
  // Runs hit(direction) -> Interval over a rectangle, keeping the nearest entry.
  const auto raster = [&](const PixelRect& r, auto&& hit) {
    for (int row = r.r0; row <= r.r1; ++row) {
      const std::size_t base = static_cast<std::size_t>(row) * w;
      for (int col = r.c0; col <= r.c1; ++col) {
        const std::size_t k = base + static_cast<std::size_t>(col);
        const Interval iv = hit(directions_[k]);
        if (iv.t_in > iv.t_out || iv.t_out < 0.0) continue;
        const double t = std::max(iv.t_in, 0.0);  // 0: the camera is inside the solid
        if (t < points[k][0]) points[k][0] = t;
      }
    }
  };
  const auto sphere = [&](const Vec3& c, double radius) {
    const Vec3 oc = o - c;
    const double r2 = radius * radius;
    raster(rect(c, radius), [&](const Vec3& d) { return ray_sphere(oc, r2, d); });
  };

  for (const SphereObstacle& s : scene.spheres) sphere(s.centre, s.radius);
  for (std::size_t i = 0; i < robot_spheres; ++i) sphere(robot_centres[i], robot_radii[i]);
  for (const BoxObstacle& b : scene.boxes) {
    const Mat3 rt = transpose(b.rotation);
    const Vec3 ol = rt * (o - b.centre);
    const Vec3 h = b.half_extents;
    raster(rect(b.centre, norm(h)), [&](const Vec3& d) { return ray_box(ol, rt * d, h); });
  }
  for (const CylinderObstacle& c : scene.cylinders) {
    const Vec3 a = unit(c.axis);
    const Vec3 oc = o - c.centre;
    const double oa = dot(oc, a);
    const Vec3 op = oc - oa * a;
    const double r2 = c.radius * c.radius, hh = c.half_height;
    raster(rect(c.centre, std::hypot(hh, c.radius)),
           [&](const Vec3& d) { return ray_cylinder(oa, op, a, hh, r2, d); });
  }
  for (const CapsuleObstacle& c : scene.capsules) {
    const Vec3 ab = c.b - c.a;
    const double len = norm(ab);
    const Vec3 oa_ = o - c.a, ob_ = o - c.b;
    const double r2 = c.radius * c.radius;
    if (len == 0.0) {
      sphere(c.a, c.radius);
      continue;
    }
    const Vec3 a = ab * (1.0 / len);
    const Vec3 mid = 0.5 * (c.a + c.b);
    const Vec3 om = o - mid;
    const double oax = dot(om, a);
    const Vec3 op = om - oax * a;
    const double hh = 0.5 * len;
    // A capsule is convex: its interval is the hull of its body's and end spheres' intervals.
    raster(rect(mid, hh + c.radius), [&](const Vec3& d) {
      const Interval s1 = ray_sphere(oa_, r2, d), s2 = ray_sphere(ob_, r2, d);
      const Interval body = ray_cylinder(oax, op, a, hh, r2, d);
      Interval u;
      for (const Interval& iv : {s1, s2, body})
        if (iv.t_in <= iv.t_out) u.t_in = std::min(u.t_in, iv.t_in), u.t_out = std::max(u.t_out, iv.t_out);
      return u;
    });
  }

  // Measure (noise along the ray), cull by range, compact in pixel order (n <= k: in place).
  const double sd = params_.noise_stddev, bound = params_.noise_clamp * sd;
  bool have_spare = false;
  double spare = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double t = points[k][0];
    if (!(t > 0.0) || t == kInf) continue;  // nothing hit, or the camera is inside a solid
    double range = t;
    if (sd > 0.0) {
      double g;
      if (have_spare) {
        g = spare;
        have_spare = false;
      } else {  // Box-Muller: two standard normals from two uniforms
        const double rad = std::sqrt(-2.0 * std::log(1.0 - rng.uniform01()));
        const double ang = 2.0 * std::numbers::pi * rng.uniform01();
        g = rad * std::cos(ang);
        spare = rad * std::sin(ang);
        have_spare = true;
      }
      range += std::clamp(g * sd, -bound, bound);
    }
    if (range < params_.min_range || range > params_.max_range) continue;
    points[n++] = o + range * directions_[k];
  }
  points.resize(n);
}

namespace {
void check_margin(double margin, const char* what) {
  if (!(std::isfinite(margin) && margin >= 0.0))
    throw Error(std::string(what) + ": margin must be a finite length >= 0 (got " + number(margin) + ")");
}
}  // namespace

void remove_points_near_spheres(std::vector<Vec3>& points, const Vec3* centres, const double* radii,
                                std::size_t n, double margin) {
  check_margin(margin, "self filter");
  if (n == 0 || points.empty()) return;
  // One sphere around all of them rejects most points far from the robot with one test.
  Vec3 mid{};
  for (std::size_t i = 0; i < n; ++i) mid += centres[i];
  mid *= 1.0 / static_cast<double>(n);
  double bound = 0.0;
  for (std::size_t i = 0; i < n; ++i) bound = std::max(bound, distance(mid, centres[i]) + radii[i]);
  bound += margin;
  std::erase_if(points, [&](const Vec3& p) {
    if (squared_distance(p, mid) > bound * bound) return false;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = radii[i] + margin;
      if (squared_distance(p, centres[i]) <= r * r) return true;
    }
    return false;
  });
}

void remove_points_near_scene(std::vector<Vec3>& points, const Scene& known, double margin) {
  check_margin(margin, "known-geometry filter");
  const double m2 = margin * margin;
  std::erase_if(points, [&](const Vec3& p) {
    for (const auto& o : known.spheres)
      if (squared_distance(p, o) <= m2) return true;
    for (const auto& o : known.capsules)
      if (squared_distance(p, o) <= m2) return true;
    for (const auto& o : known.cylinders) {
      const double reach = std::hypot(o.half_height, o.radius) + margin;  // cheap reject first
      if (squared_distance(p, o.centre) <= reach * reach && squared_distance(p, o) <= m2) return true;
    }
    for (const auto& o : known.boxes) {
      const double reach = norm(o.half_extents) + margin;
      if (squared_distance(p, o.centre) <= reach * reach && squared_distance(p, o) <= m2) return true;
    }
    return false;
  });
}

}  // namespace replan
