#pragma once
// The catalog of planners the 2D incremental simulator can run: names as used on the command
// line, the paper's display names, and every parameter with its default and meaning. A
// planner is instantiated from here with checked parameter values; the query-level call is
// virtual (one call per query), the planner's inner loops are templates with no virtual calls.
#include <memory>
#include <string>
#include <vector>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/planners/param_table.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

struct PlannerSpec {
  std::string name;          // command-line name, e.g. "rrt-connect-smoothed"
  std::string display_name;  // the paper's name, e.g. "RRT-Connect (smoothed)"
  std::string summary;
  std::vector<ParamSpec> params;
};

// Plans one query in a 2D sensed view.
class QueryPlanner2D {
 public:
  virtual ~QueryPlanner2D() = default;
  // Called by simulate_run before the first query of each run. Planners that reuse their
  // state across the queries of a run (RRT^X) forget the previous run here; the others keep
  // nothing between queries and ignore it.
  virtual void begin_run() {}
  virtual PlanResult<2> solve(const Problem<2>& problem, const SensedView& view,
                              const Deadline& deadline, Rng& rng) = 0;
};

// A catalog entry: the planner's specification and how to make one from resolved values
// (every parameter of the spec present). Each planner family lists its entries in its own
// file (e.g. rrt_connect_entry.cpp); catalog.cpp only concatenates the families.
using PlannerFactory = std::unique_ptr<QueryPlanner2D> (*)(const ParamValues& resolved);
struct PlannerEntry {
  PlannerSpec spec;
  PlannerFactory make;
};
std::vector<PlannerEntry> rrt_connect_entries();
std::vector<PlannerEntry> asao_entries();  // RRT*, EIT*, AORRTC
std::vector<PlannerEntry> oracle_entries();  // src/replan/oracle/oracle_entry.cpp
std::vector<PlannerEntry> rrtx_entries();  // RRT^X, RRT^X (initial)
std::vector<PlannerEntry> ompl_entries();  // ompl:*, src/replan/ompl/ (built with REPLAN_WITH_OMPL)

const std::vector<PlannerEntry>& planner_entries();
const std::vector<PlannerSpec>& planner_catalog();
// Throws replan::Error listing the known planners when `name` is not one.
const PlannerSpec& find_planner(const std::string& name);
// Defaults overridden by `overrides`; throws replan::Error for an unknown parameter name or a
// value outside its range.
ParamValues resolve_params(const PlannerSpec& spec, const ParamValues& overrides);
std::unique_ptr<QueryPlanner2D> make_planner(const std::string& name, const ParamValues& overrides);

}  // namespace replan
