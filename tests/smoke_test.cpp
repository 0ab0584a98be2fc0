#include <gtest/gtest.h>

#include "replan/environments/builtin_worlds.hpp"
#include "replan/incremental/simulation.hpp"

namespace replan {
namespace {

TEST(Smoke, WallGapRunReachesGoal) {
  const World w = wall_gap();
  auto planner = make_planner("rrt-connect", {});
  SimulationOptions o;
  o.budget = 0.05;
  const RunRecord r = simulate_run(w, *planner, o, 1);
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.path_length, distance(w.start, w.goal));
}

}  // namespace
}  // namespace replan
