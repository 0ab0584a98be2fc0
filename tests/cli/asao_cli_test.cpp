// The ASAO planners from the command line: `replan run` with their parameters, and
// `replan bench convergence` writing its table and JSON.
#include <gtest/gtest.h>

#include "cli_run.hpp"

namespace {

using testing_cli::read_json;
using testing_cli::run_cli;
using testing_cli::scratch_dir;

TEST(AsaoCli, RunsEachPlannerWithItsParameters) {
  for (const std::string args : {"--planner rrt-star --param informed=1 --param rewire_factor=1.5",
                                 "--planner eit-star --param batch_size=50 --param repair_factor=1.5",
                                 "--planner aorrtc --param cost_resamples=10"}) {
    const auto dir = scratch_dir();
    const auto summary = dir / "s.json";
    const auto r = run_cli("run --world random-rectangles --budget 0.0005 --runs 3 --quiet " + args +
                           " --summary '" + summary.string() + "'");
    ASSERT_EQ(r.status, 0) << args;
    const auto j = read_json(summary);
    EXPECT_EQ(j.at("runs"), 3) << args;
    // The parameters given are recorded with the results.
    const auto& params = j.at("config").at("planner_params");
    if (args.find("eit-star") != std::string::npos) {
      EXPECT_EQ(params.at("batch_size"), 50);
      EXPECT_EQ(params.at("repair_factor"), 1.5);
      EXPECT_EQ(params.at("radius_factor"), 1.001);  // defaults are recorded too
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(AsaoCli, BenchConvergenceWritesTableAndJson) {
  const auto dir = scratch_dir();
  const auto json = dir / "c.json";
  const auto md = dir / "c.md";
  const auto r = run_cli(
      "bench convergence --planners rrt-connect,aorrtc --seeds 2 --random-worlds 1 --sensed 1 "
      "--budget 0.001 --quiet --json '" +
      json.string() + "' --markdown '" + md.string() + "'");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("| AORRTC |"), std::string::npos);
  const auto j = read_json(json);
  ASSERT_TRUE(j.contains("cells"));
  for (const auto& c : j.at("cells")) {
    EXPECT_EQ(c.at("invalid"), 0);
    EXPECT_GE(c.at("success").get<double>(), 0.0);
  }
  for (const auto& q : j.at("queries")) EXPECT_GT(q.at("best_known").get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(md));
  std::filesystem::remove_all(dir);
}

}  // namespace
