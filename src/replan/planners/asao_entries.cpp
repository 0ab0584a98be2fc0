// Catalog entries of the almost-surely asymptotically optimal planners: RRT*, EIT*, AORRTC.
#include "replan/planners/catalog.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

namespace {

const ParamSpec kMaxIterations{
    "max_iterations", 0, 0, 1e15, true,
    "stop after this many samples (0 = only the time budget); makes runs exactly repeatable"};

// Wraps a planner template instantiated for the 2D sensed view.
template <class Planner>
class Planner2D final : public QueryPlanner2D {
 public:
  template <class Params>
  explicit Planner2D(const Params& p) : planner_(p) {}
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                      Rng& rng) override {
    return planner_.solve(problem, view, deadline, rng);
  }

 private:
  Planner planner_;
};

PlannerEntry rrt_star_entry() {
  const RrtStarParams d;
  return {{"rrt-star", "RRT*",
           "RRT with choose-parent and rewiring over k nearest (Karaman & Frazzoli 2011); anytime",
           {{"range", d.range, 1e-9, 1e9, false, "longest edge added by one extension"},
            {"rewire_factor", d.rewire_factor, 1e-3, 1e3, false,
             "f in k = ceil(f * 2^(d+1) e (1 + 1/d) * ln n) neighbours for choose-parent and rewiring"},
            {"goal_bias", d.goal_bias, 0, 1, false, "probability that a sample is the goal"},
            {"informed", d.informed ? 1.0 : 0.0, 0, 1, true,
             "1 = sample the informed set of the best solution (Gammell et al.)"},
            kMaxIterations}},
          [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
            return std::make_unique<Planner2D<RrtStar<2, SensedView>>>(rrt_star_params(v));
          }};
}

PlannerEntry eit_star_entry() {
  const EitStarParams d;
  return {{"eit-star", "EIT*",
           "effort informed trees (Strub & Gammell 2022): batches of informed samples, sparse "
           "reverse search for cost- and effort-to-go, fully checked forward search; anytime",
           {{"batch_size", double(d.batch_size), 1, 1e7, true, "informed samples added per batch"},
            {"radius_factor", d.radius_factor, 1e-3, 1e3, false,
             "f in k = ceil(f * (e + e/d) * ln n) nearest neighbours of each state in the graph"},
            {"repair_factor", d.repair_factor, 1.0, 100, false,
             "after the forward search finds a reverse-tree edge invalid, the sparse checks per "
             "edge grow from n to max(n + 1, ceil(repair_factor * n)) and the reverse search reruns"},
            {"initial_sparse_checks", double(d.initial_sparse_checks), 1, 1e6, true,
             "points per edge the reverse search checks before any repair"},
            {"effort_resolution", d.effort_resolution, 1e-9, 1e9, false,
             "edge length per unit of collision-checking effort (effort-to-go heuristic)"},
            kMaxIterations}},
          [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
            return std::make_unique<Planner2D<EitStar<2, SensedView>>>(eit_star_params(v));
          }};
}

PlannerEntry aorrtc_entry() {
  const AorrtcParams d;
  return {{"aorrtc", "AORRTC",
           "asymptotically optimal RRT-Connect (Wilson et al. 2025): RRT-Connect, then "
           "cost-bounded bidirectional searches in (state, cost) space; anytime",
           {{"range", d.range, 1e-9, 1e9, false, "longest edge added by one extension step"},
            {"balance_ratio", d.balance_ratio, 1.0, 1e9, false,
             "grow the smaller tree while the tree sizes differ by more than this factor"},
            {"cost_resamples", double(d.cost_resamples), 0, 1e7, true,
             "most cheaper-parent retries (cost resampling) after each extension"},
            {"smoothing_passes", double(d.simplifier.smoothing_passes), 0, 64, true,
             "corner-cutting passes after shortcutting each accepted solution"},
            {"cut_fraction", d.simplifier.cut_fraction, 1e-6, 0.5, false,
             "how far along its two segments each smoothing pass cuts a corner"},
            kMaxIterations}},
          [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
            return std::make_unique<Planner2D<Aorrtc<2, SensedView>>>(aorrtc_params(v));
          }};
}

}  // namespace

std::vector<PlannerEntry> asao_entries() {
  return {rrt_star_entry(), eit_star_entry(), aorrtc_entry()};
}

}  // namespace replan
