#pragma once
// The exact-optimum oracle for the 2D problems: the shortest collision-free path of one query
// in a sensed view (obstacles = rectangle ∩ disc pieces) or of a fully known world (plain
// rectangles), with its cost bracketed by a lower and an upper bound.
//
// Pieces with circular arcs are replaced by convex polygons:
//   lower bound: each piece's inscribed polygon (vertices on its arcs), a subset of the piece;
//                the shortest path among these is no longer than any collision-free path.
//   upper bound: each piece's circumscribed polygon (tangent chains) of the piece grown by the
//                clearance; the shortest path among these keeps that clearance from every
//                true piece, so it is collision-free (obstacles are closed) and its length is
//                an upper bound. It is the path returned.
// Arcs start coarse; the pieces the two paths bend at are refined until
// upper - lower <= tolerance * lower. Overlapping and touching pieces (and the outside of the
// bounds) are merged with Boost.Geometry, so a path cannot slip along an edge that two
// obstacles share. Each bound is a shortest path in a visibility graph (visibility_search.hpp).
//
// What the bounds bracket: the optimal cost among paths that keep the clearance (default 1e-9
// of the bounds' larger side) from the obstacles. That differs from the infimum over all
// collision-free paths only by the clearance per bend, or when a passage is narrower than twice
// the clearance (then the status is `unresolved`: the lower bound is finite, no upper path).
#include <cstddef>
#include <limits>
#include <string_view>

#include "replan/environments/sensed_view.hpp"
#include "replan/environments/world.hpp"
#include "replan/oracle/obstacle_set.hpp"
#include "replan/oracle/visibility_search.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

struct OracleOptions {
  double tolerance = 1e-4;   // target relative gap: upper - lower <= tolerance * lower
  double clearance = 1e-9;   // of the upper-bound path, relative to the bounds' larger side
  int max_refinements = 16;  // refinement rounds before giving up on the tolerance
  // Reuse the previous query's piece polygons and the obstacle unions of earlier rounds and
  // queries (oracle::ObstacleSetBuilder); the result is the same, bit for bit, either way.
  // False: everything from scratch (the reference the tests compare against).
  bool incremental = true;
};

enum class OracleStatus {
  solved,         // gap within the tolerance; `path` is the upper-bound path
  gap_not_met,    // a path was found, but the gap stayed above the tolerance
  unresolved,     // a lower bound exists but no path with the clearance (a passage too narrow)
  unreachable,    // no collision-free path exists (even among the inscribed polygons)
  invalid_start,  // the start is out of bounds or in an obstacle (obstacles are closed)
  invalid_goal,   // the goal is out of bounds or in an obstacle
};

constexpr std::string_view to_string(OracleStatus s) {
  switch (s) {
    case OracleStatus::solved:
      return "solved";
    case OracleStatus::gap_not_met:
      return "gap_not_met";
    case OracleStatus::unresolved:
      return "unresolved";
    case OracleStatus::unreachable:
      return "unreachable";
    case OracleStatus::invalid_start:
      return "invalid_start";
    case OracleStatus::invalid_goal:
      return "invalid_goal";
  }
  return "unknown";
}

struct OracleResult {
  OracleStatus status = OracleStatus::unreachable;
  double lower = std::numeric_limits<double>::infinity();  // lower bound on the optimal cost
  double upper = std::numeric_limits<double>::infinity();  // length of `path`
  Path<2> path;              // start ... goal, collision-free in the view; empty when none
  int refinements = 0;       // refinement rounds used
  std::size_t vertices = 0;  // visibility-graph vertices of the last upper-bound search

  bool reachable() const { return !path.empty(); }
  // (upper - lower) / lower; 0 when start = goal; +inf when either bound is missing.
  double relative_gap() const;
};

// Keeps its buffers and the obstacle unions between calls: use one per thread for many
// queries, the queries of one run in order (each view then mostly extends the previous one).
class Oracle {
 public:
  explicit Oracle(const OracleOptions& options = {});
  const OracleOptions& options() const { return options_; }
  OracleResult solve(const SensedView& view, const Vec2& start, const Vec2& goal);

 private:
  OracleOptions options_;
  std::vector<SensedView::Piece> pieces_;
  std::vector<double> step_;
  std::vector<oracle::Polygon> inner_, outer_;
  oracle::ObstacleSet lower_set_, upper_set_;
  oracle::ObstacleSetBuilder unions_;
  // The previous query's pieces and their first-round polygons (the clearance they were
  // grown by): the next query's view repeats most pieces, in the same order.
  std::vector<SensedView::Piece> first_pieces_;
  std::vector<oracle::Polygon> first_inner_, first_outer_;
  double first_clearance_ = 0.0;
  oracle::VisibilitySearch search_;
};

// The optimal cost of one query: from `start` to `goal` in `view` (inside view.bounds()).
OracleResult optimal_query_cost(const SensedView& view, const Vec2& start, const Vec2& goal,
                                const OracleOptions& options = {});

// Every obstacle of `world` known whole, at its position at time 0.
SensedView full_knowledge_view(const World& world);

// The full-knowledge optimum of a world: world.start to world.goal among all its rectangles
// at time 0 (the yardstick of competitive ratios; no arcs, so the gap is the clearance's).
OracleResult optimal_world_cost(const World& world, const OracleOptions& options = {});

}  // namespace replan
