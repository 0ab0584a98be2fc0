#pragma once
// Exact segment tests against the closed obstacle primitives. "Exact" means decided from the
// geometry, not by sampling points: a segment collides iff it shares a point with the closed
// set, up to floating-point rounding of the inputs.
#include <algorithm>
#include <utility>

#include "replan/geometry/box.hpp"

namespace replan {

// Parameter interval [t0, t1] of the segment a + t (b - a), t in [0, 1], that lies inside the
// closed box (Liang-Barsky clipping). Returns false when the segment misses the box.
inline bool clip_segment(const Vec2& a, const Vec2& b, const Box2& box, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] < box.lo[i] || a[i] > box.hi[i]) return false;
      continue;
    }
    double lo = (box.lo[i] - a[i]) / d;
    double hi = (box.hi[i] - a[i]) / d;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

// Squared distance from c to the part of the segment a + t (b - a) with t in [t0, t1].
inline double squared_distance_to_subsegment(const Vec2& a, const Vec2& b, double t0, double t1,
                                             const Vec2& c) {
  const Vec2 d = b - a;
  const double dd = squared_norm(d);
  double t = dd > 0.0 ? dot(c - a, d) / dd : 0.0;
  t = std::clamp(t, t0, t1);
  return squared_distance(a + d * t, c);
}

// Does the segment ab meet the closed box?
inline bool segment_meets_box(const Vec2& a, const Vec2& b, const Box2& box) {
  double t0, t1;
  return clip_segment(a, b, box, t0, t1);
}

// Does the segment ab meet (closed box) intersected with (closed disc)? The part of the
// segment inside the box is one sub-segment (the box is convex); it meets the disc iff its
// closest point to the centre is within the radius.
inline bool segment_meets_box_and_disc(const Vec2& a, const Vec2& b, const Box2& box, const Disc& disc) {
  double t0, t1;
  if (!clip_segment(a, b, box, t0, t1)) return false;
  return squared_distance_to_subsegment(a, b, t0, t1, disc.center) <= disc.radius * disc.radius;
}

}  // namespace replan
