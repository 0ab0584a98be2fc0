// Catalog entry of the oracle planner: at every query the exact optimum (the upper-bound path
// of replan::Oracle), the best any planner replanning from scratch can do. It ignores the
// budget (it is a yardstick, not a real-time planner): its queries record their true time.
#include "replan/catalog/planner_catalog.hpp"
#include "replan/catalog/table_entry.hpp"
#include "replan/oracle/oracle.hpp"

namespace replan {

namespace {

// The oracle as a planner: the query's exact optimum, whatever the deadline.
class OraclePlanner {
 public:
  explicit OraclePlanner(const OracleOptions& options) : oracle_(options) {}
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline&, Rng&) {
    OracleResult r = oracle_.solve(view, problem.start, problem.goal);
    PlanResult<2> out;
    out.iterations = r.vertices;
    switch (r.status) {
      case OracleStatus::solved:
      case OracleStatus::gap_not_met:  // still a collision-free path, only a looser bound
        out.status = PlanStatus::solved;
        out.path = std::move(r.path);
        out.cost = r.upper;
        break;
      case OracleStatus::unresolved:
      case OracleStatus::unreachable:
        out.status = PlanStatus::unreachable;
        break;
      case OracleStatus::invalid_start:
        out.status = PlanStatus::invalid_start;
        break;
      case OracleStatus::invalid_goal:
        out.status = PlanStatus::invalid_goal;
        break;
    }
    return out;
  }

 private:
  Oracle oracle_;
};

const ParamTable<OracleOptions>& oracle_table() {
  static const ParamTable<OracleOptions> t =
      ParamTable<OracleOptions>()
          .add<&OracleOptions::tolerance>(
              "tolerance", 1e-9, 0.1,
              "refine arcs until (upper - lower) <= tolerance * lower for the query's cost")
          .add<&OracleOptions::clearance>(
              "clearance", 1e-15, 1e-4,
              "clearance of the returned path from the obstacles, relative to the bounds' "
              "larger side (obstacles are closed: touching is a collision)")
          .add<&OracleOptions::max_refinements>(
              "max_refinements", 0, 64, "refinement rounds before accepting a gap above the tolerance");
  return t;
}

}  // namespace

std::vector<PlannerEntry> oracle_entries() {
  return {
      table_entry<OraclePlanner, oracle_table>(
          "oracle", "Oracle (exact optimum)",
          "shortest path of each query by visibility graph, arcs bounded by inscribed and "
          "circumscribed polygons; ignores the budget"),
  };
}

}  // namespace replan
