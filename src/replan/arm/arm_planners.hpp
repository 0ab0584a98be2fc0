#pragma once
// The planners on the arm: the same templates as in 2D (RrtConnect, RrtStar, EitStar, Aorrtc)
// instantiated for the robot's D-joint configuration space and the SIMD ArmChecker<D>, for
// every D of REPLAN_ARM_DIMS (collision/arm_dims.hpp). Names and parameters are those of the
// 2D catalog; only the defaults are the arm's (docs/arm-planning.md). The query-level call is
// virtual, the planners' inner loops are not.
#include <memory>
#include <string>
#include <vector>

#include "replan/collision/arm_checker.hpp"
#include "replan/collision/arm_dims.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/planner_spec.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

// The arm's default checker for planning: certified motions (ArmCheckerParams::certified:
// every configuration on a motion is covered by a bound on how far each sphere moves), by
// adaptive subdivision from coarse intervals of at most 20 cm of sphere motion down to 0.5 mm
// of inflation (docs/arm-collision-checking.md).
inline ArmCheckerParams arm_planning_checker_params() {
  ArmCheckerParams p;
  p.certified = true;
  p.adaptive = true;
  p.coarse_displacement = 0.2;
  p.max_intervals = 4096;
  p.max_displacement = 0.008;
  p.min_end_inflation = 0.0005;
  p.resolution = 32.0;  // EIT*'s sparse checks and the discrete mode
  p.padding = 0.0;
  p.motion_padding = 0.0;
  return p;
}

template <int D>
class ArmPlanner {
 public:
  virtual ~ArmPlanner() = default;
  // Before the first query of a run; the arm's planners keep nothing between queries.
  virtual void begin_run() {}
  virtual PlanResult<D> solve(const Problem<D>& problem, const ArmChecker<D>& checker,
                              const Deadline& deadline, Rng& rng) = 0;
};

// rrt-connect, rrt-connect-smoothed, rrt-star, eit-star, aorrtc with the arm's defaults.
const std::vector<PlannerSpec>& arm_planner_catalog();
// Throws replan::Error listing the arm planners when `name` is not one.
const PlannerSpec& find_arm_planner(const std::string& name);
// Defaults overridden by `overrides` (checked as resolve_params does). Instantiated in
// arm_planners.cpp for each D of REPLAN_ARM_DIMS.
template <int D>
std::unique_ptr<ArmPlanner<D>> make_arm_planner(const std::string& name, const ParamValues& overrides);
// Checks the name and parameters without a dimension (what a configuration file is checked with).
void check_arm_planner(const std::string& name, const ParamValues& overrides);

// The problem of planning from start to goal (D values each) within the robot's joint limits.
template <int D>
Problem<D> arm_problem(const ArmChecker<D>& checker, const std::vector<double>& start,
                       const std::vector<double>& goal) {
  if (start.size() != D || goal.size() != D)
    throw Error("arm problem: start and goal need " + std::to_string(D) +
                " joint values, one per joint of robot "
                "with " +
                std::to_string(D) + " joints (got " + std::to_string(start.size()) + " and " +
                std::to_string(goal.size()) + ")");
  Box<D> bounds;
  Vec<D> s, g;
  for (int j = 0; j < D; ++j) {
    const auto k = static_cast<std::size_t>(j);
    bounds.lo[j] = checker.robot().lower[k];
    bounds.hi[j] = checker.robot().upper[k];
    s[j] = start[k];
    g[j] = goal[k];
  }
  return {EuclideanSpace<D>(bounds), s, g};
}

}  // namespace replan
