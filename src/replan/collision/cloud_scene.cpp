#include "replan/collision/cloud_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "replan/collision/point_cloud.hpp"
#include "replan/collision/surface_cover.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"

namespace replan {

namespace {

double volume(const BoxObstacle& b) { return 8 * b.half_extents[0] * b.half_extents[1] * b.half_extents[2]; }
double volume(const CylinderObstacle& c) { return 2 * M_PI * c.radius * c.radius * c.half_height; }
double volume(const SphereObstacle& s) { return 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius; }
double volume(const CapsuleObstacle& c) {
  return M_PI * c.radius * c.radius * (norm(c.b - c.a) + 4.0 / 3.0 * c.radius);
}

bool sizes_ok(const BoxObstacle& b) {
  for (int d = 0; d < 3; ++d)
    if (!(b.half_extents[d] >= 0.0 && std::isfinite(b.half_extents[d]) && std::isfinite(b.centre[d])))
      return false;
  return true;
}
bool sizes_ok(const CylinderObstacle& c) {
  return c.radius >= 0.0 && c.half_height >= 0.0 &&
         std::isfinite(c.radius + c.half_height + norm(c.centre) + norm(c.axis));
}
bool sizes_ok(const SphereObstacle& s) { return s.radius >= 0.0 && std::isfinite(s.radius + norm(s.centre)); }
bool sizes_ok(const CapsuleObstacle& c) {
  return c.radius >= 0.0 && std::isfinite(c.radius + norm(c.a) + norm(c.b));
}

void check_param(double v, bool positive, const char* name) {
  if (std::isfinite(v) && (positive ? v > 0.0 : v >= 0.0)) return;
  std::ostringstream s;
  s << "cloud scene: parameter '" << name << "' must be " << (positive ? "positive" : "non-negative")
    << " and finite (got " << v << ")";
  throw Error(s.str());
}

struct Builder {
  explicit Builder(const CloudSceneParams& params) : p(params) {}
  const CloudSceneParams& p;
  std::vector<Vec3> raw;
  double need = 0.0;  // the padding the primitives need before the filter
  double min_spacing = 1e300, max_spacing = 0.0;
  std::size_t interior = 0;

  template <class O>
  double spacing_for(const O& o) const {
    if (p.points_per_object <= 0) return p.spacing;
    const double a = surface_area(o);
    return a > 0 ? std::sqrt(a / p.points_per_object) : 1.0;  // zero area: one point whatever the spacing
  }

  // The surface patterns emit at most 1.33 area / spacing^2 points (coarse curved ones; about
  // 1.0-1.1 at fine spacings), so 1.5x is an upper bound that still lets a 2 M point cloud pass.
  template <class O>
  double estimate(const O& o) const {
    const double s = spacing_for(o);
    double e = 1.5 * surface_area(o) / (s * s) + 64;
    // The core's spacing is about fill_radius + the surface's covering radius (add() below);
    // these bounds on it keep 3x its volume count an upper bound.
    const double core = std::max(0.7 * s, 0.75 * p.fill_radius);
    if (p.fill_radius > 0) e += 3 * volume(o) / (core * core * core);
    return e;
  }

  std::string largest;  // the primitive with the largest estimate, "box 3"
  double largest_estimate = 0.0;

  template <class O>
  double estimate(const O& o, const char* kind, std::size_t index) {
    const std::string name = std::string(kind) + " " + std::to_string(index);
    if (!sizes_ok(o)) throw Error("cloud scene: " + name + " has a negative or non-finite size or position");
    const double e = estimate(o);
    if (!(e <= largest_estimate)) largest = name, largest_estimate = e;  // also NaN
    return e;
  }

  // After each primitive: the estimate bounds the sampled points, but not provably; this
  // stops a cloud that outgrows the limit anyway.
  void check_size() const {
    if (static_cast<double>(raw.size()) > kMaxCloudPoints)
      throw Error("cloud scene: more than " + std::to_string(static_cast<long>(kMaxCloudPoints)) +
                  " points sampled; use a larger spacing or fewer points per object");
  }

  template <class O>
  void add(const O& o) {
    const double s = spacing_for(o);
    min_spacing = std::min(min_spacing, s);
    max_spacing = std::max(max_spacing, s);
    const double surface = cover_surface(o, s, raw);
    need = std::max(need, surface);
    if (p.fill_radius <= 0) return;
    // Points wholly inside (depth > r >= fill_radius) need a core point within
    // r + surface: a core cover of radius fill_radius + surface adds no padding.
    const std::size_t first = raw.size();
    const double target = p.fill_radius + surface;
    double core_spacing = target, core = 0.0;
    for (int attempt = 0; attempt < 8; ++attempt) {
      raw.resize(first);
      core = cover_core(o, p.fill_radius, core_spacing, raw);
      if (core <= target) break;
      core_spacing *= 0.97 * target / core;
    }
    need = std::max(need, core - p.fill_radius);
    interior += raw.size() - first;
  }
};

}  // namespace

CloudScene make_cloud_scene(const Scene& truth, const CloudSceneParams& params) {
  if (params.points_per_object > 0)
    check_param(params.points_per_object, true, "points_per_object");
  else
    check_param(params.spacing, true, "spacing");
  check_param(params.points_per_object, false, "points_per_object");
  check_param(params.filter_spacing, false, "filter_spacing");
  check_param(params.fill_radius, false, "fill_radius");
  if (!(truth.point_radius >= 0.0 && std::isfinite(truth.point_radius)))
    throw Error("cloud scene: the scene's point_radius must be non-negative and finite");

  // The scene's own points are balls of point_radius (a single point when it is 0).
  std::vector<SphereObstacle> balls = truth.spheres;
  for (const Vec3& q : truth.points) balls.push_back({q, truth.point_radius});

  CloudScene out;
  Builder b(params);
  double estimate = 0;  // also checks every primitive's sizes
  for (std::size_t i = 0; i < balls.size(); ++i)
    estimate += b.estimate(balls[i], i < truth.spheres.size() ? "sphere" : "point", i);
  for (std::size_t i = 0; i < truth.capsules.size(); ++i)
    estimate += b.estimate(truth.capsules[i], "capsule", i);
  for (std::size_t i = 0; i < truth.cylinders.size(); ++i)
    estimate += b.estimate(truth.cylinders[i], "cylinder", i);
  for (std::size_t i = 0; i < truth.boxes.size(); ++i) estimate += b.estimate(truth.boxes[i], "box", i);
  if (!(estimate <= kMaxCloudPoints)) {  // also NaN; checked before anything is allocated
    std::ostringstream s;
    s << "cloud scene: these parameters give about " << estimate << " points (" << b.largest
      << " alone about " << b.largest_estimate << "), more than " << kMaxCloudPoints
      << "; use a larger spacing, fewer points per object or smaller primitives";
    throw Error(s.str());
  }

  const Stopwatch sample;
  b.raw.reserve(static_cast<std::size_t>(std::min(estimate / 3, kMaxCloudPoints)));
  for (const auto& o : balls) b.add(o), b.check_size();
  for (const auto& o : truth.capsules) b.add(o), b.check_size();
  for (const auto& o : truth.cylinders) b.add(o), b.check_size();
  for (const auto& o : truth.boxes) b.add(o), b.check_size();
  out.sample_seconds = sample.seconds();

  const Stopwatch filter;
  out.scene.points = filter_point_cloud(b.raw, PointCloudFilter{.min_spacing = params.filter_spacing});
  out.filter_seconds = filter.seconds();

  // CAPT stores points in float: each coordinate moves by at most half an ulp, 2^-24 |x|, so
  // a point by at most sqrt(3) 2^-24 max|x| < 1.1e-7 max|x|; 1e-6 more covers double rounding.
  double extent = 0.0;
  for (const Vec3& q : out.scene.points)
    for (int d = 0; d < 3; ++d) extent = std::max(extent, std::abs(q[d]));
  out.rounding_margin = 1e-6 + 2e-7 * extent;
  out.covering_radius = b.need;
  out.padding = b.need + params.filter_spacing + out.rounding_margin;
  out.raw_points = b.raw.size();
  out.kept_points = out.scene.points.size();
  out.interior_points = b.interior;
  out.min_spacing = b.raw.empty() ? 0.0 : b.min_spacing;
  out.max_spacing = b.max_spacing;
  return out;
}

}  // namespace replan
