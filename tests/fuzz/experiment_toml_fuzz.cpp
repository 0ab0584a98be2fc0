// Experiment files (TOML): experiments::parse_experiment_toml (experiments/config.hpp). Relative
// world files resolve against tests/data. A parsed configuration goes on as `experiment run`
// takes it: its resolved JSON and hash are computed. At most 16 worlds: the parser makes every
// world and proves it solvable (~15 ms each in this instrumented build), so a legal count of
// thousands would exceed the 1 s per input; the limit check itself is what gets fuzzed.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/experiments/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  experiments::ExperimentConfig c;
  if (!fuzz::clean([&] {
        c = experiments::parse_experiment_toml_with_world_limit(fuzz::text_of(data, size), "fuzz.toml",
                                                                REPLAN_FUZZ_DATA_DIR, 16);
      }))
    return 0;
  if (c.planners.empty() || c.worlds.empty() || c.budgets.empty())
    fuzz::invalid("an experiment without planners, worlds or budgets");
  (void)experiments::resolved_config_json(c);
  (void)experiments::config_hash(c);
  return 0;
}
