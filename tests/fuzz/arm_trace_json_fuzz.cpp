// Arm traces (JSON, `replan arm demo --trace`, read by `replan arm view`): JSON parsing as the
// command does it, then validate_arm_trace (viewer/trace_check.hpp).
#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "replan/viewer/trace_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  nlohmann::json trace;
  try {
    trace = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;  // `arm view` reports it as "not valid JSON"
  }
  (void)fuzz::clean([&] { validate_arm_trace(trace, "fuzz.json"); });
  return 0;
}
