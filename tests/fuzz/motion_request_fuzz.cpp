// MotionBenchMaker requests (MoveIt motion-plan request YAML): parse_motion_request
// (benchmarks/motion_request.hpp) for the built-in FR3. A parsed request has one finite
// start and goal value per joint of the model.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/robots/fr3_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const RobotModel fr3 = builtin_fr3();
  MotionRequest r;
  if (!fuzz::clean([&] { r = parse_motion_request(fuzz::text_of(data, size), "fuzz.yaml", fr3); })) return 0;
  if (r.start.size() != static_cast<std::size_t>(fr3.dof()) || r.goal.size() != r.start.size())
    fuzz::invalid("a request without one start and goal value per joint");
  for (std::size_t j = 0; j < r.start.size(); ++j)
    if (!std::isfinite(r.start[j]) || !std::isfinite(r.goal[j]))
      fuzz::invalid("a request with a non-finite value");
  return 0;
}
