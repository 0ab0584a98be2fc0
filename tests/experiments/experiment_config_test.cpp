// Experiment files: defaults, planner and world resolution, and errors that name the file,
// the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/error.hpp"
#include "replan/core/random.hpp"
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
  EXPECT_EQ(total_runs(c), 100);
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
  const RunIndex index(c);
  ASSERT_EQ(index.size(), 36);
  std::vector<RunKey> runs;
  for (std::int64_t i = 0; i < index.size(); ++i) runs.push_back(index.key(i));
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
  EXPECT_EQ(
      error_of(std::string("budgetz = [0.1]\n") + kMinimal),
      "experiment file 'exp.toml': line 1: key 'budgetz': unknown key (known: budgets, description, "
      "max_queries, max_total_runs, name, planners, report, robot_speed, runs, seed, sensor_range, tau, "
      "worlds)");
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
  const RunIndex index(parse(kMinimal));
  std::vector<int> owner(static_cast<std::size_t>(index.size()), 0);
  for (int k = 1; k <= 3; ++k)
    for (std::int64_t id = 0; id < index.size(); ++id)
      if (in_shard(index.key(id), {k, 3})) ++owner[static_cast<std::size_t>(id)];
  for (const int o : owner) EXPECT_EQ(o, 1);
}

// An experiment of more runs than kDefaultMaxTotalRuns is refused unless the file allows it;
// then the runs are still never listed: RunIndex computes any run's key from its id.
TEST(ExperimentConfig, RunCountIsLimitedUnlessTheFileAllowsIt) {
  const std::string big = R"toml(
runs = 10000000
budgets = [0.1, 0.2, 0.3]
[[planners]]
name = "rrt-connect"
[[worlds]]
world = "random-rectangles"
seeds = { first = 1, count = 1000 }
)toml";
  EXPECT_EQ(
      error_of(big),
      "experiment file 'exp.toml': key 'max_total_runs': the experiment has 30000000000 runs (3 budgets x "
      "1000 worlds' runs x 1 planners), more than the limit of 10000000 (the default): if that is "
      "intended, state max_total_runs = 30000000000");
  EXPECT_THAT(error_of("max_total_runs = 29999999999\n" + big),
              HasSubstr("line 1: key 'max_total_runs': the experiment has 30000000000 runs"));
  const ExperimentConfig c = parse("max_total_runs = 30000000000\n" + big);
  const RunIndex index(c);
  ASSERT_EQ(index.size(), 30'000'000'000);
  EXPECT_EQ(total_runs(c), 30'000'000'000);
  const RunKey last = index.key(index.size() - 1);
  EXPECT_EQ(last.budget, 2);
  EXPECT_EQ(last.world, 999);
  EXPECT_EQ(last.run, 9'999'999);
  EXPECT_EQ(last.planner, 0);
  EXPECT_EQ(last.seed, derive_seed(1, 9'999'999));
  const RunKey mid = index.key(10'000'000'000 + 3 * 10'000'000 + 17);  // budget 1, world 3, run 17
  EXPECT_EQ(mid.budget, 1);
  EXPECT_EQ(mid.world, 3);
  EXPECT_EQ(mid.run, 17);
  EXPECT_THROW((void)index.key(index.size()), std::out_of_range);
  EXPECT_THROW((void)index.key(-1), std::out_of_range);
  // A configuration built in code (the Python module) meets the same limit, and a count that
  // int64 cannot hold is an error, not a wrap.
  ExperimentConfig code = c;
  code.max_total_runs = kDefaultMaxTotalRuns;
  EXPECT_THROW(RunIndex{code}, Error);
  code.max_total_runs = std::numeric_limits<std::int64_t>::max();
  code.planners.resize(kMaxPlanners, code.planners.front());
  code.budgets.resize(kMaxBudgets, 1.0);
  code.worlds.resize(5000, code.worlds.front());
  for (auto& w : code.worlds) w.runs = std::numeric_limits<int>::max();
  EXPECT_THAT([&] { (void)total_runs(code); },
              testing::ThrowsMessage<Error>(HasSubstr("more runs than int64 can count")));
}

// RunIndex numbers the runs budget, world, run index, planner, as nested loops would, also when
// worlds have different run counts.
TEST(ExperimentConfig, RunIndexMatchesTheNestedLoops) {
  const ExperimentConfig c = parse(R"toml(
seed = 5
runs = 3
budgets = [0.1, 0.2]
[[planners]]
name = "rrt-connect"
[[planners]]
name = "rrt-star"
[[planners]]
name = "aorrtc"
[[worlds]]
world = "wall-gap"
[[worlds]]
world = "random-rectangles"
seeds = [4, 9]
runs = 1
[[worlds]]
world = "double-enclosure"
runs = 4
)toml");
  const RunIndex index(c);
  std::int64_t id = 0;
  for (int b = 0; b < 2; ++b)
    for (int w = 0; w < 4; ++w)
      for (int k = 0; k < c.worlds[static_cast<std::size_t>(w)].runs; ++k)
        for (int p = 0; p < 3; ++p, ++id) {
          const RunKey key = index.key(id);
          EXPECT_EQ(key.id, id);
          EXPECT_EQ(key.budget, b) << id;
          EXPECT_EQ(key.world, w) << id;
          EXPECT_EQ(key.run, k) << id;
          EXPECT_EQ(key.planner, p) << id;
          EXPECT_EQ(key.seed, derive_seed(5, static_cast<std::uint64_t>(k))) << id;
        }
  EXPECT_EQ(index.size(), id);
  EXPECT_EQ(id, 2 * (3 + 1 + 1 + 4) * 3);
}

TEST(ExperimentConfig, SizesAndBudgetsAreBounded) {
  EXPECT_EQ(error_of("budgets = [3601]\n" + std::string(kMinimal)),
            "experiment file 'exp.toml': line 1: key 'budgets[0]': must be at most 3600");
  std::string many = "budgets = [";
  for (int i = 1; i <= 1001; ++i) many += std::to_string(i) + "e-6, ";
  EXPECT_EQ(error_of(many + "]\n" + kMinimal),
            "experiment file 'exp.toml': line 1: key 'budgets': more than 1000 budgets");
  EXPECT_THAT(error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"random-rectangles\"\n"
                       "seeds = { first = 1, count = 100001 }\n"),
              HasSubstr("line 5: key 'worlds[0].seeds.count': must be in [1, 100000]"));
  EXPECT_THAT(error_of("sensor_range = 1e300\n" + std::string(kMinimal)),
              HasSubstr("line 1: key 'sensor_range': must be in [1e-06, 1e+07]"));
  EXPECT_THAT(error_of("robot_speed = 1e-300\n" + std::string(kMinimal)),
              HasSubstr("line 1: key 'robot_speed': must be in [1e-06, 1e+06]"));
}

// A caller may lower the world limit (the fuzz target does); it never rises above kMaxWorlds.
TEST(ExperimentConfig, WorldLimitCanBeLowered) {
  const std::string text =
      "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"random-rectangles\"\n"
      "seeds = { first = 1, count = 3 }\n[[worlds]]\nworld = \"wall-gap\"\n";
  EXPECT_EQ(parse_experiment_toml_with_world_limit(text, "exp.toml", "", 4).worlds.size(), 4u);
  try {
    parse_experiment_toml_with_world_limit(text, "exp.toml", "", 3);
    FAIL() << "four worlds accepted with a limit of three";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'worlds[1].world': more than 3 worlds in the experiment"));
  }
  try {
    parse_experiment_toml_with_world_limit(text, "exp.toml", "", 2);
    FAIL() << "three seeds accepted with a limit of two";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'worlds[0].seeds.count': must be in [1, 2]"));
  }
  const std::string huge =
      "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"random-rectangles\"\n"
      "seeds = { first = 1, count = 100001 }\n";
  try {
    parse_experiment_toml_with_world_limit(huge, "exp.toml", "", kMaxWorlds * 2);
    FAIL() << "the limit rose above kMaxWorlds";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be in [1, 100000]"));
  }
}

// Every message is one line: keys and names from the file are echoed through printable().
TEST(ExperimentConfig, ErrorsStayOnOneLine) {
  const std::string message = error_of("\"a\\nb\" = 1\n" + std::string(kMinimal));
  EXPECT_THAT(message,
              testing::StartsWith("experiment file 'exp.toml': line 1: key 'a\\nb': unknown key (known: "));
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string text :
       {"[[planners]]\nname = \"rrt\\nconnect\"\n[[worlds]]\nworld = \"wall-gap\"\n",
        "[[planners]]\nname = \"rrt-connect\"\nparams = { \"x\\ny\" = 1 }\n[[worlds]]\nworld = "
        "\"wall-gap\"\n",
        "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"wall\\ngap\"\n",
        "[[planners]]\nname = \"rrt-connect\"\nlabel = \"a\\u0001b\"\n[[planners]]\nname = \"rrt-star\"\n"
        "label = \"a\\u0001b\"\n[[worlds]]\nworld = \"wall-gap\"\n",
        "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"wall-gap\"\n[worlds.\"k\\r\"]\n"}) {
    const std::string m = error_of(text);
    EXPECT_THAT(m, testing::StartsWith("experiment file 'exp.toml': line ")) << m;
    EXPECT_EQ(m.find_first_of("\n\r\x01"), std::string::npos) << m;
  }
}

// A world named in an experiment file is read like any world file: no device, no FIFO.
TEST(ExperimentConfig, WorldsThatAreDevicesOrFifosAreRefused) {
  const std::string fifo = ::testing::TempDir() + "replan_experiment_config_test_fifo.toml";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& world : {std::string("/dev/zero"), fifo})
    EXPECT_THAT(error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"" + world + "\"\n"),
                HasSubstr("line 4: key 'worlds[0].world': cannot read '" + world + "': not a regular file"));
  std::filesystem::remove(fifo);
  // A path too long to look up is an unknown world, not a std::filesystem exception.
  EXPECT_THAT(error_of("[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"" +
                       std::string(5000, 'w') + ".toml\"\n"),
              HasSubstr("line 4: key 'worlds[0].world': unknown world 'www"));
  // And a deep key in an experiment file is refused before toml++ recurses on it.
  std::string deep = "a";
  for (int i = 0; i < 50000; ++i) deep += ".a";
  EXPECT_EQ(error_of(deep + " = 1\n"),
            "experiment file 'exp.toml': line 1: a dotted key of more than 64 parts");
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
      EXPECT_EQ(total_runs(c), 6 * 42 * 100);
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
    if (stem == "suite") {  // the world suite (more in environments/world_suite_test.cpp)
      EXPECT_EQ(c.planners.size(), 4u);
      EXPECT_EQ(c.budgets, (std::vector<double>{1e-3, 1e-4}));
    }
  }
  EXPECT_EQ(files, 11);
}

}  // namespace
}  // namespace replan::experiments
