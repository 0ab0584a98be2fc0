#pragma once
// Subcommands of the `replan` tool that live in their own files (one file per command family,
// e.g. experiment_command.cpp). main.cpp dispatches on the first argument. Each takes the
// arguments after its name and returns the exit code; errors are thrown as replan::Error.
#include <string>
#include <vector>

#include "replan/catalog/planner_catalog.hpp"

namespace replan::cli {

int bench_command(const std::vector<std::string>& argv);          // bench_command.cpp
int bench_vs_ompl_command(const std::vector<std::string>& argv);  // bench_vs_ompl_command.cpp
int bench_mbm_command(const std::vector<std::string>& argv);      // bench_mbm_command.cpp
// replan experiment run | report | merge | export | status (experiment_command.cpp).
int experiment_command(const std::vector<std::string>& argv);
// replan arm demo | scenarios | experiment | view (arm_command.cpp).
int arm_command(const std::vector<std::string>& argv);
// Each planner of `catalog` with its parameters and their defaults (main.cpp).
std::string planners_help(const std::vector<PlannerSpec>& catalog);

int arm_view_command(const std::vector<std::string>& argv);  // replan arm view (arm_view_command.cpp)

}  // namespace replan::cli
