#pragma once
// The catalog of planners the 2D incremental simulator can run: every planner family of
// replan (planners/, oracle/, and ompl/ when built with OMPL), by command-line name, with
// checked parameter values. It sits above all of them: nothing below includes it.
#include <memory>
#include <string>
#include <vector>

#include "replan/incremental/query_planner.hpp"
#include "replan/planners/planner_spec.hpp"

namespace replan {

// Each planner family lists its entries in its own file (e.g. rrt_connect_entries.cpp);
// planner_catalog.cpp only concatenates the families.
std::vector<PlannerEntry> rrt_connect_entries();
std::vector<PlannerEntry> asao_entries();    // RRT*, EIT*, AORRTC
std::vector<PlannerEntry> oracle_entries();  // the exact optimum (oracle/)
std::vector<PlannerEntry> rrtx_entries();    // RRT^X, RRT^X (initial)

const std::vector<PlannerEntry>& planner_entries();
const std::vector<PlannerSpec>& planner_catalog();
// Throws replan::Error listing the known planners when `name` is not one.
const PlannerSpec& find_planner(const std::string& name);
std::unique_ptr<QueryPlanner2D> make_planner(const std::string& name, const ParamValues& overrides);

}  // namespace replan
