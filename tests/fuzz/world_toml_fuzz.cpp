// World files (TOML): parse_world_toml (environments/world_file.hpp). A parsed world passes
// validate_world, and its export (world_to_toml, `replan world export`) reads back as the
// same world.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/environments/world_file.hpp"

namespace {

bool same(const replan::World& a, const replan::World& b) {
  if (a.name != b.name || a.bounds.lo != b.bounds.lo || a.bounds.hi != b.bounds.hi || a.start != b.start ||
      a.goal != b.goal || a.sensor_range != b.sensor_range || a.obstacles.size() != b.obstacles.size())
    return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (a.obstacles[i].box.lo != b.obstacles[i].box.lo || a.obstacles[i].box.hi != b.obstacles[i].box.hi ||
        a.obstacles[i].velocity != b.obstacles[i].velocity)
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  World w;
  if (!fuzz::clean([&] { w = parse_world_toml(fuzz::text_of(data, size), "fuzz.toml"); })) return 0;
  if (!fuzz::clean([&] { validate_world(w, "fuzz"); })) fuzz::invalid("a parsed world fails validate_world");
  const std::string exported = world_to_toml(w);
  World back;
  if (!fuzz::clean([&] { back = parse_world_toml(exported, "fuzz.toml"); }))
    fuzz::invalid("the exported world does not read back:\n" + exported);
  if (!same(w, back)) fuzz::invalid("the exported world reads back different:\n" + exported);
  return 0;
}
