#pragma once
// What every planner shares: the problem it is given, the checker concept it plans against
// and the result it returns.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string_view>
#include <vector>

#include "replan/spaces/euclidean_space.hpp"

namespace replan {

// A motion validator for states of dimension D: the only thing a planner may ask of the
// world. Implementations: SensedView (2D research worlds), the arm's checker (7D).
template <class C, int D>
concept MotionValidator = requires(const C& c, const Vec<D>& a, const Vec<D>& b) {
  { c.state_valid(a) } -> std::convertible_to<bool>;
  { c.motion_valid(a, b) } -> std::convertible_to<bool>;
};

// What EIT* asks beyond MotionValidator, with defaults for checkers that do not offer it:
// - motion_valid_at(a, b, k): the motion checked only at k evenly spaced interior points
//   (a sparse check: false means the motion certainly collides; true proves nothing);
//   default: state_valid at a + (b - a) * i / (k + 1), i = 1..k.
// - motion_effort(a, b): how many state checks a full motion check costs; default: length
//   divided by `resolution` (an exact 2D check costs about one state check per cell crossed).
// A discretised checker (the arm's) offers both at its own resolution.
template <int D, MotionValidator<D> Checker>
bool sparse_motion_valid(const Checker& c, const Vec<D>& a, const Vec<D>& b, int k) {
  if constexpr (requires {
                  { c.motion_valid_at(a, b, k) } -> std::convertible_to<bool>;
                }) {
    return c.motion_valid_at(a, b, k);
  } else {
    const double step = 1.0 / (k + 1);
    for (int i = 1; i <= k; ++i)
      if (!c.state_valid(lerp(a, b, step * i))) return false;
    return true;
  }
}

template <int D, MotionValidator<D> Checker>
double motion_effort(const Checker& c, const Vec<D>& a, const Vec<D>& b, double resolution) {
  if constexpr (requires {
                  { c.motion_effort(a, b) } -> std::convertible_to<double>;
                }) {
    return c.motion_effort(a, b);
  } else {
    return std::ceil(distance(a, b) / resolution);
  }
}

template <int D>
struct Problem {
  EuclideanSpace<D> space;
  Vec<D> start;
  Vec<D> goal;
};

template <int D>
using Path = std::vector<Vec<D>>;

template <int D>
double path_length(const Path<D>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += distance(path[i - 1], path[i]);
  return s;
}

enum class PlanStatus {
  solved,         // path holds a valid path from start to goal
  timeout,        // the deadline passed first
  iteration_cap,  // the iteration limit was reached first
  invalid_start,  // the start state is in collision or out of bounds
  invalid_goal,   // the goal state is in collision or out of bounds
  unreachable,    // no collision-free path exists (decided exactly, e.g. by the oracle)
  invalid_path,   // the planner returned a path that fails replan's exact check (OMPL bridge)
};

constexpr std::string_view to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::timeout:
      return "timeout";
    case PlanStatus::iteration_cap:
      return "iteration_cap";
    case PlanStatus::invalid_start:
      return "invalid_start";
    case PlanStatus::invalid_goal:
      return "invalid_goal";
    case PlanStatus::unreachable:
      return "unreachable";
    case PlanStatus::invalid_path:
      return "invalid_path";
  }
  return "unknown";
}

// One improvement of an anytime planner's solution: when (seconds since solve() began) and
// what it cost. The sequence draws the planner's convergence curve.
struct Improvement {
  double time;
  double cost;
};

template <int D>
struct PlanResult {
  PlanStatus status = PlanStatus::timeout;
  std::vector<Improvement> improvements;  // every better solution, in order (anytime planners)
  Path<D> path;                           // start ... goal when solved
  double cost = 0.0;                      // path length of `path`
  std::uint64_t iterations = 0;           // samples drawn
  // Wall time the planner spent that the budget does not count (RRT^X's change detection,
  // by default); the simulator subtracts it from the query's planning time.
  double uncounted_seconds = 0.0;
  // Wall time of the planner's set-up inside solve() (counted in the planning time; the OMPL
  // bridge's SpaceInformation, ProblemDefinition, planner construction and setup()); 0 for
  // replan's own planners, whose set-up is not separated.
  double setup_seconds = 0.0;
  bool solved() const { return status == PlanStatus::solved; }
};

}  // namespace replan
