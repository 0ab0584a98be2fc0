// Arm experiments: runs found by index in the order the experiment has always run them, no
// list of every run held, and shards started at once into one database.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "replan/experiments/arm_experiment.hpp"
#include "replan/experiments/sqlite.hpp"

namespace replan {
namespace {

using testing::HasSubstr;
using testing::Not;

const std::string kData = std::string(REPLAN_SOURCE_DIR) + "/tests/data/";

// The order runs were listed in, one key per run, before they were found by index.
std::vector<ArmRunKey> listed_runs(const ArmExperimentConfig& c) {
  std::vector<ArmRunKey> out;
  for (std::size_t s = 0; s < c.scenarios.size(); ++s)
    for (std::size_t b = 0; b < c.budgets.size(); ++b)
      for (int k = 0; k < c.seeds; ++k)
        for (std::size_t p = 0; p < c.planners.size(); ++p)
          out.push_back({s, p, b, c.first_seed + static_cast<std::uint64_t>(k)});
  return out;
}

void expect_index_lists(const ArmExperimentConfig& c) {
  const ArmRunIndex index(c);
  const std::vector<ArmRunKey> listed = listed_runs(c);
  ASSERT_EQ(index.size(), listed.size());
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const ArmRunKey k = index.key(i);
    EXPECT_EQ(k.scenario, listed[i].scenario) << i;
    EXPECT_EQ(k.budget, listed[i].budget) << i;
    EXPECT_EQ(k.seed, listed[i].seed) << i;
    EXPECT_EQ(k.planner, listed[i].planner) << i;
  }
  EXPECT_THROW(index.key(listed.size()), std::out_of_range);
}

TEST(ArmExperiment, RunIndexGivesTheListedOrder) {
  expect_index_lists(load_arm_experiment(kData + "arm_experiment_tiny.toml"));
  ArmExperimentConfig c;  // every count distinct and > 1: a swapped pair of loops shows
  c.scenarios = {"a", "b", "c"};
  c.budgets = {0.1, 0.2, 0.3, 0.4};
  c.planners.resize(5);
  c.seeds = 7;
  c.first_seed = 11;
  expect_index_lists(c);
  c.seeds = 1;
  c.budgets = {0.1};
  expect_index_lists(c);
}

TEST(ArmExperiment, RunIndexOfTheLargestExperimentIsArithmetic) {
  ArmExperimentConfig c;
  c.scenarios = {"a", "b"};
  c.budgets = {0.1, 0.2};
  c.planners.resize(5);
  c.seeds = 1000000;
  c.first_seed = 3;
  const ArmRunIndex index(c);
  ASSERT_EQ(index.size(), 20000000u);
  const ArmRunKey last = index.key(index.size() - 1);
  EXPECT_EQ(last.scenario, 1u);
  EXPECT_EQ(last.budget, 1u);
  EXPECT_EQ(last.seed, 3u + 999999u);
  EXPECT_EQ(last.planner, 4u);
  const ArmRunKey k = index.key(((1 * 2 + 0) * 1000000 + 123456) * 5 + 2);
  EXPECT_EQ(k.scenario, 1u);
  EXPECT_EQ(k.budget, 0u);
  EXPECT_EQ(k.seed, 3u + 123456u);
  EXPECT_EQ(k.planner, 2u);
}

// An experiment of the largest size allowed (ten million runs) starts, and resumes, without
// a key per run in memory: with one, its peak was over 500 MB.
TEST(ArmExperiment, ALargeExperimentStartsWithoutListingItsRuns) {
  if (!testing_cli::kMeasuresMemory) GTEST_SKIP() << "peak memory under AddressSanitizer";
  const auto dir = testing_cli::scratch_dir();
  std::filesystem::remove(dir / "big.db");
  {
    std::ofstream f(dir / "big.toml");
    f << "scenarios = [\"box-crossing\"]\nseeds = { count = 1000000 }\n";
    for (int p = 0; p < 10; ++p) f << "[[planners]]\nname = \"aorrtc\"\nlabel = \"p" << p << "\"\n";
  }
  const std::string args = "arm experiment '" + (dir / "big.toml").string() +
                           "' --max-runs 0 --quiet --db '" + (dir / "big.db").string() + "' --report '" +
                           (dir / "big.md").string() + "'";
  const testing_cli::CliPeak r = testing_cli::run_cli_peak_rss(args);
  ASSERT_EQ(r.status, 0);
  EXPECT_LT(r.max_rss_kib, 200 * 1024) << "peak resident set " << r.max_rss_kib << " KiB";
  const auto out = testing_cli::run_cli(args);
  EXPECT_THAT(out.out, HasSubstr("0 runs now, 0 already in the database, 10000000 left, of 10000000"));
  std::filesystem::remove_all(dir);
}

// Shards started at the same moment on one new database all finish, and together store
// every run once: one experiment row, one session per shard.
TEST(ArmExperiment, ShardsStartingTogetherOnANewFileStoreEveryRunOnce) {
  const auto dir = testing_cli::scratch_dir();
  const std::string experiment = kData + "arm_experiment_tiny.toml";
  const std::size_t runs = ArmRunIndex(load_arm_experiment(experiment)).size();
  constexpr int kShards = 4;
  for (int attempt = 0; attempt < 10; ++attempt) {
    const std::string db = (dir / ("r" + std::to_string(attempt) + ".db")).string();
    std::vector<std::string> shards;
    for (int k = 1; k <= kShards; ++k)
      shards.push_back("arm experiment '" + experiment + "' --db '" + db + "' --report '" + db + "." +
                       std::to_string(k) + ".md' --shard " + std::to_string(k) + "/" +
                       std::to_string(kShards) + " --quiet");
    for (const testing_cli::CliResult& r : testing_cli::run_cli_at_once(shards)) {
      EXPECT_EQ(r.status, 0) << "attempt " << attempt << ": " << r.out;
      EXPECT_THAT(r.out, Not(HasSubstr("error")));
      EXPECT_THAT(r.out, HasSubstr("2 runs now, 0 already in the database, 0 left, of 2"));
    }
    experiments::Connection c(db, experiments::Connection::Mode::read_only);
    experiments::Statement q(c,
                             "SELECT COUNT(*), COUNT(DISTINCT scenario || '/' || label || '/' || seed), "
                             "(SELECT COUNT(*) FROM sessions), (SELECT COUNT(DISTINCT shard) FROM sessions), "
                             "(SELECT COUNT(*) FROM arm_experiment) FROM arm_runs");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.integer(0), static_cast<std::int64_t>(runs)) << "attempt " << attempt;
    EXPECT_EQ(q.integer(1), static_cast<std::int64_t>(runs));
    EXPECT_EQ(q.integer(2), kShards);
    EXPECT_EQ(q.integer(3), kShards);
    EXPECT_EQ(q.integer(4), 1);
  }
  // Run again whole, the database lacks nothing.
  const auto again =
      testing_cli::run_cli("arm experiment '" + experiment + "' --quiet --db '" + (dir / "r0.db").string() +
                           "' --report '" + (dir / "r0.md").string() + "'");
  EXPECT_EQ(again.status, 0);
  EXPECT_THAT(again.out, HasSubstr("0 runs now, 8 already in the database, 0 left, of 8"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan
