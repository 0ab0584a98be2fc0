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
// To connect the visibility-graph oracle (issue 4), once at start-up (e.g. in the CLI):
//   replan::experiments::set_optimal_cost_provider({
//       [](const SensedView& v, Vec2 s, Vec2 g) { return exact(optimal_query_cost(v, s, g)); },
//       [](const World& w) { return exact(optimal_world_cost(w)); }});
// where exact(c) = OptimalCost{c, c} (or the oracle's own bounds when it reports them).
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
