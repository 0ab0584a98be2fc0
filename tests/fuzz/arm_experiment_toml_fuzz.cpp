// Arm experiment files (TOML): parse_arm_experiment_toml (experiments/arm_experiment.hpp).
// Relative scenario files resolve against tests/data. A parsed configuration's identity (what
// `arm experiment` hashes) is computed.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/experiments/arm_experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  ArmExperimentConfig c;
  if (!fuzz::clean([&] {
        c = parse_arm_experiment_toml(fuzz::text_of(data, size), "fuzz.toml", REPLAN_FUZZ_DATA_DIR);
      }))
    return 0;
  if (c.scenarios.empty() || c.planners.empty() || c.budgets.empty() || c.seeds < 1)
    fuzz::invalid("an arm experiment without scenarios, planners, budgets or seeds");
  (void)arm_experiment_identity(c).dump();
  return 0;
}
