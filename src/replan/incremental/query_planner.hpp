#pragma once
// What the 2D incremental simulator runs: a planner behind a query-level interface. The call
// is virtual once per query; the planner's inner loops are templates with no virtual calls.
#include <memory>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/planners/planner_spec.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

// Plans one query in a 2D sensed view.
class QueryPlanner2D {
 public:
  virtual ~QueryPlanner2D() = default;
  // Called by simulate_run before the first query of each run. Planners that reuse their
  // state across the queries of a run (RRT^X) forget the previous run here; the others keep
  // nothing between queries and ignore it.
  virtual void begin_run() {}
  virtual PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                              Rng& rng) = 0;
};

// An entry of the 2D catalog.
using PlannerEntry = CatalogEntry<QueryPlanner2D>;

}  // namespace replan
