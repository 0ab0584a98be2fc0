#include "replan/experiments/optimal_cost.hpp"

#include <utility>

namespace replan::experiments {

namespace {
OptimalCostProvider& slot() {
  static OptimalCostProvider provider;
  return provider;
}
}  // namespace

void set_optimal_cost_provider(OptimalCostProvider provider) { slot() = std::move(provider); }
const OptimalCostProvider& optimal_cost_provider() { return slot(); }

}  // namespace replan::experiments
