// Run-set traces (JSON, `replan run --trace`, read by `replan plot`): read_trace
// (incremental/records_json.hpp), which reads a file: the input is written to a scratch file.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/incremental/records_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const fuzz::ScratchFile file(".trace.json");
  const std::string& path = file.write(data, size);
  (void)fuzz::clean([&] { (void)read_trace(path); });
  return 0;
}
