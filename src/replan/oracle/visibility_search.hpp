#pragma once
// Shortest path among polygonal obstacles: A* over the visibility graph, with the visibility
// of an edge checked lazily (only when the edge is popped from the queue, so most candidate
// edges are never checked). Obstacles are open sets here: a path may touch their boundary.
//
// Graph vertices are the start, the goal and the convex corners of the obstacle regions
// inside the bounds (a shortest path bends only there). A candidate edge must be tangent at
// each corner it ends in (the corner's two neighbours on one side of the edge's line), which
// removes most pairs before any visibility check.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "replan/environments/sensed_view.hpp"
#include "replan/oracle/obstacle_set.hpp"
#include "replan/planners/problem.hpp"

namespace replan::oracle {

struct SearchStats {
  std::size_t vertices = 0;
  std::size_t expansions = 0;
  std::size_t visibility_checks = 0;
};

class VisibilitySearch {
 public:
  // Finds the shortest path from start to goal that enters no region's interior and passes
  // through no pinch. Start and goal may lie in regions (the outer polygons reach beyond the
  // true obstacles; rounding can put a point in an inner one): an edge from start or goal
  // ignores the regions holding them. With `escape` (the true obstacles; for the upper bound)
  // such an edge must be valid there, and a region the point only touches is ignored too.
  // Without (the lower bound) ignoring a region only makes the search more permissive. Returns false when no
  // path exists; otherwise writes the path (start ... goal) and its length.
  bool solve(const ObstacleSet& obstacles, const Box2& bounds, const Vec2& start, const Vec2& goal,
             const SensedView* escape, Path<2>& path, double& cost);
  const SearchStats& stats() const { return stats_; }

 private:
  struct Entry {
    double f, g;
    std::uint32_t vertex, parent;
  };
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  bool tangent(std::uint32_t corner, const Vec2& other) const;
  bool segment_free(const Vec2& a, const Vec2& b, const std::vector<std::uint32_t>& skip) const;
  bool edge_free(std::uint32_t u, std::uint32_t v) const;

  const ObstacleSet* obs_ = nullptr;
  const SensedView* escape_ = nullptr;
  // Vertex 0 is the start, 1 the goal, the others obstacle corners with their two neighbours.
  std::vector<Vec2> at_, prev_, next_;
  std::vector<std::uint32_t> skip_start_, skip_goal_, none_;
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<char> closed_;
  std::vector<Entry> heap_;
  mutable std::vector<double> ts_;
  mutable std::vector<std::uint32_t> skip_both_;
  SearchStats stats_;
};

}  // namespace replan::oracle
