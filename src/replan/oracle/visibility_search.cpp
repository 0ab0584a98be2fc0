#include "replan/oracle/visibility_search.hpp"

#include <algorithm>
#include <cmath>

namespace replan::oracle {

namespace {

// Sign of the turn a -> b -> c. The two products are compared, not subtracted, so that a
// fused multiply-add cannot make a repeated point (c == b or c == a) look non-collinear.
int orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double l = (b[0] - a[0]) * (c[1] - a[1]);
  const double r = (b[1] - a[1]) * (c[0] - a[0]);
  return (l > r) - (l < r);
}

constexpr auto heap_less = [](const auto& x, const auto& y) { return x.f > y.f; };  // min-heap on f

}  // namespace

bool VisibilitySearch::tangent(std::uint32_t corner, const Vec2& other) const {
  if (corner < 2) return true;
  const int s1 = orient(at_[corner], other, prev_[corner]);
  const int s2 = orient(at_[corner], other, next_[corner]);
  return s1 * s2 >= 0;
}

bool VisibilitySearch::segment_free(const Vec2& a, const Vec2& b,
                                    const std::vector<std::uint32_t>& skip) const {
  const ObstacleSet& o = *obs_;
  const double x0 = std::min(a[0], b[0]), x1 = std::max(a[0], b[0]);
  const double y0 = std::min(a[1], b[1]), y1 = std::max(a[1], b[1]);
  const Vec2 d = b - a;
  const double dd = squared_norm(d);
  auto param = [&](const Vec2& q) { return dd > 0.0 ? dot(q - a, d) / dd : 0.0; };

  for (const Vec2& p : o.pinches)
    if (p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1 && orient(a, b, p) == 0) return false;

  for (std::uint32_t r = 0; r < o.regions.size(); ++r) {
    const ObstacleSet::Region& region = o.regions[r];
    if (region.box.hi[0] < x0 || region.box.lo[0] > x1 || region.box.hi[1] < y0 || region.box.lo[1] > y1)
      continue;
    if (std::find(skip.begin(), skip.end(), r) != skip.end()) continue;
    bool touched = false;
    ts_.clear();
    for (std::uint32_t k = region.ring_begin; k < region.ring_end; ++k) {
      const ObstacleSet::Ring& ring = o.rings[k];
      if (ring.box.hi[0] < x0 || ring.box.lo[0] > x1 || ring.box.hi[1] < y0 || ring.box.lo[1] > y1) continue;
      for (std::uint32_t i = ring.begin, j = ring.end - 1; i < ring.end; j = i++) {
        const Vec2& q0 = o.pts[j];
        const Vec2& q1 = o.pts[i];
        if (std::max(q0[0], q1[0]) < x0 || std::min(q0[0], q1[0]) > x1 || std::max(q0[1], q1[1]) < y0 ||
            std::min(q0[1], q1[1]) > y1)
          continue;
        const int o1 = orient(a, b, q0), o2 = orient(a, b, q1);
        if (o1 * o2 > 0) continue;  // the edge lies on one side of ab's line
        const int o3 = orient(q0, q1, a), o4 = orient(q0, q1, b);
        if (o3 * o4 > 0) continue;
        if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return false;  // a proper crossing
        if (o1 == 0 && o2 == 0) {  // collinear: touching where the two overlap
          const double t0 = param(q0), t1 = param(q1);
          if (std::max(t0, t1) < 0.0 || std::min(t0, t1) > 1.0) continue;
          ts_.push_back(std::clamp(t0, 0.0, 1.0));
          ts_.push_back(std::clamp(t1, 0.0, 1.0));
          touched = true;
          continue;
        }
        // One end of either segment lies on the other: the two touch at that point.
        if (o1 == 0) ts_.push_back(std::clamp(param(q0), 0.0, 1.0));
        if (o2 == 0) ts_.push_back(std::clamp(param(q1), 0.0, 1.0));
        touched = true;
      }
    }
    if (!touched) continue;
    // The segment touches the region's boundary at these parameters: between two of them it is
    // wholly inside or wholly outside; test one point of each part.
    ts_.push_back(0.0);
    ts_.push_back(1.0);
    std::sort(ts_.begin(), ts_.end());
    for (std::size_t k = 1; k < ts_.size(); ++k) {
      if (ts_[k] - ts_[k - 1] <= 1e-12) continue;
      const Vec2 mid = a + d * (0.5 * (ts_[k - 1] + ts_[k]));
      if (o.in_interior(r, mid)) return false;
    }
  }
  return true;
}

bool VisibilitySearch::edge_free(std::uint32_t u, std::uint32_t v) const {
  ++const_cast<SearchStats&>(stats_).visibility_checks;
  const Vec2& a = at_[u];
  const Vec2& b = at_[v];
  // Start or goal on or in a region: their edges ignore it (and are checked against the true
  // obstacles, when given).
  const bool from_start = u == 0 || v == 0, from_goal = u == 1 || v == 1;
  if (from_start || from_goal) {
    auto& skip = skip_both_;
    skip.clear();
    if (from_start) skip.insert(skip.end(), skip_start_.begin(), skip_start_.end());
    if (from_goal) skip.insert(skip.end(), skip_goal_.begin(), skip_goal_.end());
    if (skip.empty()) return segment_free(a, b, none_);
    return segment_free(a, b, skip) && (escape_ == nullptr || escape_->motion_valid(a, b));
  }
  return segment_free(a, b, none_);
}

bool VisibilitySearch::solve(const ObstacleSet& obstacles, const Box2& bounds, const Vec2& start,
                             const Vec2& goal, const SensedView* escape, Path<2>& path, double& cost) {
  obs_ = &obstacles;
  escape_ = escape;
  stats_ = {};
  at_.assign({start, goal});
  prev_.assign({start, goal});
  next_.assign({start, goal});
  skip_start_.clear();
  skip_goal_.clear();
  for (std::uint32_t r = 0; r < obstacles.regions.size(); ++r) {
    // With the true obstacles to check against, a point on a region's boundary escapes it
    // too; without, only a point inside (by rounding) does: ignoring a region the point merely
    // touches would let an edge pass through it.
    const int need = escape != nullptr ? 0 : 1;
    if (obstacles.classify(r, start) >= need) skip_start_.push_back(r);
    if (obstacles.classify(r, goal) >= need) skip_goal_.push_back(r);
  }

  // Convex corners inside the bounds, not pinches, not inside another region (possible only
  // when a union was refused).
  const auto& pts = obstacles.pts;
  for (std::uint32_t r = 0; r < obstacles.regions.size(); ++r) {
    const auto& region = obstacles.regions[r];
    for (std::uint32_t k = region.ring_begin; k < region.ring_end; ++k) {
      const auto& ring = obstacles.rings[k];
      const std::uint32_t m = ring.end - ring.begin;
      for (std::uint32_t i = 0; i < m; ++i) {
        const Vec2& p = pts[ring.begin + (i + m - 1) % m];
        const Vec2& v = pts[ring.begin + i];
        const Vec2& n = pts[ring.begin + (i + 1) % m];
        if (orient(p, v, n) <= 0 || !bounds.contains(v)) continue;
        if (std::find(obstacles.pinches.begin(), obstacles.pinches.end(), v) != obstacles.pinches.end())
          continue;
        bool buried = false;
        if (!obstacles.merged)
          for (std::uint32_t s = 0; s < obstacles.regions.size() && !buried; ++s)
            buried = s != r && obstacles.in_interior(s, v);
        if (buried) continue;
        at_.push_back(v);
        prev_.push_back(p);
        next_.push_back(n);
      }
    }
  }
  const auto nv = static_cast<std::uint32_t>(at_.size());
  stats_.vertices = nv;
  g_.assign(nv, 0.0);
  parent_.assign(nv, kNone);
  closed_.assign(nv, 0);
  heap_.clear();
  heap_.push_back({distance(start, goal), 0.0, 0, kNone});

  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), heap_less);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (closed_[e.vertex]) continue;
    if (e.parent != kNone && !edge_free(e.parent, e.vertex)) continue;
    closed_[e.vertex] = 1;
    g_[e.vertex] = e.g;
    parent_[e.vertex] = e.parent;
    if (e.vertex == 1) break;
    ++stats_.expansions;
    const Vec2 u = at_[e.vertex];
    // From a start (to a goal) inside a grown obstacle, an edge leaves (enters) that obstacle
    // through one of its corners: no tangency there.
    const bool tangent_at_w = !(e.vertex == 0 && !skip_start_.empty());
    for (std::uint32_t w = 1; w < nv; ++w) {
      if (closed_[w]) continue;
      if (!(w == 1 && !skip_goal_.empty()) && !tangent(e.vertex, at_[w])) continue;
      if (tangent_at_w && !tangent(w, u)) continue;
      const double g = e.g + distance(u, at_[w]);
      heap_.push_back({g + distance(at_[w], goal), g, w, e.vertex});
      std::push_heap(heap_.begin(), heap_.end(), heap_less);
    }
  }
  if (!closed_[1]) return false;
  path.clear();
  for (std::uint32_t v = 1; v != kNone; v = parent_[v]) path.push_back(at_[v]);
  std::reverse(path.begin(), path.end());
  cost = path_length(path);
  return true;
}

}  // namespace replan::oracle
