#pragma once
// The checks every planner makes before it searches, and how it reports a solution.
#include "replan/core/deadline.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

// False (with the status set) when start or goal is out of bounds or in collision.
template <int D, MotionValidator<D> Checker>
bool endpoints_valid(const Problem<D>& problem, const Checker& checker, PlanResult<D>& result) {
  if (!problem.space.contains(problem.start) || !checker.state_valid(problem.start)) {
    result.status = PlanStatus::invalid_start;
    return false;
  }
  if (!problem.space.contains(problem.goal) || !checker.state_valid(problem.goal)) {
    result.status = PlanStatus::invalid_goal;
    return false;
  }
  return true;
}

// The answers that need no search: true when `result` is final, either because start or goal
// is invalid (status set) or because the straight start-goal motion is free (the optimum:
// path and improvement recorded).
template <int D, MotionValidator<D> Checker>
bool answered_without_search(const Problem<D>& problem, const Checker& checker, PlanResult<D>& result,
                             const Stopwatch& clock);

// Records the path of a new best solution. A tree's bookkept cost can fall by a rounding
// error while the path's length does not: only a strictly shorter path is an improvement.
template <int D>
void record_improvement(PlanResult<D>& result, const Stopwatch& clock) {
  result.status = PlanStatus::solved;
  result.cost = path_length(result.path);
  if (result.improvements.empty() || result.cost < result.improvements.back().cost)
    result.improvements.push_back({clock.seconds(), result.cost});
}

template <int D, MotionValidator<D> Checker>
bool answered_without_search(const Problem<D>& problem, const Checker& checker, PlanResult<D>& result,
                             const Stopwatch& clock) {
  if (!endpoints_valid(problem, checker, result)) return true;
  if (!checker.motion_valid(problem.start, problem.goal)) return false;
  result.path = {problem.start, problem.goal};
  record_improvement(result, clock);
  return true;
}

}  // namespace replan
