// CPU times and preempted counts in the results database: stored per query and per run, read
// back, reported (a column, and a warning above 1% preempted), merged; a database written
// before they existed still opens, merges and reports. And --realtime recorded with a session.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"
#include "replan/experiments/runner.hpp"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string scratch(const std::string& name) {
  const fs::path p =
      fs::path(::testing::TempDir()) / ("replan_timing_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// One planner x the wall gap x one budget x 4 runs; iteration-bounded, so fast.
ExperimentConfig small_experiment(const std::string& dir) {
  const std::string path = dir + "/exp.toml";
  write_file_atomically(path,
                        "name = \"timing\"\nseed = 3\nruns = 4\nbudgets = [1.0]\nmax_queries = 300\n"
                        "[[planners]]\nname = \"rrt-connect\"\nparams = { max_iterations = 2000 }\n"
                        "[[worlds]]\nworld = \"wall-gap\"\n");
  return load_experiment_file(path);
}

std::int64_t one(const std::string& db, const std::string& sql) {
  ResultsDatabase d = ResultsDatabase::open_existing(db);
  auto s = d.connection().prepare(sql);
  s.step();
  return s.integer(0);
}

void exec(const std::string& db, const std::string& sql) {
  Connection c(db, Connection::Mode::read_write_create);
  c.exec(sql);
}

std::string report_of(const std::string& db, const std::string& out) {
  ReportRequest req;
  req.out_dir = out;
  req.figures = false;
  return read_file(write_report(load_results(db), req).report_md);
}

TEST(TimingRecords, StoredPerQueryAndPerRunAndReported) {
  const std::string dir = scratch("stored");
  const std::string db = dir + "/r.sqlite";
  RunnerOptions o;
  o.realtime =
      "realtime: pinned to CPU 1; SCHED_FIFO priority 50: no (Operation not permitted); mlockall: yes";
  const RunnerResult ran = run_experiment(small_experiment(dir), db, o);
  EXPECT_EQ(ran.ran, 4);
  EXPECT_GT(ran.queries, 0);
  EXPECT_EQ(one(db, "SELECT COUNT(*) FROM query_cpu"), one(db, "SELECT COUNT(*) FROM queries"));
  EXPECT_EQ(one(db, "SELECT COUNT(*) FROM run_timing"), 4);
  EXPECT_EQ(one(db, "SELECT COUNT(*) FROM query_cpu WHERE cpu_time < 0"), 0);

  const Results r = load_results(db);
  EXPECT_EQ(r.timed_queries, r.total_queries);
  EXPECT_EQ(r.preempted_queries, ran.preempted_queries);
  ASSERT_EQ(r.sessions.size(), 1u);
  EXPECT_EQ(r.sessions[0].realtime, o.realtime);
  for (const auto& run : r.runs) EXPECT_TRUE(run.preempted.has_value());

  // Every query preempted: the warning heads the report, with the count.
  exec(db, "UPDATE run_timing SET preempted = (SELECT queries FROM runs WHERE runs.id = run_timing.run_id)");
  const std::string loaded = report_of(db, dir + "/loaded");
  EXPECT_THAT(loaded, HasSubstr("**Warning: the timing results are unreliable.** " +
                                std::to_string(r.total_queries) + " of " + std::to_string(r.total_queries)));
  EXPECT_LT(loaded.find("Warning: the timing"), loaded.find("- Results database"));
  EXPECT_THAT(loaded, HasSubstr("| preempted queries | " + std::to_string(r.total_queries) + " (100%) |"));
  EXPECT_THAT(loaded, HasSubstr("--realtime: " + o.realtime));
  // None preempted: no warning, the column says 0.
  exec(db, "UPDATE run_timing SET preempted = 0");
  const std::string idle = report_of(db, dir + "/idle");
  EXPECT_THAT(idle, Not(HasSubstr("Warning: the timing")));
  EXPECT_THAT(idle, HasSubstr("| preempted queries | 0 (0%) |"));
}

TEST(TimingRecords, WarningOnlyAboveOnePercent) {
  Results r;
  r.timed_queries = 1000;
  r.preempted_queries = 10;  // exactly 1%
  EXPECT_EQ(preemption_warning(r), "");
  r.preempted_queries = 11;
  EXPECT_THAT(preemption_warning(r), HasSubstr("11 of 1000 queries (1.1%) were preempted"));
  EXPECT_THAT(preemption_warning(r), HasSubstr("--realtime"));
  r.timed_queries = 0;  // nothing recorded (an older database): nothing to warn about
  EXPECT_EQ(preemption_warning(r), "");
}

TEST(TimingRecords, OlderDatabaseWithoutThemOpensMergesAndReports) {
  const std::string dir = scratch("older");
  const std::string old_db = dir + "/old.sqlite";
  const ExperimentConfig c = small_experiment(dir);
  run_experiment(c, old_db, {});
  // As written before CPU times and --realtime were recorded.
  exec(old_db, "DROP TABLE query_cpu; DROP TABLE run_timing; DROP TABLE session_realtime;");
  const Results r = load_results(old_db);
  EXPECT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.timed_queries, 0);
  for (const auto& run : r.runs) EXPECT_FALSE(run.preempted.has_value());
  const std::string report = report_of(old_db, dir + "/out");
  EXPECT_THAT(report, HasSubstr("| preempted queries | n/a |"));
  EXPECT_THAT(report, Not(HasSubstr("Warning: the timing")));

  // Merged into a new database: its runs arrive without timing rows, and it reports.
  ResultsDatabase merged = ResultsDatabase::create(dir + "/merged.sqlite");
  std::int64_t skipped = 0;
  EXPECT_EQ(merged.merge_from(old_db, skipped), 4);
  EXPECT_EQ(one(dir + "/merged.sqlite", "SELECT COUNT(*) FROM run_timing"), 0);
  EXPECT_EQ(load_results(dir + "/merged.sqlite").runs.size(), 4u);

  // Resuming into the older file adds the tables; a new database's rows merge with their data.
  const std::string new_db = dir + "/new.sqlite";
  RunnerOptions o;
  o.realtime = "realtime: pinned to CPU 0; SCHED_FIFO priority 50: yes; mlockall: yes";
  run_experiment(c, new_db, o);
  ResultsDatabase both = ResultsDatabase::create(dir + "/both.sqlite");
  EXPECT_EQ(both.merge_from(new_db, skipped), 4);
  EXPECT_EQ(one(dir + "/both.sqlite", "SELECT COUNT(*) FROM run_timing"), 4);
  EXPECT_EQ(one(dir + "/both.sqlite", "SELECT COUNT(*) FROM query_cpu"),
            one(dir + "/both.sqlite", "SELECT COUNT(*) FROM queries"));
  EXPECT_EQ(load_results(dir + "/both.sqlite").sessions.at(0).realtime, o.realtime);
  {
    ResultsDatabase reopened = ResultsDatabase::open_for(old_db, c);  // creates the missing tables
  }
  EXPECT_EQ(one(old_db, "SELECT COUNT(*) FROM run_timing"), 0);
  EXPECT_EQ(load_results(old_db).timed_queries, 0);
}

TEST(TimingRecords, ExperimentRunRealtimeRecordsWhatItGot) {
  const std::string dir = scratch("cli");
  small_experiment(dir);
  const auto r = testing_cli::run_cli_stderr("experiment run '" + dir + "/exp.toml' --db '" + dir +
                                             "/r.sqlite' --realtime --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("realtime: ")) << r.out;
  const Results res = load_results(dir + "/r.sqlite");
  ASSERT_EQ(res.sessions.size(), 1u);
  EXPECT_THAT(res.sessions[0].realtime, HasSubstr("SCHED_FIFO priority 50: "));
  EXPECT_THAT(r.out, HasSubstr(res.sessions[0].realtime));
}

}  // namespace
}  // namespace replan::experiments
