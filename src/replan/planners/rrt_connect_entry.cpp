// Catalog entries of RRT-Connect and RRT-Connect (smoothed).
#include "replan/planners/catalog.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

namespace {

std::vector<ParamSpec> rrt_connect_specs(bool smoothed) {
  std::vector<ParamSpec> p{
      {"range", 0.3, 1e-9, 1e9, false, "longest edge added by one extension step"},
      {"balance_ratio", 2.0, 1.0, 1e9, false,
       "grow the smaller tree while the tree sizes differ by more than this factor"},
      {"max_iterations", 0, 0, 1e15, true,
       "stop after this many samples (0 = only the time budget); makes runs exactly repeatable"},
  };
  if (smoothed) {
    p.push_back({"smoothing_passes", 2, 0, 64, true,
                 "corner-cutting (B-spline) passes after shortcutting; each new segment is checked"});
    p.push_back({"cut_fraction", 0.25, 1e-6, 0.5, false,
                 "how far along its two segments each smoothing pass cuts a corner"});
  }
  return p;
}

class RrtConnect2D final : public QueryPlanner2D {
 public:
  explicit RrtConnect2D(const RrtConnectParams& p) : planner_(p) {}
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                      Rng& rng) override {
    return planner_.solve(problem, view, deadline, rng);
  }

 private:
  RrtConnect<2, SensedView> planner_;
};


}  // namespace

std::vector<PlannerEntry> rrt_connect_entries() {
  return {
      {{"rrt-connect", "RRT-Connect",
        "bidirectional RRT, returns its first path (Kuffner & LaValle 2000)",
        rrt_connect_specs(false)},
       [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
         return std::make_unique<RrtConnect2D>(rrt_connect_params(v, false));
       }},
      {{"rrt-connect-smoothed", "RRT-Connect (smoothed)",
        "RRT-Connect, then shortcutting to a fixed point and corner-cutting smoothing",
        rrt_connect_specs(true)},
       [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
         return std::make_unique<RrtConnect2D>(rrt_connect_params(v, true));
       }},
  };
}

}  // namespace replan
