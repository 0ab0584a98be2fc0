#pragma once
// A 2D catalog entry made from a planner template and its parameter table.
#include <string>
#include <utility>

#include "replan/incremental/query_planner.hpp"
#include "replan/planners/planner_adapter.hpp"

namespace replan {

// `Table` returns the planner's ParamTable; the planner runs behind QueryPlanner2D.
template <class Planner, auto Table>
PlannerEntry table_entry(std::string name, std::string display_name, std::string summary) {
  return adapter_entry<QueryPlanner2D, Planner, Table>(std::move(name), std::move(display_name),
                                                       std::move(summary));
}

}  // namespace replan
