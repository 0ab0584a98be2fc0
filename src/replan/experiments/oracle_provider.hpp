#pragma once
// The visibility-graph oracle (oracle/oracle.hpp) as the experiments' optimal-cost provider:
// what `replan experiment run --oracle` and the Python module's run_experiment(oracle=True)
// install. Each runner thread keeps its own Oracle (thread-safe), which reuses a run's earlier
// query polygons and unions since the next query's view mostly repeats them.
#include "replan/experiments/optimal_cost.hpp"

namespace replan::experiments {

OptimalCostProvider oracle_cost_provider();

}  // namespace replan::experiments
