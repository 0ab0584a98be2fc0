// Experiment files: defaults, planner and world resolution, and errors that name the file,
// the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/config.hpp"

namespace replan::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

ExperimentConfig parse(const std::string& text) { return parse_experiment_toml(text, "exp.toml", ""); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kMinimal = R"toml(
[[planners]]
name = "rrt-connect"
[[worlds]]
world = "wall-gap"
)toml";

TEST(ExperimentConfig, DefaultsFillWhatTheFileDoesNotState) {
  const ExperimentConfig c = parse(kMinimal);
  EXPECT_EQ(c.name, "exp");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.runs, 100);
  EXPECT_EQ(c.budgets, std::vector<double>{0.001});
  EXPECT_EQ(c.options.max_queries, 1000);
  EXPECT_TRUE(std::isinf(c.options.tau));
  ASSERT_EQ(c.planners.size(), 1u);
  EXPECT_EQ(c.planners[0].label, "RRT-Connect");
  EXPECT_EQ(c.planners[0].params.at("range"), 0.3);  // resolved defaults
  ASSERT_EQ(c.worlds.size(), 1u);
  EXPECT_EQ(c.worlds[0].runs, 100);
  EXPECT_EQ(enumerate_runs(c).size(), 100u);
}

TEST(ExperimentConfig, PlannersByCommandLineOrDisplayNameWorldsBySeedRange) {
  const ExperimentConfig c = parse(R"toml(
seed = 7
runs = 3
budgets = [0.01, 0.002]
tau = 2.5
[[planners]]
name = "RRT-Connect (smoothed)"
params = { range = 0.2, max_iterations = 50 }
[[planners]]
name = "rrt-connect"
label = "plain"
[[worlds]]
world = "random-rectangles"
seeds = { first = 4, count = 3 }
representative = 5
runs = 2
[[worlds]]
world = "double-enclosure"
)toml");
  EXPECT_EQ(c.planners[0].name, "rrt-connect-smoothed");
  EXPECT_EQ(c.planners[0].params.at("range"), 0.2);
  EXPECT_EQ(c.planners[1].label, "plain");
  ASSERT_EQ(c.worlds.size(), 4u);
  EXPECT_EQ(c.worlds[0].label, "random-rectangles #4");
  EXPECT_EQ(c.worlds[2].world_seed, 6u);
  EXPECT_EQ(c.worlds[0].set, "random-rectangles #4-#6");
  EXPECT_TRUE(c.worlds[1].representative);
  EXPECT_FALSE(c.worlds[0].representative);
  EXPECT_EQ(c.worlds[0].runs, 2);
  EXPECT_EQ(c.worlds[3].runs, 3);
  EXPECT_EQ(c.options.tau, 2.5);
  // 2 budgets x (3 worlds x 2 runs + 1 world x 3 runs) x 2 planners.
  const auto runs = enumerate_runs(c);
  ASSERT_EQ(runs.size(), 36u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].id, static_cast<std::int64_t>(i));
  // Run k has the same seed for every planner, world and budget: derive_seed(master, k).
  EXPECT_EQ(runs[0].seed, runs[1].seed);
  EXPECT_EQ(runs[0].seed, derive_seed(7, 0));
  EXPECT_EQ(runs[2].seed, derive_seed(7, 1));
}

TEST(ExperimentConfig, HashIdentifiesWhatRunsProduce) {
  const ExperimentConfig a = parse(kMinimal);
  ExperimentConfig b = parse(std::string("description = \"other words\"\n") + kMinimal);
  EXPECT_EQ(config_hash(a), config_hash(b));  // description is not part of the identity
  const ExperimentConfig c = parse(std::string("seed = 2\n") + kMinimal);
  EXPECT_NE(config_hash(a), config_hash(c));
  EXPECT_EQ(resolved_config_json(a).at("config_hash"), config_hash(a));
}

TEST(ExperimentConfig, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(std::string("budgetz = [0.1]\n") + kMinimal),
            "experiment file 'exp.toml': line 1: key 'budgetz': unknown key (known: budgets, description, "
            "max_queries, name, planners, report, robot_speed, runs, seed, sensor_range, tau, worlds)");
  EXPECT_EQ(error_of(std::string("runs = \"many\"\n") + kMinimal),
            "experiment file 'exp.toml': line 1: key 'runs': must be an integer");
  EXPECT_EQ(error_of(std::string("\nbudgets = [0.1, -1]\n") + kMinimal),
            "experiment file 'exp.toml': line 2: key 'budgets[1]': must be a positive number");
  EXPECT_THAT(error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"moon\"\n"),
              MatchesRegex(
                  "experiment file 'exp.toml': line 4: key 'worlds\\[0\\]\\.world': unknown world 'moon'.*"));
  EXPECT_THAT(
      error_of("[[planners]]\nname = \"warp-drive\"\n[[worlds]]\nworld = \"wall-gap\"\n"),
      MatchesRegex("experiment file 'exp.toml': line 2: key 'planners\\[0\\]\\.name': unknown planner "
                   "'warp-drive' \\(available: RRT-Connect \\(rrt-connect\\), .*"));
  EXPECT_THAT(
      error_of(
          "[[planners]]\nname = \"rrt-connect\"\nparams = { speed = 1 }\n[[worlds]]\nworld = \"wall-gap\"\n"),
      HasSubstr("line 3: key 'planners[0].params.speed': planner 'rrt-connect': unknown parameter 'speed'"));
  EXPECT_THAT(error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"wall-gap\"\nsets = 1\n"),
              HasSubstr("line 5: key 'worlds[0].sets': unknown key"));
  EXPECT_THAT(
      error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"wall-gap\"\nseeds = [1, 2]\n"),
      HasSubstr("line 5: key 'worlds[0].seeds': only a random-rectangles world takes seeds"));
  EXPECT_THAT(error_of("runs = 3\n"), HasSubstr("key 'planners': missing"));
  EXPECT_THAT(error_of("runs = [\n"), MatchesRegex("experiment file 'exp.toml': line [0-9]+: .*"));
}

TEST(ExperimentConfig, PaperPlannersNotInThisBuildAreRejectedClearly) {
  for (const std::string name : {"EIT*", "RRT*", "AORRTC", "RRT^X", "RRT^X (initial)", "oracle"}) {
    bool in_catalog = false;
    for (const auto& p : planner_catalog())
      in_catalog = in_catalog || p.display_name == name || p.name == name;
    if (in_catalog) {
      EXPECT_NO_THROW(find_planner_by_any_name(name)) << name;
      continue;
    }
    try {
      find_planner_by_any_name(name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(),
                  HasSubstr("planner '" + name + "' is not available in this build yet (available: "))
          << name;
      EXPECT_THAT(e.what(), HasSubstr("RRT-Connect (rrt-connect)")) << name;
    }
  }
}

TEST(ExperimentConfig, ShardsPartitionTheRuns) {
  EXPECT_EQ(parse_shard("3/10").index, 3);
  EXPECT_EQ(parse_shard("3/10").count, 10);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/2/3"})
    EXPECT_THROW(parse_shard(bad), Error) << bad;
  const auto runs = enumerate_runs(parse(kMinimal));
  std::vector<int> owner(runs.size(), 0);
  for (int k = 1; k <= 3; ++k)
    for (const auto& r : runs)
      if (in_shard(r, {k, 3})) ++owner[static_cast<std::size_t>(r.id)];
  for (const int o : owner) EXPECT_EQ(o, 1);
}

}  // namespace
}  // namespace replan::experiments

namespace replan::experiments {
namespace {

// Every shipped experiment file is valid once its planners exist: planners not in this build
// are stood in for by RRT-Connect under the paper's label.
TEST(ExperimentConfig, ShippedExperimentFilesAreValid) {
  const std::filesystem::path dir = std::filesystem::path(REPLAN_SOURCE_DIR) / "experiments";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (const std::string name : {"RRT*", "EIT*", "AORRTC", "RRT^X", "RRT^X (initial)"}) {
      bool in_catalog = false;
      for (const auto& p : planner_catalog()) in_catalog = in_catalog || p.display_name == name;
      const std::string line = "name = \"" + name + "\"\n";
      if (in_catalog) continue;
      for (auto at = text.find(line); at != std::string::npos; at = text.find(line))
        text.replace(at, line.size(), "name = \"rrt-connect\"\nlabel = \"" + name + "\"\n");
    }
    const ExperimentConfig c = parse_experiment_toml(text, entry.path().string(), dir.string());
    EXPECT_FALSE(c.planners.empty()) << entry.path();
    const std::string stem = entry.path().stem().string();
    if (stem == "paper-1-diverse-100ms") {
      EXPECT_EQ(c.planners.size(), 6u);
      EXPECT_EQ(c.worlds.size(), 42u);
      EXPECT_EQ(c.budgets, std::vector<double>{0.1});
      EXPECT_EQ(enumerate_runs(c).size(), 6u * 42u * 100u);
    }
    if (stem == "paper-2-representative-50ms") {
      EXPECT_EQ(c.worlds.size(), 3u);
      EXPECT_EQ(c.budgets, std::vector<double>{0.05});
    }
    if (stem == "paper-3-budgets") {
      EXPECT_EQ(c.worlds.size(), 100u);
      EXPECT_EQ(c.runs, 10);
      EXPECT_EQ(c.budgets, (std::vector<double>{0.01, 0.05, 0.1}));
    }
    if (stem == "fast-1ms-1-diverse") {
      EXPECT_EQ(c.budgets, std::vector<double>{0.001});
    }
    if (stem == "fast-0.1ms-3-budgets") {
      EXPECT_EQ(c.budgets, (std::vector<double>{1e-5, 5e-5, 1e-4}));
    }
  }
  EXPECT_EQ(files, 10);
}

}  // namespace
}  // namespace replan::experiments
