#pragma once
// The planners on the arm: the same templates as in 2D (RrtConnect, RrtStar, EitStar, Aorrtc)
// instantiated for the robot's 7-D configuration space and the SIMD ArmChecker. Names and
// parameters are those of the 2D catalog; only the defaults are the arm's (documented in the
// docs/arm-planning.md). The query-level call is virtual, the planners' inner loops are not.
#include <memory>
#include <string>
#include <vector>

#include "replan/collision/arm_checker.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/planner_spec.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

inline constexpr int kArmDof = 7;
using ArmChecker7 = ArmChecker<kArmDof>;

// The arm's default checker for planning: certified motions (ArmCheckerParams::certified:
// every configuration on a motion is covered by a bound on how far each sphere moves), at
// most 8 mm of sphere motion between check points, each sphere inflated by half its own step,
// down to 0.5 mm at a motion's ends (docs/arm-collision-checking.md).
inline ArmCheckerParams arm_planning_checker_params() {
  ArmCheckerParams p;
  p.certified = true;
  p.max_displacement = 0.008;
  p.min_end_inflation = 0.0005;
  p.resolution = 32.0;  // EIT*'s sparse checks and the discrete mode
  p.padding = 0.0;
  p.motion_padding = 0.0;
  return p;
}

class ArmPlanner {
 public:
  virtual ~ArmPlanner() = default;
  // Before the first query of a run; the arm's planners keep nothing between queries.
  virtual void begin_run() {}
  virtual PlanResult<kArmDof> solve(const Problem<kArmDof>& problem, const ArmChecker7& checker,
                                    const Deadline& deadline, Rng& rng) = 0;
};

// rrt-connect, rrt-connect-smoothed, rrt-star, eit-star, aorrtc with the arm's defaults.
const std::vector<PlannerSpec>& arm_planner_catalog();
// Throws replan::Error listing the arm planners when `name` is not one.
const PlannerSpec& find_arm_planner(const std::string& name);
// Defaults overridden by `overrides` (checked as resolve_params does).
std::unique_ptr<ArmPlanner> make_arm_planner(const std::string& name, const ParamValues& overrides);

// The problem of planning from start to goal within the robot's joint limits.
Problem<kArmDof> arm_problem(const ArmChecker7& checker, const std::vector<double>& start,
                             const std::vector<double>& goal);

}  // namespace replan
