// The shipped world files (worlds/ and the world suite in worlds/suite/) and the suite's
// experiment file: every world loads with the validation `replan world check` applies (start and
// goal free, goal reachable, decided exactly), and experiments/suite.toml covers the suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "replan/environments/free_space.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/config.hpp"

namespace replan {
namespace {

const std::filesystem::path kSource = REPLAN_SOURCE_DIR;

std::vector<std::filesystem::path> toml_files(const std::filesystem::path& dir, bool recursive) {
  std::vector<std::filesystem::path> files;
  auto add = [&](const std::filesystem::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) add(e);
  else
    for (const auto& e : std::filesystem::directory_iterator(dir)) add(e);
  std::sort(files.begin(), files.end());
  return files;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool box_contains(const Box2& b, const Vec2& p) {
  return b.lo[0] <= p[0] && p[0] <= b.hi[0] && b.lo[1] <= p[1] && p[1] <= b.hi[1];
}

TEST(WorldSuite, EveryWorldFileLoadsAndIsSolvable) {
  const auto files = toml_files(kSource / "worlds", true);
  int suite = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const World w = load_world_file(f.string());  // what `replan world check` runs
    // The check's findings restated, so that a weaker validation would not pass them silently.
    EXPECT_TRUE(box_contains(w.bounds, w.start));
    EXPECT_TRUE(box_contains(w.bounds, w.goal));
    for (const Box2& b : w.boxes_at(0.0)) {
      EXPECT_FALSE(box_contains(b, w.start));
      EXPECT_FALSE(box_contains(b, w.goal));
    }
    EXPECT_TRUE(path_exists(w.bounds, w.boxes_at(0.0), w.start, w.goal));
    if (f.parent_path().filename() == "suite") ++suite;
  }
  EXPECT_GE(files.size(), 4u + 8u);
  EXPECT_GE(suite, 8);
}

TEST(WorldSuite, SuiteWorldsAreNamedStaticUnitSquareWorlds) {
  for (const auto& f : toml_files(kSource / "worlds" / "suite", false)) {
    SCOPED_TRACE(f.string());
    const World w = load_world_file(f.string());
    EXPECT_EQ(w.name, f.stem().string());
    EXPECT_EQ(w.bounds.lo, (Vec2{-1.0, -1.0}));
    EXPECT_EQ(w.bounds.hi, (Vec2{1.0, 1.0}));
    EXPECT_NE(w.start, w.goal);
    for (const Obstacle& o : w.obstacles) EXPECT_TRUE(o.is_static());
    // Each file says what it stresses in its opening comment.
    EXPECT_EQ(slurp(f).rfind("# ", 0), 0u);
  }
}

TEST(WorldSuite, DenseGridHasThousandsOfSquaresAndNarrowCorridors) {
  const World w = load_world_file((kSource / "worlds" / "suite" / "dense-grid.toml").string());
  EXPECT_GE(w.obstacles.size(), 2000u);
  for (const Obstacle& o : w.obstacles) {
    EXPECT_NEAR(o.box.hi[0] - o.box.lo[0], 0.03, 1e-9);
    EXPECT_NEAR(o.box.hi[1] - o.box.lo[1], 0.03, 1e-9);
  }
  // Neighbours 0.04 apart: corridors of 0.01.
  EXPECT_NEAR(w.obstacles[1].box.lo[0] - w.obstacles[0].box.hi[0], 0.01, 1e-9);
}

TEST(WorldSuite, ExperimentFileParsesAndCoversTheSuite) {
  const experiments::ExperimentConfig c =
      experiments::load_experiment_file((kSource / "experiments" / "suite.toml").string());
  std::vector<std::string> planners;
  for (const auto& p : c.planners) planners.push_back(p.name);
  EXPECT_EQ(planners, (std::vector<std::string>{"aorrtc", "eit-star", "rrt-connect", "rrtx"}));
  EXPECT_EQ(c.budgets, (std::vector<double>{0.001, 0.0001}));
  std::set<std::string> in_experiment;
  for (const auto& w : c.worlds) in_experiment.insert(w.world.name);
  std::set<std::string> in_suite;
  for (const auto& f : toml_files(kSource / "worlds" / "suite", false)) in_suite.insert(f.stem().string());
  EXPECT_EQ(in_experiment, in_suite);
  EXPECT_EQ(c.worlds.size(), in_suite.size());
  EXPECT_LE(experiments::total_runs(c), 5000);  // a few minutes on two cores
}

// The generated worlds are the generator's output, byte for byte.
TEST(WorldSuite, GeneratedWorldsMatchTheirGenerator) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / "replan_world_suite_gen";
  std::filesystem::remove_all(out);
  const std::string cmd = "/usr/bin/python3 '" + (kSource / "scripts" / "generate_suite_worlds.py").string() +
                          "' '" + out.string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto generated = toml_files(out, false);
  EXPECT_GE(generated.size(), 3u);
  for (const auto& g : generated) {
    SCOPED_TRACE(g.filename().string());
    EXPECT_EQ(slurp(g), slurp(kSource / "worlds" / "suite" / g.filename()));
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace replan
