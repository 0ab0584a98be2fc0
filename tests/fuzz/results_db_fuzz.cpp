// Results databases (SQLite, read by `replan experiment report`): experiments::load_results
// (experiments/results.hpp) on the input written to a scratch file, then what the report
// computes from them in memory (experiments/report.hpp: Table I per budget, the figure data).
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "fuzz_support.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const fuzz::ScratchFile file(".sqlite");
  const std::string& path = file.write(data, size);
  experiments::Results r;
  const bool loaded = fuzz::clean([&] { r = experiments::load_results(path); });
  for (const char* side : {"-journal", "-wal", "-shm"}) std::remove((path + side).c_str());
  if (!loaded) return 0;
  (void)fuzz::clean([&] {
    for (int b = 0; b < static_cast<int>(r.budgets.size()); ++b) (void)experiments::table_markdown(r, b);
    (void)experiments::figure_data(r);
  });
  return 0;
}
