#pragma once
// The Boost.Geometry types the oracle uses for polygon intersection and union, and the
// conversions from and to its own vertex lists. Polygons are counter-clockwise and closed
// (Boost's ring repeats the first vertex at the end; ours do not).
// Only .cpp files include this header. g++ 12 reports a false -Wmaybe-uninitialized inside
// Boost.Geometry's rescale policy (boost/geometry/policies/robustness/rescale_policy.hpp);
// clang has no such warning (and would warn about the unknown name).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// Boost 1.74 rescales coordinates to integers inside its overlay operations by default, which
// moves intersection points by ~1e-8 here: enough to swallow a start that keeps the 2e-9
// clearance. Without rescaling the points are exact up to double rounding. (Later Boost
// versions made this the default.)
#define BOOST_GEOMETRY_NO_ROBUSTNESS
// Boost 1.74's own headers include its deprecated ones; silence those notes.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <vector>

#include "replan/geometry/vec.hpp"

namespace replan::oracle {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;
using BgBox = bg::model::box<BgPoint>;

inline void to_bg_ring(const std::vector<Vec2>& pts, BgPolygon::ring_type& ring) {
  ring.clear();
  for (const Vec2& p : pts) ring.emplace_back(p[0], p[1]);
  if (!pts.empty()) ring.emplace_back(pts.front()[0], pts.front()[1]);
}

inline void to_bg(const std::vector<Vec2>& pts, BgPolygon& poly) {
  poly.clear();
  to_bg_ring(pts, poly.outer());
}

inline void from_bg_ring(const BgPolygon::ring_type& ring, std::vector<Vec2>& out) {
  out.clear();
  for (const auto& p : ring) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
}

}  // namespace replan::oracle
