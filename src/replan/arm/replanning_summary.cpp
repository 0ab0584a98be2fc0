// summarize (arm/replanning.hpp): the statistics of one arm run from its raw records.
#include <algorithm>
#include <cmath>

#include "replan/arm/replanning.hpp"
#include "replan/core/statistics.hpp"

namespace replan {

namespace {

double quantile_or_zero(const std::vector<double>& v, double p) { return v.empty() ? 0.0 : quantile(v, p); }

}  // namespace

ArmRunSummary summarize(const ArmRunRecord& run) {
  ArmRunSummary s;
  s.cycles = run.cycle_log.size();
  s.reached_goal = !run.cycle_log.empty() && run.cycle_log.back().reached;
  // The executed motion ends where the arm arrived.
  s.time_to_goal = s.reached_goal && !run.executed.empty() ? run.executed.back().t : run.duration;
  std::vector<double> plan_times, cycle_times, capt_times, filter_times, point_counts;
  for (std::size_t k = 0; k < run.cycle_log.size(); ++k) {
    const ArmCycle& c = run.cycle_log[k];
    // The first period is spent making the first plan: holding then is not stopping.
    if (c.holding && k > 0) s.stopped_time += run.control_period;
    if (c.evaded) ++s.evasions;
    if (c.planned) {
      if (!c.evaded && !c.new_motion) ++s.failed_plans;
      plan_times.push_back(c.plan_seconds);
    }
    if (c.cycle_seconds > run.control_period) ++s.overruns;
    cycle_times.push_back(c.cycle_seconds);
    capt_times.push_back(c.capt_seconds);
    filter_times.push_back(c.filter_seconds);
    point_counts.push_back(static_cast<double>(c.points));
  }
  for (std::size_t i = 1; i < run.executed.size(); ++i) {
    const std::vector<double>&a = run.executed[i - 1].q, &b = run.executed[i].q;
    // Fused explicitly: the same rounding whether or not the compiler contracts (it did for
    // -march=native builds), so the length does not depend on the build flags.
    double d2 = 0.0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double d = b[j] - a[j];
      d2 = std::fma(d, d, d2);
    }
    s.path_length += std::sqrt(d2);
  }
  s.planning_p50 = quantile_or_zero(plan_times, 0.5);
  s.planning_p99 = quantile_or_zero(plan_times, 0.99);
  s.cycle_p50 = quantile_or_zero(cycle_times, 0.5);
  s.cycle_p99 = quantile_or_zero(cycle_times, 0.99);
  s.cycle_max = cycle_times.empty() ? 0.0 : *std::max_element(cycle_times.begin(), cycle_times.end());
  s.capt_p50 = quantile_or_zero(capt_times, 0.5);
  s.filter_p50 = quantile_or_zero(filter_times, 0.5);
  s.points_p50 = quantile_or_zero(point_counts, 0.5);
  return s;
}

}  // namespace replan
