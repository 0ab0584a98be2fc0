// Catalog entries of the almost-surely asymptotically optimal planners: RRT*, EIT*, AORRTC.
#include "replan/catalog/planner_catalog.hpp"
#include "replan/catalog/table_entry.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

std::vector<PlannerEntry> asao_entries() {
  return {
      table_entry<RrtStar<2, SensedView>, rrt_star_table>(
          "rrt-star", "RRT*",
          "RRT with choose-parent and rewiring over k nearest (Karaman & Frazzoli 2011); anytime"),
      table_entry<EitStar<2, SensedView>, eit_star_table>(
          "eit-star", "EIT*",
          "effort informed trees (Strub & Gammell 2022): batches of informed samples, sparse "
          "reverse search for cost- and effort-to-go, fully checked forward search; anytime"),
      table_entry<Aorrtc<2, SensedView>, aorrtc_table>(
          "aorrtc", "AORRTC",
          "asymptotically optimal RRT-Connect (Wilson et al. 2025): RRT-Connect, then "
          "cost-bounded bidirectional searches in (state, cost) space; anytime"),
  };
}

}  // namespace replan
