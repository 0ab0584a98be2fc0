#include "replan/oracle/piece_polygons.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "replan/oracle/internal/boost_geometry.hpp"

namespace replan::oracle {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Twice the signed area of o, a, b; the products are compared so that a fused multiply-add
// cannot turn exactly collinear points into a turn.
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  const double l = (a[0] - o[0]) * (b[1] - o[1]);
  const double r = (a[1] - o[1]) * (b[0] - o[0]);
  return l == r ? 0.0 : l - r;
}

// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped.
void convex_hull(std::vector<Vec2>& pts, Polygon& out) {
  out.clear();
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return;
  out.resize(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(out[k - 2], out[k - 1], pts[i]) <= 0) --k;
    out[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(out[k - 2], out[k - 1], pts[i - 1]) <= 0) --k;
    out[k++] = pts[i - 1];
  }
  out.resize(k - 1);
  if (out.size() < 3) out.clear();
}

// Angular intervals [a0, a1] (a1 > a0, a1 - a0 <= 2 pi) of the circle (c, r) inside the
// closed rectangle.
void arcs_in_rect(const Box2& rect, const Vec2& c, double r, std::vector<std::pair<double, double>>& arcs) {
  arcs.clear();
  double angles[8];
  int n = 0;
  for (int axis = 0; axis < 2; ++axis) {
    const int other = 1 - axis;
    for (const double line : {rect.lo[axis], rect.hi[axis]}) {
      const double d = line - c[axis];
      if (std::abs(d) > r) continue;
      const double h = std::sqrt(std::max(0.0, r * r - d * d));
      for (const double s : {-h, h}) {
        const double v = c[other] + s;
        if (v < rect.lo[other] || v > rect.hi[other]) continue;
        const double dx = axis == 0 ? d : s, dy = axis == 0 ? s : d;
        double a = std::atan2(dy, dx);
        if (a < 0) a += kTwoPi;
        angles[n++] = a;
      }
    }
  }
  auto inside = [&](double a) {
    const Vec2 p{c[0] + r * std::cos(a), c[1] + r * std::sin(a)};
    return rect.contains(p);
  };
  if (n == 0) {
    if (inside(0.0)) arcs.emplace_back(0.0, kTwoPi);
    return;
  }
  for (int i = 1; i < n; ++i)  // insertion sort of at most 8 angles
    for (int j = i; j > 0 && angles[j - 1] > angles[j]; --j) std::swap(angles[j - 1], angles[j]);
  for (int i = 0; i < n; ++i) {
    const double a0 = angles[i];
    const double a1 = i + 1 < n ? angles[i + 1] : angles[0] + kTwoPi;
    if (a1 - a0 <= 0.0) continue;  // a tangency counted twice
    if (inside(0.5 * (a0 + a1))) arcs.emplace_back(a0, a1);
  }
}

Vec2 on_circle(const Vec2& c, double r, double a) { return {c[0] + r * std::cos(a), c[1] + r * std::sin(a)}; }

Vec2 clamp_to(const Box2& b, Vec2 p) {
  for (int i = 0; i < 2; ++i) p[i] = std::clamp(p[i], b.lo[i], b.hi[i]);
  return p;
}

int segments_for(double sweep, double step) {
  // At most a quarter turn per segment keeps the tangent chain bounded (cos(step / 2) >= 0.7).
  const double s = std::min(step, 0.5 * std::numbers::pi);
  return std::max(1, static_cast<int>(std::ceil(sweep / s - 1e-12)));
}

void rect_polygon(const Box2& b, Polygon& out) { out = {b.lo, {b.hi[0], b.lo[1]}, b.hi, {b.lo[0], b.hi[1]}}; }

}  // namespace

double arc_step_for_sagitta(double radius, double sagitta) {
  if (!(radius > 0.0) || sagitta >= radius) return std::numbers::pi;
  return 2.0 * std::acos(1.0 - sagitta / radius);
}

void inner_polygon(const SensedView::Piece& piece, double step, Polygon& out) {
  if (piece.whole) return rect_polygon(piece.rect, out);
  const Box2& R = piece.rect;
  const Vec2 c = piece.disc.center;
  const double r = piece.disc.radius;
  std::vector<std::pair<double, double>> arcs;
  arcs_in_rect(R, c, r, arcs);
  std::vector<Vec2> pts;
  for (const Vec2& corner : {R.lo, Vec2{R.hi[0], R.lo[1]}, R.hi, Vec2{R.lo[0], R.hi[1]}})
    if (piece.disc.contains(corner)) pts.push_back(corner);
  for (const auto& [a0, a1] : arcs) {
    const int k = segments_for(a1 - a0, step);
    for (int j = 0; j <= k; ++j) pts.push_back(clamp_to(R, on_circle(c, r, a0 + (a1 - a0) * j / k)));
  }
  convex_hull(pts, out);
}

void outer_polygon(const SensedView::Piece& piece, double step, double clearance, Polygon& out) {
  const Box2 R{piece.rect.lo - Vec2{clearance, clearance}, piece.rect.hi + Vec2{clearance, clearance}};
  if (piece.whole) return rect_polygon(R, out);
  const Vec2 c = piece.disc.center;
  const double r = piece.disc.radius + clearance;
  std::vector<std::pair<double, double>> arcs;
  arcs_in_rect(R, c, r, arcs);
  std::vector<Vec2> pts;
  bool protrudes = false;  // some chain vertex outside R: the hull must be clipped to R
  for (const Vec2& corner : {R.lo, Vec2{R.hi[0], R.lo[1]}, R.hi, Vec2{R.lo[0], R.hi[1]}})
    if (squared_distance(corner, c) <= r * r) pts.push_back(corner);
  for (const auto& [a0, a1] : arcs) {
    const int k = segments_for(a1 - a0, step);
    const double h = (a1 - a0) / k;
    // The chain's vertices: the arc's two ends on the circle (which lies inside the chain's
    // polygon, tangent at them) and the crossings of consecutive tangents, at r / cos(h / 2),
    // a hair further out so that rounding cannot pull an edge inside the circle.
    const double far = r / std::cos(0.5 * h) * (1.0 + 1e-15);
    pts.push_back(clamp_to(R, on_circle(c, r, a0)));
    pts.push_back(clamp_to(R, on_circle(c, r, a1)));
    for (int j = 0; j < k; ++j) {
      const Vec2 p = on_circle(c, far, a0 + h * (j + 0.5));
      protrudes = protrudes || !R.contains(p);
      pts.push_back(p);
    }
  }
  convex_hull(pts, out);
  if (!protrudes || out.empty()) return;
  // Clip the hull to R (Boost.Geometry: a convex polygon ∩ a box is one convex polygon).
  BgPolygon hull;
  to_bg(out, hull);
  BgBox box{{R.lo[0], R.lo[1]}, {R.hi[0], R.hi[1]}};
  std::vector<BgPolygon> clipped;
  bg::intersection(box, hull, clipped);
  out.clear();
  if (clipped.empty()) return;
  from_bg_ring(clipped.front().outer(), out);
}

}  // namespace replan::oracle
