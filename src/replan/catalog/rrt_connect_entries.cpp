// Catalog entries of RRT-Connect and RRT-Connect (smoothed).
#include "replan/catalog/planner_catalog.hpp"
#include "replan/catalog/table_entry.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

std::vector<PlannerEntry> rrt_connect_entries() {
  using Planner = RrtConnect<2, SensedView>;
  return {
      table_entry<Planner, rrt_connect_table>(
          "rrt-connect", "RRT-Connect", "bidirectional RRT, returns its first path (Kuffner & LaValle 2000)"),
      table_entry<Planner, rrt_connect_smoothed_table>(
          "rrt-connect-smoothed", "RRT-Connect (smoothed)",
          "RRT-Connect, then shortcutting to a fixed point and corner-cutting smoothing"),
  };
}

}  // namespace replan
