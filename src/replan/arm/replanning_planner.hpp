#pragma once
// The plan stage of the replanning loop (arm/replanning.hpp): each cycle, the motion the arm
// follows from q(t_{k+1}) on. A plan to the goal with the arm planner on the map, or, when the
// arm is already inside the padded map, an evasion (replanning_evasion.hpp); nothing when the
// arm is at the goal by then. No motion found means holding still. Evasion lives here because
// it replaces the plan and draws from the same random stream, which keeps runs repeatable.
#include <cstdint>
#include <memory>
#include <vector>

#include "replan/arm/arm_planners.hpp"
#include "replan/arm/replanning.hpp"
#include "replan/arm/replanning_evasion.hpp"
#include "replan/arm/replanning_executor.hpp"
#include "replan/core/deadline.hpp"

namespace replan {

// With planning_iterations > 0 a plan stops after its iterations, but still after at most this
// much wall time, so that a query the iterations cannot finish never stalls a run.
inline constexpr double kIterationModeTimeCap = 1.0;  // s

struct ArmPlanOutcome {
  bool planned = false;  // false: the arm is at the goal by t_{k+1}
  PlanStatus status = PlanStatus::solved;
  bool evaded = false;
  bool new_motion = false;  // a path or an evasion to follow (else the arm holds still)
  double cost = 0.0;        // of the plan
  double seconds = 0.0;     // wall time of the plan or evasion
};

template <int D>
class ArmPlanStage {
 public:
  // Throws replan::Error for an unknown planner or bad planner parameters.
  ArmPlanStage(const ArmReplanningParams& params, const std::vector<double>& vmax, std::uint64_t seed)
      : vmax_(vmax),
        evade_(params.evade),
        budget_(params.planning_iterations > 0 ? kIterationModeTimeCap : params.planning_budget),
        evasion_(vmax, params.control_period, static_cast<std::size_t>(params.evade_samples)),
        rng_(seed) {
    ParamValues overrides = params.planner_params;
    if (params.planning_iterations > 0) overrides["max_iterations"] = params.planning_iterations;
    planner_ = make_arm_planner<D>(params.planner, overrides);
  }

  // The motion from q at time t (q(t_{k+1}), t_{k+1}) into `out`: a timed path, or holding at q.
  ArmPlanOutcome plan(ArmMap<D>& map, const std::vector<double>& q, double t, const std::vector<double>& goal,
                      TimedPath& out) {
    ArmPlanOutcome o;
    hold_at(t, q, out);
    if (same_config(q, goal)) return o;
    o.planned = true;
    const Stopwatch watch;
    ArmChecker<D>& checker = map.checker();
    map.use_level(0);
    for (int j = 0; j < D; ++j) from_[j] = q[static_cast<std::size_t>(j)];
    if (evade_ && !checker.state_valid(from_)) {
      o.status = PlanStatus::invalid_start;
      const typename ArmEvasion<D>::Result e = evasion_.find(map, from_, rng_);
      if (e.found) {
        o.evaded = true;
        time_path(std::array<Vec<D>, 2>{from_, e.target}, t, vmax_, out);
      }
    } else {
      const Problem<D> problem = arm_problem(checker, q, goal);
      const PlanResult<D> res = planner_->solve(problem, checker, Deadline::in(budget_), rng_);
      o.status = res.status;
      if (res.solved()) {
        o.cost = res.cost;
        time_path(res.path, t, vmax_, out);
      }
    }
    o.seconds = watch.seconds();
    o.new_motion = out.size() > 1;
    return o;
  }

 private:
  std::vector<double> vmax_;
  bool evade_;
  double budget_;  // s of wall time per plan
  std::unique_ptr<ArmPlanner<D>> planner_;
  ArmEvasion<D> evasion_;
  Rng rng_;
  Vec<D> from_{};
};

}  // namespace replan
