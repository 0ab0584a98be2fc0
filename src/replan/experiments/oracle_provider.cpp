#include "replan/experiments/oracle_provider.hpp"

#include "replan/oracle/oracle.hpp"

namespace replan::experiments {

OptimalCostProvider oracle_cost_provider() {
  return {[](const SensedView& v, const Vec2& s, const Vec2& g) -> std::optional<OptimalCost> {
            thread_local Oracle oracle;
            const OracleResult r = oracle.solve(v, s, g);
            return OptimalCost{r.lower, r.upper};
          },
          [](const World& w) -> std::optional<OptimalCost> {
            const OracleResult r = optimal_world_cost(w);
            return OptimalCost{r.lower, r.upper};
          }};
}

}  // namespace replan::experiments
