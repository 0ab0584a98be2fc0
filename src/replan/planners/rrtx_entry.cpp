// Catalog entries of RRT^X and RRT^X (initial): the one planner family whose graph persists
// across the queries of a run (begin_run starts a new one).
#include "replan/planners/catalog.hpp"
#include "replan/planners/rrtx.hpp"

namespace replan {

namespace {

class RrtX2D final : public QueryPlanner2D {
 public:
  explicit RrtX2D(const RrtXParams& p) : planner_(p) {}
  void begin_run() override { planner_.begin_run(); }
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                      Rng& rng) override {
    return planner_.solve(problem, view, deadline, rng);
  }

 private:
  RrtX<2, SensedView> planner_;
};

std::vector<ParamSpec> rrtx_params() {
  const RrtXParams d;
  return {
      {"range", d.range, 1e-9, 1e9, false,
       "delta: longest edge; samples are steered to at most this far from the nearest vertex"},
      {"rewire_factor", d.rewire_factor, 1e-3, 1e3, false,
       "f in k = ceil(f * 2^(d+1) e (1 + 1/d) * ln n) neighbours (within range) of a new vertex"},
      {"epsilon", d.epsilon, 0, 1e9, false,
       "consistency threshold: a vertex is queued for rewiring when g - lmc exceeds it"},
      {"goal_bias", d.goal_bias, 0, 1, false,
       "probability that a sample is the robot's state (the graph is rooted at the goal)"},
      {"count_change_detection", d.count_change_detection ? 1.0 : 0.0, 0, 1, true,
       "1 = the time spent finding the edges that obstacle changes invalidate counts against the "
       "budget (0, as in the seed paper: measured, recorded as uncounted_time, not counted)"},
      {"max_iterations", 0, 0, 1e15, true,
       "stop each query after this many samples (0 = only the time budget); makes runs exactly "
       "repeatable"},
  };
}

RrtXParams to_rrtx(const ParamValues& v, bool initial) {
  RrtXParams p;
  p.range = v.at("range");
  p.rewire_factor = v.at("rewire_factor");
  p.epsilon = v.at("epsilon");
  p.goal_bias = v.at("goal_bias");
  p.count_change_detection = v.at("count_change_detection") != 0.0;
  p.max_iterations = static_cast<std::uint64_t>(v.at("max_iterations"));
  p.stop_at_first_solution = initial;
  return p;
}

}  // namespace

std::vector<PlannerEntry> rrtx_entries() {
  return {
      {{"rrtx", "RRT^X",
        "asymptotically optimal replanning with plan reuse (Otte & Frazzoli 2016): a graph "
        "rooted at the goal kept for the whole run, repaired when obstacles change; anytime",
        rrtx_params()},
       [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
         return std::make_unique<RrtX2D>(to_rrtx(v, false));
       }},
      {{"rrtx-initial", "RRT^X (initial)",
        "RRT^X that ends each query as soon as the robot vertex has a path", rrtx_params()},
       [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
         return std::make_unique<RrtX2D>(to_rrtx(v, true));
       }},
  };
}

}  // namespace replan
