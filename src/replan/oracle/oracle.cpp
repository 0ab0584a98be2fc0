#include "replan/oracle/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "replan/core/error.hpp"

namespace replan {

namespace {

// First arc resolution: 0.35 rad keeps the polygons within 1.6% of the radius; the pieces the
// paths bend at are then refined as far as the tolerance needs.
constexpr double kInitialStep = 0.35;
// Finest arc step: the polygons are then within 5e-7 r of the circle, far below any useful
// tolerance, and a quarter arc has 785 vertices (the graph search is quadratic in them).
constexpr double kMinStep = 2e-3;
// Refinement stops when the gap has not shrunk for this many rounds.
constexpr int kStallRounds = 3;

// Bitwise: polygons computed from equal bits are equal bits.
bool same_piece(const SensedView::Piece& a, const SensedView::Piece& b) {
  return a.whole == b.whole && std::memcmp(&a.rect, &b.rect, sizeof a.rect) == 0 &&
         std::memcmp(&a.disc, &b.disc, sizeof a.disc) == 0;
}

bool valid_path(const SensedView& view, const Path<2>& path) {
  for (const Vec2& p : path)
    if (!view.state_valid(p)) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!view.motion_valid(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace

double OracleResult::relative_gap() const {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return std::numeric_limits<double>::infinity();
  if (lower <= 0.0) return upper <= 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return (upper - lower) / lower;
}

Oracle::Oracle(const OracleOptions& options) : options_(options) {
  if (!(options.tolerance > 0.0) || !(options.clearance > 0.0) || options.clearance >= 1e-3 ||
      options.max_refinements < 0)
    throw Error(
        "oracle: tolerance and clearance must be positive (clearance < 1e-3) and "
        "max_refinements non-negative");
}

OracleResult Oracle::solve(const SensedView& view, const Vec2& start, const Vec2& goal) {
  OracleResult result;
  if (!view.state_valid(start)) {
    result.status = OracleStatus::invalid_start;
    return result;
  }
  if (!view.state_valid(goal)) {
    result.status = OracleStatus::invalid_goal;
    return result;
  }
  const Box2& bounds = view.bounds();
  const double extent = std::max(bounds.hi[0] - bounds.lo[0], bounds.hi[1] - bounds.lo[1]);
  const double clearance = options_.clearance * extent;

  const std::size_t n = view.piece_count();
  pieces_.resize(n);
  step_.assign(n, kInitialStep);
  inner_.resize(n);
  outer_.resize(n);
  std::vector<char> stale(n, 1);
  for (std::size_t i = 0; i < n; ++i) pieces_[i] = view.piece(i);

  auto build_set = [&](const std::vector<oracle::Polygon>& polygons, const Box2& b,
                       oracle::ObstacleSet& out) {
    if (options_.incremental)
      unions_.build(polygons, b, out);
    else
      oracle::build_obstacle_set(polygons, b, out);
  };
  Path<2> lower_path;
  double best_gap = std::numeric_limits<double>::infinity();
  int stalled = 0;
  // The pieces the previous query had at the same index keep its first-round polygons.
  std::vector<char> reused(n, 0);
  if (options_.incremental) {
    const std::size_t known = first_clearance_ == clearance ? std::min(n, first_pieces_.size()) : 0;
    for (std::size_t i = 0; i < known; ++i) {
      if (!same_piece(pieces_[i], first_pieces_[i])) continue;
      inner_[i] = first_inner_[i];
      outer_[i] = first_outer_[i];
      stale[i] = 0;
      reused[i] = 1;
    }
  }
  for (int round = 0;; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!stale[i]) continue;
      oracle::inner_polygon(pieces_[i], step_[i], inner_[i]);
      oracle::outer_polygon(pieces_[i], step_[i], clearance, outer_[i]);
      stale[i] = 0;
    }
    if (round == 0 && options_.incremental) {
      first_pieces_.resize(n);
      first_inner_.resize(n);
      first_outer_.resize(n);
      first_clearance_ = clearance;
      for (std::size_t i = 0; i < n; ++i) {
        if (reused[i]) continue;
        first_pieces_[i] = pieces_[i];
        first_inner_[i] = inner_[i];
        first_outer_[i] = outer_[i];
      }
    }
    result.refinements = round;
    build_set(inner_, bounds, lower_set_);
    double lower = 0.0;
    if (!search_.solve(lower_set_, bounds, start, goal, nullptr, lower_path, lower)) {
      // Even the smaller obstacles block every path: the true ones do too.
      result.status = OracleStatus::unreachable;
      result.lower = std::numeric_limits<double>::infinity();
      result.upper = std::numeric_limits<double>::infinity();
      result.path.clear();
      return result;
    }
    // Rounds only refine, so every round's lower bound is valid; keep the best.
    result.lower = round == 0 ? lower : std::max(result.lower, lower);

    build_set(outer_, bounds, upper_set_);
    Path<2> upper_path;
    double upper = 0.0;
    if (search_.solve(upper_set_, bounds, start, goal, &view, upper_path, upper) &&
        valid_path(view, upper_path) && upper < result.upper) {
      result.upper = upper;
      result.path = upper_path;
    }
    result.vertices = search_.stats().vertices;
    if (result.reachable() && result.upper - result.lower <= options_.tolerance * result.lower) {
      result.status = OracleStatus::solved;
      return result;
    }
    if (round >= options_.max_refinements) break;
    if (result.relative_gap() < best_gap) {
      best_gap = result.relative_gap();
      stalled = 0;
    } else if (++stalled >= kStallRounds) {
      break;
    }

    // Refine the arcs of the pieces either path bends at (a bend lies on the piece's polygon).
    std::vector<char> touched(n, 0);
    std::size_t m = 0;
    for (const Path<2>* path : {&lower_path, &upper_path}) {
      for (std::size_t k = 1; k + 1 < path->size(); ++k) {
        const Vec2& v = (*path)[k];
        for (std::size_t i = 0; i < n; ++i) {
          const auto& p = pieces_[i];
          if (p.whole || touched[i]) continue;
          const double r = p.disc.radius;
          const double reach =
              r * (1.0 / std::cos(0.5 * std::min(step_[i], 1.5)) - 1.0) + 2.0 * clearance + 1e-12 * extent;
          const Box2 box = intersection(p.rect, p.disc.bounds());
          if (v[0] >= box.lo[0] - reach && v[0] <= box.hi[0] + reach && v[1] >= box.lo[1] - reach &&
              v[1] <= box.hi[1] + reach) {
            touched[i] = 1;
            ++m;
          }
        }
      }
    }
    // Each bend at an arc costs about r step^2 / 2 of gap between the two bounds; aim for a
    // quarter of the tolerance in total.
    const double length = std::max(result.lower, 1e-12 * extent);
    bool refined = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!touched[i] || step_[i] <= kMinStep) continue;
      const double r = pieces_[i].disc.radius;
      const double wanted = std::sqrt(0.5 * options_.tolerance * length / (double(m) * r));
      step_[i] = std::max(kMinStep, std::min(0.5 * step_[i], wanted));
      stale[i] = 1;
      refined = true;
    }
    if (!refined) break;  // nothing left to refine: the gap comes from elsewhere
  }
  result.status = result.reachable() ? OracleStatus::gap_not_met : OracleStatus::unresolved;
  return result;
}

OracleResult optimal_query_cost(const SensedView& view, const Vec2& start, const Vec2& goal,
                                const OracleOptions& options) {
  Oracle oracle(options);
  return oracle.solve(view, start, goal);
}

SensedView full_knowledge_view(const World& world) {
  SensedView view(world.bounds);
  for (const auto& o : world.obstacles) {
    const Box2 box = o.at(0.0);
    // A disc a little larger than the box's circumcircle covers it: the piece is the whole box.
    view.add(box, {box.center(), 0.5 * norm(box.size()) * (1.0 + 1e-9)});
  }
  return view;
}

OracleResult optimal_world_cost(const World& world, const OracleOptions& options) {
  return optimal_query_cost(full_knowledge_view(world), world.start, world.goal, options);
}

}  // namespace replan
