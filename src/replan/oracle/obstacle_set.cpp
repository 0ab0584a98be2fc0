#include "replan/oracle/obstacle_set.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>

#include "replan/oracle/internal/boost_geometry.hpp"

namespace replan::oracle {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Box2 box_of(const std::vector<Vec2>& pts, std::size_t begin, std::size_t end) {
  Box2 b{{kInf, kInf}, {-kInf, -kInf}};
  for (std::size_t i = begin; i < end; ++i)
    for (int k = 0; k < 2; ++k) {
      b.lo[k] = std::min(b.lo[k], pts[i][k]);
      b.hi[k] = std::max(b.hi[k], pts[i][k]);
    }
  return b;
}

// Squared distance from p to the segment ab.
double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = squared_norm(d);
  const double t = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return squared_distance(p, a + d * t);
}

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

void append_ring(const BgPolygon::ring_type& ring, ObstacleSet& out) {
  const auto begin = static_cast<std::uint32_t>(out.pts.size());
  for (const auto& p : ring) out.pts.push_back({p.x(), p.y()});
  if (out.pts.size() > begin + 1u && out.pts.back() == out.pts[begin]) out.pts.pop_back();
  const auto end = static_cast<std::uint32_t>(out.pts.size());
  if (end - begin < 3) {
    out.pts.resize(begin);
    return;
  }
  out.rings.push_back({begin, end, box_of(out.pts, begin, end)});
}

void append_region(const BgPolygon& poly, ObstacleSet& out) {
  const auto first = static_cast<std::uint32_t>(out.rings.size());
  append_ring(poly.outer(), out);
  if (out.rings.size() == first) return;  // no area
  for (const auto& hole : poly.inners()) append_ring(hole, out);
  out.regions.push_back({first, static_cast<std::uint32_t>(out.rings.size()), out.rings[first].box});
}

}  // namespace

void ObstacleSet::clear() {
  pts.clear();
  rings.clear();
  regions.clear();
  pinches.clear();
  merged = true;
}

bool ObstacleSet::in_interior(std::size_t r, const Vec2& p) const {
  return classify(r, p) > 0;
}

bool ObstacleSet::touches(std::size_t r, const Vec2& p) const { return classify(r, p) >= 0; }

int ObstacleSet::classify(std::size_t r, const Vec2& p) const {
  const Region& region = regions[r];
  const double tol = boundary_tolerance;
  if (p[0] < region.box.lo[0] - tol || p[0] > region.box.hi[0] + tol ||
      p[1] < region.box.lo[1] - tol || p[1] > region.box.hi[1] + tol)
    return -1;
  const double tol2 = boundary_tolerance * boundary_tolerance;
  bool inside = false;
  for (std::uint32_t k = region.ring_begin; k < region.ring_end; ++k) {
    const Ring& ring = rings[k];
    for (std::uint32_t i = ring.begin, j = ring.end - 1; i < ring.end; j = i++) {
      const Vec2& a = pts[j];
      const Vec2& b = pts[i];
      if (squared_distance_to_segment(p, a, b) <= tol2) return 0;
      // Crossing number of the ray from p toward +x.
      if ((a[1] > p[1]) != (b[1] > p[1])) {
        const double x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
        if (x > p[0]) inside = !inside;
      }
    }
  }
  return inside ? 1 : -1;
}

void build_obstacle_set(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out) {
  out.clear();
  const double extent = std::max(bounds.hi[0] - bounds.lo[0], bounds.hi[1] - bounds.lo[1]);
  out.boundary_tolerance = 1e-12 * extent;

  // Polygon n (one past the last) is the frame: everything outside the bounds.
  const std::size_t n = polygons.size();
  std::vector<Box2> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = box_of(polygons[i], 0, polygons[i].size());
  DisjointSets groups(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (polygons[i].empty()) continue;
    const Box2& b = boxes[i];
    if (b.lo[0] <= bounds.lo[0] || b.lo[1] <= bounds.lo[1] || b.hi[0] >= bounds.hi[0] ||
        b.hi[1] >= bounds.hi[1])
      groups.join(i, n);
    for (std::size_t j = 0; j < i; ++j)
      if (!polygons[j].empty() && b.intersects(boxes[j])) groups.join(i, j);
  }

  BgPolygon frame;
  {
    const double m = extent;
    to_bg_ring({{bounds.lo[0] - m, bounds.lo[1] - m}, {bounds.hi[0] + m, bounds.lo[1] - m},
                {bounds.hi[0] + m, bounds.hi[1] + m}, {bounds.lo[0] - m, bounds.hi[1] + m}},
               frame.outer());
    frame.inners().emplace_back();
    to_bg_ring({bounds.lo, {bounds.lo[0], bounds.hi[1]}, bounds.hi, {bounds.hi[0], bounds.lo[1]}},
               frame.inners().back());
  }

  std::vector<std::vector<std::size_t>> members(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    if (i == n || !polygons[i].empty()) members[groups.find(i)].push_back(i);

  BgPolygon poly;
  BgMultiPolygon acc, next;
  for (const auto& group : members) {
    if (group.empty()) continue;
    auto as_bg = [&](std::size_t i) -> const BgPolygon& {
      if (i == n) return frame;
      to_bg(polygons[i], poly);
      return poly;
    };
    if (group.size() == 1) {
      append_region(as_bg(group[0]), out);
      continue;
    }
    try {
      acc.clear();
      acc.push_back(as_bg(group[0]));
      for (std::size_t k = 1; k < group.size(); ++k) {
        next.clear();
        bg::union_(acc, as_bg(group[k]), next);
        acc.swap(next);
      }
      for (const auto& p : acc) append_region(p, out);
    } catch (const std::exception&) {
      // Boost.Geometry refuses some nearly degenerate inputs; keep the polygons apart.
      out.merged = false;
      for (const std::size_t i : group) append_region(as_bg(i), out);
    }
  }

  // Pinches: a vertex that occurs twice in the union's boundary. (Polygons kept apart share
  // vertices without pinching, so then none are recorded: passable pinches only lower the
  // lower bound, never make it wrong.)
  if (!out.merged) return;
  std::vector<Vec2> sorted = out.pts;
  std::sort(sorted.begin(), sorted.end(), [](const Vec2& a, const Vec2& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1] && (out.pinches.empty() || out.pinches.back() != sorted[i]))
      out.pinches.push_back(sorted[i]);
}

}  // namespace replan::oracle
