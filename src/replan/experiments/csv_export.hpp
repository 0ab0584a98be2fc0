#pragma once
// Flat CSV files of a results database, one per table (experiment, sessions, planners,
// planner_params, worlds, budgets, runs, queries). runs.csv and queries.csv also carry the
// planner label, world label and budget; paths are written as "x y;x y;...". Numbers are
// written exactly (shortest round-trip form), NULL as an empty field.
#include <string>
#include <vector>

namespace replan::experiments {

// Writes DIR/<table>.csv (each file atomically); returns the file names written.
std::vector<std::string> export_csv(const std::string& db_path, const std::string& dir);

}  // namespace replan::experiments
