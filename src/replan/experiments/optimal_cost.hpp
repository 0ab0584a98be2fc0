#pragma once
// The hook through which an exact-optimum oracle fills the suboptimality metrics. The runner
// asks it, after each finished run and outside every timed section, for
//   - the optimal cost of each query's intermediate problem (the sensed view the planner saw,
//     from that query's start to the goal), stored in queries.optimal_cost_lower/upper, and
//   - the optimal cost of the whole world (everything known), stored per world and per run.
// Both are optional: with no provider installed (or a provider that returns nullopt) the
// columns stay NULL and the report leaves suboptimality out. Nothing else in experiments/
// depends on the oracle, so it can land independently.
//
// To connect the visibility-graph oracle (replan/oracle/oracle.hpp), once at start-up
// (the CLI marks the place in experiment_command.cpp, before run_experiment):
//   namespace ex = replan::experiments;
//   ex::set_optimal_cost_provider({
//       [](const SensedView& v, const Vec2& s, const Vec2& g) -> std::optional<ex::OptimalCost> {
//         const OracleResult r = optimal_query_cost(v, s, g);
//         return ex::OptimalCost{r.lower, r.upper};
//       },
//       [](const World& w) -> std::optional<ex::OptimalCost> {
//         const OracleResult r = optimal_world_cost(w);
//         return ex::OptimalCost{r.lower, r.upper};
//       }});
// `query` is called from the runner's worker threads at once when --jobs > 1, so it must be
// thread-safe (a free function that builds its own Oracle is); `world` is called once per
// world, serialised. Suboptimality uses the lower bound: cost / lower >= the true ratio.
#include <functional>
#include <optional>

#include "replan/environments/sensed_view.hpp"
#include "replan/environments/world.hpp"

namespace replan::experiments {

// Bounds on an optimal cost: lower <= optimum <= upper (equal for an exact oracle). An
// unsolvable problem has lower = upper = +inf.
struct OptimalCost {
  double lower = 0.0;
  double upper = 0.0;
};

struct OptimalCostProvider {
  std::function<std::optional<OptimalCost>(const SensedView& view, const Vec2& start, const Vec2& goal)>
      query;
  std::function<std::optional<OptimalCost>(const World& world)> world;
  bool empty() const { return !query && !world; }
};

// Installs the process-wide provider (replaces any earlier one; an empty provider removes it).
// Call before running experiments; not synchronised with running experiments.
void set_optimal_cost_provider(OptimalCostProvider provider);
const OptimalCostProvider& optimal_cost_provider();

}  // namespace replan::experiments
