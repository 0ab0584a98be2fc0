// SRDF self-collision exceptions: apply_srdf_text (robots/robot_model.hpp) on the built-in FR3
// (robots/fr3_model.hpp). The SRDF may only remove pairs.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/robots/fr3_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const RobotModel fr3 = builtin_fr3();
  RobotModel m = fr3;
  if (!fuzz::clean([&] { apply_srdf_text(m, fuzz::text_of(data, size), "fuzz.srdf"); })) return 0;
  if (m.self_pairs.size() > fr3.self_pairs.size()) fuzz::invalid("the SRDF added self-collision pairs");
  return 0;
}
