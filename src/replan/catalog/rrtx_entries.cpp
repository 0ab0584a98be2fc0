// Catalog entries of RRT^X and RRT^X (initial): the one planner family whose graph persists
// across the queries of a run (begin_run starts a new one).
#include "replan/catalog/planner_catalog.hpp"
#include "replan/catalog/table_entry.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

namespace {

const ParamTable<RrtXParams>& rrtx_initial_table() {
  static const ParamTable<RrtXParams> t =
      rrtx_table().with_defaults([](RrtXParams& p) { p.stop_at_first_solution = true; });
  return t;
}

}  // namespace

std::vector<PlannerEntry> rrtx_entries() {
  using Planner = RrtX<2, SensedView>;
  return {
      table_entry<Planner, rrtx_table>(
          "rrtx", "RRT^X",
          "asymptotically optimal replanning with plan reuse (Otte & Frazzoli 2016): a graph "
          "rooted at the goal kept for the whole run, repaired when obstacles change; anytime"),
      table_entry<Planner, rrtx_initial_table>(
          "rrtx-initial", "RRT^X (initial)",
          "RRT^X that ends each query as soon as the robot vertex has a path"),
  };
}

}  // namespace replan
