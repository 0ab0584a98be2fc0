#pragma once
// Axis-aligned boxes (closed sets) and discs, the obstacle primitives of the 2D worlds.
#include <algorithm>

#include "replan/geometry/vec.hpp"

namespace replan {

template <int D>
struct Box {
  Vec<D> lo;
  Vec<D> hi;
  bool operator==(const Box&) const = default;

  constexpr bool contains(const Vec<D>& p) const {  // closed: the boundary is inside
    for (int i = 0; i < D; ++i)
      if (p[i] < lo[i] || p[i] > hi[i]) return false;
    return true;
  }
  constexpr bool intersects(const Box& o) const {  // closed boxes that touch intersect
    for (int i = 0; i < D; ++i)
      if (o.hi[i] < lo[i] || o.lo[i] > hi[i]) return false;
    return true;
  }
  constexpr Vec<D> size() const { return hi - lo; }
  constexpr Vec<D> center() const { return (lo + hi) * 0.5; }
  constexpr Box translated(const Vec<D>& d) const { return {lo + d, hi + d}; }
};

using Box2 = Box<2>;

struct Disc {
  Vec2 center;
  double radius = 0.0;
  bool operator==(const Disc&) const = default;
  constexpr bool contains(const Vec2& p) const {  // closed
    return squared_distance(p, center) <= radius * radius;
  }
  constexpr Box2 bounds() const {
    return {{center[0] - radius, center[1] - radius}, {center[0] + radius, center[1] + radius}};
  }
};

// Squared distance from p to the closed box b (0 inside).
constexpr double squared_distance(const Box2& b, const Vec2& p) {
  double s = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double d = std::max({b.lo[i] - p[i], 0.0, p[i] - b.hi[i]});
    s += d * d;
  }
  return s;
}

// True when the closed box and the closed disc share at least one point.
constexpr bool intersects(const Box2& b, const Disc& d) {
  return squared_distance(b, d.center) <= d.radius * d.radius;
}

// True when the disc covers the whole box (all four corners inside it).
constexpr bool covers(const Disc& d, const Box2& b) {
  return d.contains(b.lo) && d.contains(b.hi) && d.contains({b.lo[0], b.hi[1]}) &&
         d.contains({b.hi[0], b.lo[1]});
}

// Intersection of two boxes (may be empty: lo > hi on some axis).
constexpr Box2 intersection(const Box2& a, const Box2& b) {
  return {{std::max(a.lo[0], b.lo[0]), std::max(a.lo[1], b.lo[1])},
          {std::min(a.hi[0], b.hi[0]), std::min(a.hi[1], b.hi[1])}};
}

}  // namespace replan
