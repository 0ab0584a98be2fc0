// Arm scenarios (YAML): parse_scenario_yaml (arm/scenario.hpp). A parsed scenario's variations
// (what `arm experiment` runs) are made for a few seeds and their obstacles placed at a few
// times, as the replanning loop does.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/arm/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  ScenarioSpec s;
  if (!fuzz::clean([&] { s = parse_scenario_yaml(fuzz::text_of(data, size), "fuzz.yaml"); })) return 0;
  for (std::uint64_t seed : {0, 1, 2}) {
    const ArmScenario v = vary_scenario(s, seed);
    for (const MovingObstacle& o : v.obstacles) {
      for (double t : {-1.0, 0.0, 0.5, 1e6}) (void)o.centre_at(t);
      (void)o.max_speed();
      (void)o.extent();
    }
  }
  return 0;
}
