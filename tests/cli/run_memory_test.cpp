// `replan run` summarizes and traces each run as it finishes: its memory does not grow with
// --runs (beyond a few numbers per run and query), and the trace it streams is the usual one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "replan/core/random.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan {
namespace {

std::string run_args(int runs, const std::filesystem::path& dir) {
  return "run --world wall-gap --planner aorrtc --budget 0.0001 --quiet --runs " + std::to_string(runs) +
         " --trace '" + (dir / "t.json").string() + "' --svg '" + (dir / "t.svg").string() + "' --summary '" +
         (dir / "s.json").string() + "'";
}

TEST(RunMemory, PeakMemoryDoesNotGrowWithTheRunCount) {
  if (!testing_cli::kMeasuresMemory) GTEST_SKIP() << "peak memory under AddressSanitizer";
  const auto dir = testing_cli::scratch_dir();
  const testing_cli::CliPeak few = testing_cli::run_cli_peak_rss(run_args(50, dir));
  ASSERT_EQ(few.status, 0);
  const testing_cli::CliPeak many = testing_cli::run_cli_peak_rss(run_args(3000, dir));
  ASSERT_EQ(many.status, 0);
  // Holding every run's record (its paths and queries) took some 3 KB a run here, and its
  // trace some 50 KB more.
  EXPECT_LT(many.max_rss_kib - few.max_rss_kib, 8 * 1024)
      << few.max_rss_kib << " KiB for 50 runs, " << many.max_rss_kib << " KiB for 3000";
  // The trace streamed to the file is whole: every run, in order, and nothing left beside it.
  const Trace t = read_trace((dir / "t.json").string());
  ASSERT_EQ(t.runs.size(), 3000u);
  EXPECT_EQ(t.config.at("runs"), 3000);
  EXPECT_EQ(t.runs[2999].seed, derive_seed(1, 2999));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 3);
  std::filesystem::remove_all(dir);
}

// An error after the trace has begun (here: the --summary path is a directory) leaves no trace
// file and no temporary file: the trace is written whole or not at all.
TEST(RunMemory, AFailedRunSetLeavesNoPartialTrace) {
  const auto dir = testing_cli::scratch_dir();
  std::filesystem::create_directories(dir / "svg-dir");
  const auto r = testing_cli::run_cli(
      "run --world wall-gap --planner aorrtc --budget 0.0001 --quiet --runs 3 "
      "--trace '" +
      (dir / "t.json").string() + "' --summary '" + (dir / "svg-dir").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan
