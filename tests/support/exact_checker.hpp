#pragma once
// An independent collision checker for the tests. It shares no code with the planner's checker
// (replan/geometry/segment.hpp, SensedView): rectangles are tested with orientation predicates
// in long double, discs by closest-point distance in long double, and both are cross-checked
// by dense point sampling (every 1e-4 along the segment). A rectangle test answers "collides"
// when either method finds a contact, so it errs toward reporting collisions. For a sensed
// piece (rectangle ∩ disc) the exact rectangle and disc tests are necessary conditions; then
// the in-disc part of the segment is tested against the rectangle, and near misses sampled.
// Obstacles are closed sets throughout.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "replan/geometry/box.hpp"  // the Box2 / Disc / Vec2 types only, none of their tests

namespace exact {

using replan::Box2;
using replan::Disc;
using replan::Vec2;
using Polyline = std::vector<Vec2>;

// Spacing of the dense-sampling cross-check.
inline constexpr long double kSampleStep = 1e-4L;

struct LPoint {
  long double x, y;
};
inline LPoint lp(const Vec2& p) { return {p[0], p[1]}; }

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
inline int orientation(const LPoint& a, const LPoint& b, const LPoint& c) {
  const long double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}

// For r collinear with pq: does r lie on the closed segment pq?
inline bool within(const LPoint& p, const LPoint& q, const LPoint& r) {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}

// Do the closed segments p1p2 and q1q2 share a point (proper, touching or overlapping)?
inline bool segments_intersect(const LPoint& p1, const LPoint& p2, const LPoint& q1, const LPoint& q2) {
  const int d1 = orientation(q1, q2, p1), d2 = orientation(q1, q2, p2);
  const int d3 = orientation(p1, p2, q1), d4 = orientation(p1, p2, q2);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(q1, q2, p1)) || (d2 == 0 && within(q1, q2, p2)) ||
         (d3 == 0 && within(p1, p2, q1)) || (d4 == 0 && within(p1, p2, q2));
}

inline bool in_rect(const LPoint& p, const Box2& r) {
  return r.lo[0] <= p.x && p.x <= r.hi[0] && r.lo[1] <= p.y && p.y <= r.hi[1];
}
inline bool in_disc(const LPoint& p, const Disc& d) {
  const long double dx = p.x - d.center[0], dy = p.y - d.center[1];
  const long double r = d.radius;
  return dx * dx + dy * dy <= r * r;
}

// Segment vs closed rectangle: an endpoint inside, or a contact with one of the four edges.
inline bool segment_hits_rect_exact(const LPoint& a, const LPoint& b, const Box2& r) {
  if (in_rect(a, r) || in_rect(b, r)) return true;
  const LPoint c[4] = {{r.lo[0], r.lo[1]}, {r.hi[0], r.lo[1]}, {r.hi[0], r.hi[1]}, {r.lo[0], r.hi[1]}};
  for (int k = 0; k < 4; ++k)
    if (segments_intersect(a, b, c[k], c[(k + 1) % 4])) return true;
  return false;
}

inline LPoint at(const LPoint& a, const LPoint& b, long double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}
inline long double seg_length(const LPoint& a, const LPoint& b) {
  return std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
}

// Dense sampling of the parameter range [t0, t1] of ab; `hit` decides each point.
template <class Hit>
bool sampled_hit(const LPoint& a, const LPoint& b, long double t0, long double t1, Hit hit) {
  const long double len = seg_length(a, b) * (t1 - t0);
  const auto n = static_cast<std::size_t>(std::ceil(len / kSampleStep)) + 1;
  for (std::size_t k = 0; k <= n; ++k)
    if (hit(at(a, b, t0 + (t1 - t0) * static_cast<long double>(k) / static_cast<long double>(n))))
      return true;
  return false;
}

// Does the box of segment pq come within `margin` of the rectangle? (Where sampling can matter.)
inline bool near_rect(const LPoint& p, const LPoint& q, const Box2& r, long double margin) {
  return std::min(p.x, q.x) <= r.hi[0] + margin && std::max(p.x, q.x) >= r.lo[0] - margin &&
         std::min(p.y, q.y) <= r.hi[1] + margin && std::max(p.y, q.y) >= r.lo[1] - margin;
}

inline bool segment_hits_rect_sampled(const Vec2& a, const Vec2& b, const Box2& r) {
  const LPoint la = lp(a), lb = lp(b);
  return near_rect(la, lb, r, 0) &&
         sampled_hit(la, lb, 0.0L, 1.0L, [&](const LPoint& p) { return in_rect(p, r); });
}

inline bool segment_hits_rect(const Vec2& a, const Vec2& b, const Box2& r) {
  return segment_hits_rect_exact(lp(a), lp(b), r) || segment_hits_rect_sampled(a, b, r);
}

// Parameter interval [t0, t1] of ab inside the closed disc (the disc is convex, so one interval);
// false when ab misses the disc, decided by the closest point of ab to the centre.
inline bool disc_interval(const LPoint& a, const LPoint& b, const Disc& d, long double& t0, long double& t1) {
  const long double dx = b.x - a.x, dy = b.y - a.y, dd = dx * dx + dy * dy;
  const long double ex = a.x - d.center[0], ey = a.y - d.center[1];
  const long double r = d.radius;
  if (dd == 0) {
    t0 = t1 = 0;
    return ex * ex + ey * ey <= r * r;
  }
  const long double tc = std::clamp(-(ex * dx + ey * dy) / dd, 0.0L, 1.0L);
  const long double cx = ex + tc * dx, cy = ey + tc * dy;
  if (cx * cx + cy * cy > r * r) return false;
  // Roots of |e + t d|^2 = r^2, clamped to the segment (the closest point lies between them).
  const long double bh = ex * dx + ey * dy, c = ex * ex + ey * ey - r * r;
  const long double s = std::sqrt(std::max(0.0L, bh * bh - dd * c));
  t0 = std::clamp((-bh - s) / dd, 0.0L, tc);
  t1 = std::clamp((-bh + s) / dd, tc, 1.0L);
  return true;
}

// Segment vs closed (rectangle ∩ disc): the part of ab inside the disc must meet the rectangle
// (exact up to the rounding of the interval ends). Near misses are also densely sampled.
inline bool segment_hits_rect_and_disc(const Vec2& a, const Vec2& b, const Box2& r, const Disc& d) {
  const LPoint la = lp(a), lb = lp(b);
  long double t0, t1;
  if (!disc_interval(la, lb, d, t0, t1)) return false;
  if (!segment_hits_rect_exact(la, lb, r)) return false;
  const LPoint p0 = at(la, lb, t0), p1 = at(la, lb, t1);
  if (segment_hits_rect_exact(p0, p1, r)) return true;
  return near_rect(p0, p1, r, 1e-6L) &&
         sampled_hit(la, lb, t0, t1, [&](const LPoint& p) { return in_rect(p, r) && in_disc(p, d); });
}

// Calls f(a, b) for each segment of the path (a one-point path is the segment from it to itself)
// until f returns true.
template <class F>
bool any_segment(const Polyline& path, F f) {
  if (path.size() == 1) return f(path[0], path[0]);
  for (std::size_t k = 1; k < path.size(); ++k)
    if (f(path[k - 1], path[k])) return true;
  return false;
}

// Does the polyline meet any closed box?
inline bool path_hits_boxes(const Polyline& path, const std::vector<Box2>& boxes) {
  return any_segment(path, [&](const Vec2& a, const Vec2& b) {
    for (const auto& r : boxes)
      if (segment_hits_rect(a, b, r)) return true;
    return false;
  });
}

// Does the polyline meet the sensed obstacles (union of boxes) ∩ (union of discs)? A point in
// box i and disc j collides, for any i and j.
inline bool path_hits_sensed(const Polyline& path, const std::vector<Box2>& boxes,
                             const std::vector<Disc>& discs) {
  return any_segment(path, [&](const Vec2& a, const Vec2& b) {
    for (const auto& r : boxes)
      for (const auto& d : discs)
        if (segment_hits_rect_and_disc(a, b, r, d)) return true;
    return false;
  });
}

}  // namespace exact
