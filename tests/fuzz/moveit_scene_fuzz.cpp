// MoveIt planning scenes (YAML): parse_moveit_scene (collision/scene_yaml.hpp). A parsed
// scene's obstacles have positive, finite sizes.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/collision/scene_yaml.hpp"

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  Scene s;
  if (!fuzz::clean([&] { s = parse_moveit_scene(fuzz::text_of(data, size), "fuzz.yaml"); })) return 0;
  for (const auto& b : s.boxes)
    if (!positive(b.half_extents[0]) || !positive(b.half_extents[1]) || !positive(b.half_extents[2]))
      fuzz::invalid("a box without a positive finite size");
  for (const auto& c : s.cylinders)
    if (!positive(c.half_height) || !positive(c.radius))
      fuzz::invalid("a cylinder without a positive finite size");
  for (const auto& sp : s.spheres)
    if (!positive(sp.radius)) fuzz::invalid("a sphere without a positive finite radius");
  return 0;
}
