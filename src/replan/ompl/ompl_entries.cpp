// The OMPL bridge's catalog entries: OMPL 1.5.2's planners as `ompl:<Name>`, planning each
// query from scratch in replan's sensed view, timed as a user of OMPL pays it (set-up + solve).
//
// Per query: SpaceInformation over RealVectorStateSpace(2) with the world's bounds, replan's
// state validity checker and exact motion validator (ompl_validity.hpp), a ProblemDefinition
// (start, goal, path length with the straight-line cost as threshold, so the anytime planners
// run to the deadline unless they reach the straight line, as replan's do), the planner with
// its parameters, setup(); then solve() until replan's deadline. The returned path is checked
// again with the view before it is accepted; one that fails is `invalid_path`.
//
// Seeds: OMPL draws every RNG's seed from one process-wide generator; before each query's
// set-up it is reseeded (ompl::RNG::setSeed) from replan's run generator, so the planner and
// its samplers get seeds that follow from replan's seed. With wall-clock budgets results still
// depend on timing; OMPL's process-wide generator makes concurrent OMPL runs (--jobs > 1)
// draw from a shared stream, so those are not repeatable.
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "replan/core/error.hpp"
#include "replan/ompl/internal/ompl_validity.hpp"
#include "replan/ompl/ompl_entries.hpp"
#include "replan/planners/planner_adapter.hpp"

namespace replan {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using MakeOmpl = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);

// Parameters replan reads itself; every other parameter is OMPL's, set by name through the
// planner's ParamSet (so its meaning and default are OMPL's).
constexpr const char* kExact = "exact_motion_check";
constexpr const char* kResolution = "discrete_resolution";

ParamSpec flag(const char* name, bool def, const char* doc) {
  return {name, def ? 1.0 : 0.0, 0, 1, ParamType::boolean, doc};
}

// Parameters whose cost OMPL cannot interrupt (it checks the termination condition between
// iterations and batches only) have ranges that keep one iteration or batch to a few
// milliseconds, so a query overruns its budget by about that at worst
// (tests/planners/deadline_property_test.cpp measures every parameter extreme).
// - samples_per_batch (BIT*, ABIT*, AIT*): a batch is sampled, checked and inserted into the
//   nearest-neighbour structure in one go, ~3 us per sample in 2D: 1e6 samples overran a 1 ms
//   budget by 16.7 s, 1e9 never returned and took 1 GB every 5 s. At most kMaxSamplesPerBatch.
// - number_sampling_attempts (RRT* family, RRTXstatic): the draws of one iteration's
//   rejection sampling, ~0.1 us each. At most kMaxSamplingAttempts.
// - discrete_resolution (with exact_motion_check = 0): one motion check tests a state every
//   resolution x the space's extent; at 1e-6 a check took ~10 ms (a million states for a motion
//   across the space). At least kMinResolution (10,000 states across the space, < 1 ms).
constexpr double kMaxSamplesPerBatch = 1000;
constexpr double kMaxSamplingAttempts = 10000;
constexpr double kMinResolution = 1e-4;
// OMPL throws for a resolution of 1 or more ("less than 1"): the query would abort.
constexpr double kMaxResolution = 0.99;

std::vector<ParamSpec> common_params() {
  return {
      {kExact, 1, 0, 1, ParamType::boolean,
       "1 = replan's exact segment test as OMPL's motion validator; 0 = OMPL's default "
       "DiscreteMotionValidator (states at discrete_resolution), which can miss obstacles: "
       "replan's check then rejects such paths (invalid_path)"},
      {kResolution, 0.01, kMinResolution, kMaxResolution, ParamType::real,
       "with exact_motion_check = 0: OMPL's state validity checking resolution, a fraction of "
       "the space's extent (OMPL's default 0.01); at least 1e-4 (OMPL cannot interrupt a motion "
       "check) and below 1 (OMPL's limit)"},
  };
}

ParamSpec range_param() {
  return {"range",
          0,
          0,
          1e9,
          ParamType::real,
          "longest edge of one extension (0 = OMPL's default: 0.2 x the space's longest extent)"};
}
ParamSpec goal_bias_param() {
  return {"goal_bias", 0.05, 0, 1, ParamType::real, "probability of sampling the goal"};
}
ParamSpec rewire_param(double def) {
  return {"rewire_factor",
          def,
          1e-6,
          1e6,
          ParamType::real,
          "scales the number (k-nearest) or radius of neighbours relative to the RGG minimum"};
}
ParamSpec k_nearest_param() { return flag("use_k_nearest", true, "1 = k nearest neighbours, 0 = a radius"); }

ParamSpec attempts_param() {
  return {"number_sampling_attempts",
          100,
          1,
          kMaxSamplingAttempts,
          ParamType::integer,
          "samples tried per iteration when rejecting samples (informed / rejection sampling); at most "
          "10000: OMPL cannot interrupt one iteration's attempts"};
}
ParamSpec batch_param() {
  return {"samples_per_batch",
          100,
          1,
          kMaxSamplesPerBatch,
          ParamType::integer,
          "samples added per batch; at most 1000: OMPL samples a whole batch without looking at the "
          "deadline (~3 ms for 1000 samples)"};
}

std::vector<ParamSpec> rrt_star_params(bool informed) {
  std::vector<ParamSpec> p{range_param(),
                           goal_bias_param(),
                           rewire_param(1.1),
                           k_nearest_param(),
                           flag("delay_collision_checking", true,
                                "check the edges of neighbours in order of cost, only until one is valid"),
                           {"prune_threshold", 0.05, 0, 1, ParamType::real,
                            "fractional cost improvement that triggers pruning the tree"},
                           attempts_param()};
  if (!informed) {
    p.push_back(flag("tree_pruning", false, "prune vertices that cannot improve the solution"));
    p.push_back(flag("informed_sampling", false, "sample only the informed set of the solution"));
    p.push_back(flag("sample_rejection", false, "reject samples that cannot improve the solution"));
    p.push_back(flag("new_state_rejection", false, "reject new states that cannot improve the solution"));
    p.push_back(flag("focus_search", false, "informed sampling and pruning together"));
  }
  return p;
}

std::vector<ParamSpec> rrtx_params() {
  return {
      range_param(),
      goal_bias_param(),
      rewire_param(1.1),
      k_nearest_param(),
      {"epsilon", 0, 0, 1e9, ParamType::real, "consistency threshold: rewire when a cost improves by more"},
      flag("update_children", true, "propagate a cost change to the children"),
      {"rejection_variant", 0, 0, 3, ParamType::integer,
       "sample rejection variant (0 = none; 1-3 as in OMPL)"},
      {"rejection_variant_alpha", 1, 0, 1e9, ParamType::real, "alpha of the rejection variant"},
      flag("informed_sampling", false, "sample only the informed set of the solution"),
      flag("sample_rejection", false, "reject samples that cannot improve the solution"),
      attempts_param()};
}

std::vector<ParamSpec> bit_star_params() {
  return {rewire_param(1.1),
          batch_param(),
          k_nearest_param(),
          flag("use_graph_pruning", true, "prune samples and vertices that cannot improve the solution"),
          {"prune_threshold_as_fractional_cost_change", 0.05, 0, 1, ParamType::real,
           "fractional cost improvement that triggers pruning"},
          flag("use_just_in_time_sampling", false, "sample only as far as the search needs"),
          flag("drop_unconnected_samples_on_prune", false, "drop unconnected samples when pruning"),
          flag("stop_on_each_solution_improvement", false, "return at each improvement"),
          flag("find_approximate_solutions", false, "track approximate solutions")};
}

std::vector<ParamSpec> abit_star_params() {
  auto p = bit_star_params();
  p.push_back({"initial_inflation_factor", 1e6, 1, 1e300, ParamType::real, "initial heuristic inflation"});
  p.push_back({"inflation_scaling_parameter", 10, 1e-12, 1e300, ParamType::real,
               "how fast the inflation decays with batches"});
  p.push_back({"truncation_scaling_parameter", 5, 1e-12, 1e300, ParamType::real,
               "how fast the truncation decays with batches"});
  return p;
}

std::vector<ParamSpec> ait_star_params() {
  return {rewire_param(1.0), batch_param(), k_nearest_param(),
          flag("use_graph_pruning", true, "prune samples and vertices that cannot improve the solution"),
          flag("find_approximate_solutions", true,
               "track approximate solutions (an approximate one counts as no solution here)")};
}

struct OmplKind {
  const char* name;  // OMPL's class name
  const char* summary;
  MakeOmpl make;
  std::vector<ParamSpec> (*params)();
};

template <class P>
ob::PlannerPtr make_ompl(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

const std::vector<OmplKind>& kinds() {
  static const std::vector<OmplKind> k{
      {"RRTConnect", "OMPL's RRT-Connect (bidirectional RRT), first solution", make_ompl<og::RRTConnect>,
       [] {
         return std::vector<ParamSpec>{range_param(), flag("intermediate_states", false,
                                                           "add the intermediate states of each extension")};
       }},
      {"RRTstar", "OMPL's RRT* (Karaman & Frazzoli 2011); anytime", make_ompl<og::RRTstar>,
       [] { return rrt_star_params(false); }},
      {"InformedRRTstar", "OMPL's Informed RRT* (Gammell et al. 2014); anytime",
       make_ompl<og::InformedRRTstar>, [] { return rrt_star_params(true); }},
      {"RRTXstatic", "OMPL's RRT^X for static worlds (Otte & Frazzoli 2016), from scratch per query; anytime",
       make_ompl<og::RRTXstatic>, rrtx_params},
      {"BITstar", "OMPL's BIT* (Gammell et al. 2015); anytime", make_ompl<og::BITstar>, bit_star_params},
      {"ABITstar", "OMPL's Advanced BIT* (Strub & Gammell 2020); anytime", make_ompl<og::ABITstar>,
       abit_star_params},
      {"AITstar", "OMPL's AIT* (Strub & Gammell 2020); anytime", make_ompl<og::AITstar>, ait_star_params},
  };
  return k;
}

std::string param_text(const ParamSpec& spec, double v) {
  char buf[64];
  if (spec.type != ParamType::real)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One OMPL planner kind with its parameter values, set up afresh for every query.
class OmplPlanner {
 public:
  OmplPlanner(const OmplKind& kind, ParamValues values) : kind_(kind), values_(std::move(values)) {
    // OMPL's console logging off: it would print per solve (and warn at every reseed).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const ParamSpec& p : kind_.params())
      ompl_params_.emplace_back(p.name, param_text(p, values_.at(p.name)));
    // Every parameter must be one OMPL's planner takes: fail here, not in the first query.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    set_params(*kind_.make(std::make_shared<ob::SpaceInformation>(space)));
  }

  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline, Rng& rng) {
    const Stopwatch watch;
    PlanResult<2> r;
    if (!view.state_valid(problem.start)) {
      r.status = PlanStatus::invalid_start;
      return r;
    }
    if (!view.state_valid(problem.goal)) {
      r.status = PlanStatus::invalid_goal;
      return r;
    }
    // Set-up, as an OMPL user pays it per query.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>((rng.next() >> 33) | 1u));
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    for (unsigned i = 0; i < 2; ++i) {
      bounds.setLow(i, problem.space.bounds().lo[i]);
      bounds.setHigh(i, problem.space.bounds().hi[i]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ompl_bridge::ViewStateValidityChecker>(si, view));
    if (values_.at(kExact) != 0.0)
      si->setMotionValidator(std::make_shared<ompl_bridge::ViewMotionValidator>(si, view));
    else
      si->setStateValidityCheckingResolution(values_.at(kResolution));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    ompl_bridge::set_state(start.get(), problem.start);
    ompl_bridge::set_state(goal.get(), problem.goal);
    pdef->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    // Nothing beats the straight line: stop there (replan's anytime planners do too).
    objective->setCostThreshold(ob::Cost(distance(problem.start, problem.goal) * (1.0 + 1e-9)));
    pdef->setOptimizationObjective(objective);
    pdef->setIntermediateSolutionCallback(
        [&r, &watch](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
          if (r.improvements.empty() || cost.value() < r.improvements.back().cost)
            r.improvements.push_back({watch.seconds(), cost.value()});
        });
    ob::PlannerPtr planner = kind_.make(si);
    set_params(*planner);
    planner->setProblemDefinition(pdef);
    planner->setup();
    r.setup_seconds = watch.seconds();

    // Besides the deadline, the condition watches the problem definition for new solutions:
    // planners that do not call the intermediate-solution callback (OMPL 1.5.2's AIT*) still
    // get their improvements timed, to within one termination check.
    std::size_t solutions_seen = 0;
    const ob::PlannerTerminationCondition ptc([&] {
      const std::size_t n = pdef->getSolutionCount();
      if (n != solutions_seen) {
        solutions_seen = n;
        const auto best = pdef->getSolutionPath();
        if (best && pdef->hasExactSolution()) {
          const double c = best->as<og::PathGeometric>()->length();
          if (r.improvements.empty() || c < r.improvements.back().cost)
            r.improvements.push_back({watch.seconds(), c});
        }
      }
      return deadline.expired();
    });
    const ob::PlannerStatus status = planner->solve(ptc);
    if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
      const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
      for (std::size_t i = 0; i < path->getStateCount(); ++i)
        r.path.push_back(ompl_bridge::to_vec(path->getState(i)));
      accept_or_reject(r, problem, view, watch.seconds());
    } else if (status == ob::PlannerStatus::INVALID_START) {
      r.status = PlanStatus::invalid_start;
    } else if (status == ob::PlannerStatus::INVALID_GOAL) {
      r.status = PlanStatus::invalid_goal;
    } else {
      r.status = PlanStatus::timeout;  // timeout, approximate solution or none
    }
    if (!r.solved()) r.improvements.clear();
    r.iterations = 0;  // OMPL reports no common iteration count
    // Tearing down OMPL's objects (freeing its trees) is neither set-up nor solve: it is timed
    // and reported as uncounted (the query's uncounted_time), not as planning time.
    const double teardown_start = watch.seconds();
    planner.reset();
    pdef.reset();
    si.reset();
    r.uncounted_seconds = watch.seconds() - teardown_start;
    return r;
  }

 private:
  void set_params(ob::Planner& planner) const {
    for (const auto& [name, text] : ompl_params_)
      if (!planner.params().setParam(name, text))
        throw Error("planner 'ompl:" + std::string(kind_.name) + "': OMPL rejected parameter '" + name +
                    "' = " + text);
  }

  // OMPL's goal tolerance lets a path end within machine epsilon of the goal: it then ends at
  // the goal itself. Every state and segment is checked with the view (exactly).
  static void accept_or_reject(PlanResult<2>& r, const Problem<2>& problem, const SensedView& view,
                               double now) {
    bool ok = r.path.size() >= 2 && r.path.front() == problem.start &&
              distance(r.path.back(), problem.goal) <= 1e-9;
    if (ok) r.path.back() = problem.goal;
    for (std::size_t i = 0; ok && i < r.path.size(); ++i) ok = view.state_valid(r.path[i]);
    for (std::size_t i = 1; ok && i < r.path.size(); ++i) ok = view.motion_valid(r.path[i - 1], r.path[i]);
    r.cost = path_length(r.path);
    if (!ok) {
      r.status = PlanStatus::invalid_path;  // the path stays in r.path for inspection
      r.improvements.clear();               // OMPL's intermediate claims are void too
      return;
    }
    r.status = PlanStatus::solved;
    // First-solution planners report no intermediate solutions: the returned one is the first.
    if (r.improvements.empty() || r.cost < r.improvements.back().cost - 1e-12)
      r.improvements.push_back({now, r.cost});
  }

  const OmplKind& kind_;
  ParamValues values_;
  std::vector<std::pair<std::string, std::string>> ompl_params_;  // OMPL's own, as text
};

template <std::size_t K>
std::unique_ptr<QueryPlanner2D> make_entry(const ParamValues& v) {
  return std::make_unique<PlannerAdapter<QueryPlanner2D, OmplPlanner>>(kinds()[K], v);
}

template <std::size_t K>
PlannerEntry entry() {
  const OmplKind& k = kinds()[K];
  std::vector<ParamSpec> params = k.params();
  for (auto& p : common_params()) params.push_back(std::move(p));
  return {{std::string("ompl:") + k.name, std::string("OMPL ") + k.name, k.summary, params}, make_entry<K>};
}

}  // namespace

std::vector<PlannerEntry> ompl_entries() {
  return {entry<0>(), entry<1>(), entry<2>(), entry<3>(), entry<4>(), entry<5>(), entry<6>()};
}

}  // namespace replan
