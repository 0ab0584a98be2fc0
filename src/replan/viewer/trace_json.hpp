#pragma once
// An arm replanning run as JSON: the summary (`replan arm demo --summary`) and the whole trace
// the viewer replays (format "replan-arm-trace", version 1; docs/arm-replanning.md).
#include <nlohmann/json.hpp>

#include "replan/arm/replanning.hpp"

namespace replan {

// reached_goal, collisions, time_to_goal, stopped_time, cycle_time_p50/p99, planning_time
// p50/p99, path_length, ... plus the seed, the parameters and the version.
nlohmann::json arm_summary_json(const ArmRunResult& run, const ArmReplanningParams& params);

nlohmann::json arm_trace_json(const ArmRunResult& run, const ArmScenario& scenario, const RobotModel& robot,
                              const ArmReplanningParams& params);

// The parameters as recorded with results (planner overrides included).
nlohmann::json arm_params_json(const ArmReplanningParams& params);
// Everything that defines a scenario and its variations (experiments hash it, so a changed
// built-in scenario is a different experiment).
nlohmann::json scenario_spec_json(const ScenarioSpec& spec);

}  // namespace replan
