// Deadlines as a property of every planner of the 2D catalog (replan's and, when built, the
// OMPL bridge's): on a problem without a solution (the goal walled in, so nothing ends a
// search early), at budgets of 0.1, 1 and 10 ms, with all parameters at their defaults and
// with each parameter alone at the minimum and at the maximum of its range, every query
// returns within a bound of its deadline:
// - replan's planners: 0.2 ms. Every loop of theirs polls the deadline (termination.hpp) at
//   most a few microseconds of work apart; the bound leaves room for the last step, the
//   return and the measurement.
// - OMPL's: kOmplBound, a measured figure for code replan does not control (see there).
// The oracle is not a real-time planner: it ignores the budget by design and is left out.
//
// The overrun is measured by overrun_probe.hpp: the smaller of the wall time from deadline to
// return and a bound on the CPU time spent after the deadline, so that preemption by other
// processes on a loaded machine does not count; a case over its bound is measured again, up to
// 3 times with a punctual watcher (12 in all), and the best kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "overrun_probe.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/sensed_view.hpp"
#include "unsolvable_problem.hpp"

namespace replan {
namespace {

using testing_overrun::best_overrun;
using testing_overrun::Overrun;
using testing_support::unsolvable;
using testing_support::Unsolvable;

constexpr double kReplanBound = 0.2e-3 * testing_overrun::kInstrumentationSlowdown;
// OMPL 1.5.2's planners check their termination condition once per iteration or batch, and
// some steps of theirs cannot be interrupted: BIT*/ABIT*/AIT* sample and connect a batch (the
// bridge bounds samples_per_batch to 1000, ompl_entries.cpp), the RRT* family rewires over up
// to every vertex (rewire_factor up to 1e6), and the bridge's per-query set-up (space,
// problem, planner, setup(): 0.1-0.3 ms) counts against the budget; its teardown does not
// (uncounted, as in the simulator). Measured on this problem, best of 5 per case: at most
// 0.5 ms (ABIT* and AIT* at rewire_factor 1e-6); single queries reach 3 ms (a BIT* batch of
// 1000 samples on Wall Gap). The bound covers the single queries.
constexpr double kOmplBound = 5e-3;
constexpr double kBudgets[] = {1e-4, 1e-3, 1e-2};

bool is_ompl(const std::string& name) { return name.rfind("ompl:", 0) == 0; }

struct Case {
  std::string planner;
  std::string param;  // empty: every parameter at its default
  double value = 0.0;
  std::string label() const {
    if (param.empty()) return planner + " (defaults)";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", value);
    return planner + " " + param + "=" + buf;
  }
};

std::vector<Case> cases_of(const PlannerSpec& spec) {
  std::vector<Case> cases{{spec.name, "", 0.0}};
  for (const ParamSpec& p : spec.params)
    for (const double v : {p.min_value, p.max_value})
      if (v != p.default_value) cases.push_back({spec.name, p.name, v});
  return cases;
}

// The parameter of the case; the OMPL bridge's discrete_resolution only acts with OMPL's own
// motion validator, so it comes with exact_motion_check = 0.
ParamValues overrides_of(const Case& c) {
  ParamValues v;
  if (c.param.empty()) return v;
  v[c.param] = c.value;
  if (c.param == "discrete_resolution") v["exact_motion_check"] = 0;
  return v;
}

struct Worst {
  Overrun overrun;
  std::string where;
};

// Every case of every planner `select`ed, every budget: the overruns stay below `bound`.
template <class Select>
void expect_overruns_below(double bound, Select&& select) {
  const Unsolvable& u = unsolvable();
  std::map<std::string, Worst> worst;
  int measured = 0;
  for (const PlannerSpec& spec : planner_catalog()) {
    if (spec.name == "oracle" || !select(spec.name)) continue;
    for (const Case& c : cases_of(spec)) {
      auto planner = make_planner(c.planner, overrides_of(c));
      for (const double budget : kBudgets) {
        PlanStatus status = PlanStatus::timeout;
        const Overrun o = best_overrun(budget, bound, [&](const Deadline& deadline) {
          planner->begin_run();  // RRT^X: a fresh graph every time
          Rng rng(17);
          const PlanResult<2> r = planner->solve(u.problem, u.view, deadline, rng);
          status = r.status;
          return r.uncounted_seconds;
        });
        ++measured;
        const std::string where = c.label() + " at " + std::to_string(budget * 1e3) + " ms";
        EXPECT_LT(o.best(), bound) << where << ": overran by " << o.best() * 1e3 << " ms (wall "
                                   << o.wall * 1e3 << " ms, cpu bound " << o.cpu * 1e3 << " ms)";
        EXPECT_NE(status, PlanStatus::solved) << where << ": a path into the walled-in goal";
        Worst& w = worst[spec.name];
        if (o.best() > w.overrun.best()) w = {o, where};
      }
    }
  }
  EXPECT_GT(measured, 0);
  for (const auto& [name, w] : worst)
    std::printf("  %-22s worst overrun %7.3f ms (wall %7.3f, cpu bound %7.3f): %s\n", name.c_str(),
                w.overrun.best() * 1e3, w.overrun.wall * 1e3, w.overrun.cpu * 1e3, w.where.c_str());
}

TEST(Deadlines, ReplanPlannersReturnWithinATenthOfAMillisecondOrTwo) {
  expect_overruns_below(kReplanBound, [](const std::string& name) { return !is_ompl(name); });
}

TEST(Deadlines, OmplPlannersReturnWithinTheirMeasuredBound) {
  bool any = false;
  for (const PlannerSpec& spec : planner_catalog()) any = any || is_ompl(spec.name);
  if (!any) GTEST_SKIP() << "built without OMPL";
  expect_overruns_below(kOmplBound, [](const std::string& name) { return is_ompl(name); });
}

// The iteration-based side of the property: a deadline that has passed already stops every
// replan planner before its first sample, at its defaults and at every parameter extreme
// (the first poll comes before any sampling, batch or search).
TEST(Deadlines, APassedDeadlineStopsEveryPlannerBeforeItsFirstSample) {
  const Unsolvable& u = unsolvable();
  for (const PlannerSpec& spec : planner_catalog()) {
    if (spec.name == "oracle" || is_ompl(spec.name)) continue;
    for (const Case& c : cases_of(spec)) {
      auto planner = make_planner(c.planner, overrides_of(c));
      planner->begin_run();
      Rng rng(5);
      const PlanResult<2> r = planner->solve(u.problem, u.view, Deadline::in(0.0), rng);
      EXPECT_EQ(r.iterations, 0u) << c.label();
      EXPECT_EQ(r.status, PlanStatus::timeout) << c.label();
    }
  }
}

}  // namespace
}  // namespace replan
