#pragma once
// OMPL's planners as 2D catalog entries, named ompl:<Name> (built with REPLAN_WITH_OMPL).
#include <vector>

#include "replan/incremental/query_planner.hpp"

namespace replan {

std::vector<PlannerEntry> ompl_entries();

}  // namespace replan
