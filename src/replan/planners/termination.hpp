#pragma once
// When a planner stops: the deadline, an iteration cap and a target cost, in one object every
// planner polls. The deadline costs a clock read (~20 ns through the vDSO); the cap and the
// target cost are compares. Loops whose steps are cheaper than a clock read poll the deadline
// every few steps only (expired_every), so they return within that many steps of it.
#include <cstdint>
#include <limits>

#include "replan/core/deadline.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

class Termination {
 public:
  // Why a planner's loop stops at its head: the deadline is checked before the cap.
  enum class Stop { none, deadline, iteration_cap };

  // max_iterations 0 = no cap. No target cost: only the deadline and the cap stop.
  explicit Termination(const Deadline& deadline, std::uint64_t max_iterations = 0,
                       double target_cost = -std::numeric_limits<double>::infinity())
      : deadline_(deadline), max_iterations_(max_iterations), target_cost_(target_cost) {}

  // The target cost of a problem: no path beats the straight start-goal line (up to rounding),
  // so an anytime planner that reaches it is done.
  template <int D>
  static Termination for_problem(const Problem<D>& problem, const Deadline& deadline,
                                 std::uint64_t max_iterations) {
    return Termination(deadline, max_iterations, lower_bound_cost(problem));
  }
  template <int D>
  static double lower_bound_cost(const Problem<D>& problem) {
    return distance(problem.start, problem.goal) * (1.0 + 1e-12);
  }

  bool expired() const { return deadline_.expired(); }
  // The deadline polled at every `period`-th value of a step counter only.
  bool expired_every(std::uint64_t count, std::uint64_t period) const {
    return count % period == 0 && expired();
  }
  // `iterations` done reach the cap.
  bool capped(std::uint64_t iterations) const {
    return max_iterations_ != 0 && iterations >= max_iterations_;
  }
  bool reached(double cost) const { return cost <= target_cost_; }
  // The check at the head of an iteration, `iterations` done so far.
  Stop stop(std::uint64_t iterations) const {
    if (expired()) return Stop::deadline;
    if (capped(iterations)) return Stop::iteration_cap;
    return Stop::none;
  }

  const Deadline& deadline() const { return deadline_; }
  std::uint64_t max_iterations() const { return max_iterations_; }

 private:
  Deadline deadline_;
  std::uint64_t max_iterations_;
  double target_cost_;
};

// The status of a search that stopped for `stop` without a solution.
inline PlanStatus unsolved_status(Termination::Stop stop) {
  return stop == Termination::Stop::iteration_cap ? PlanStatus::iteration_cap : PlanStatus::timeout;
}

}  // namespace replan
