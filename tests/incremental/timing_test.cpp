// Trustworthy timing: each query's thread CPU time beside its wall time, the preempted
// classification, its counts through the summary and JSON, and `--realtime` through the CLI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/incremental/realtime.hpp"
#include "replan/incremental/records_json.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/incremental/summary.hpp"

namespace replan {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

// An empty world: a straight path solves every query, so a run is a few queries long.
World open_world() {
  World w;
  w.name = "open";
  w.start = {-0.5, 0.0};
  w.goal = {0.5, 0.0};
  w.sensor_range = 0.2;
  return w;
}

// Answers every query with the straight path, after spending its budget either asleep (the
// thread waits, as when the machine preempts it) or computing.
class FakePlanner : public QueryPlanner2D {
 public:
  explicit FakePlanner(bool sleep) : sleep_(sleep) {}
  PlanResult<2> solve(const Problem<2>& problem, const SensedView&, const Deadline& deadline, Rng&) override {
    if (sleep_) {
      std::this_thread::sleep_until(deadline.end());
    } else {
      volatile std::uint64_t spin = 0;
      while (!deadline.expired()) spin = spin + 1;
    }
    PlanResult<2> r;
    r.status = PlanStatus::solved;
    r.path = {problem.start, problem.goal};
    r.cost = distance(problem.start, problem.goal);
    return r;
  }

 private:
  bool sleep_;
};

SimulationOptions options() {
  SimulationOptions o;
  o.budget = 0.004;
  return o;
}

TEST(Preempted, Classification) {
  EXPECT_TRUE(is_preempted(0.0021, 0.0010, 0.002));   // waited 1.1 ms of a 2 ms budget
  EXPECT_FALSE(is_preempted(0.0019, 0.0010, 0.002));  // waited 0.9 ms
  EXPECT_FALSE(is_preempted(0.002, 0.002, 0.002));
}

TEST(Preempted, SleepingPlannerIsPreempted) {
  FakePlanner planner(true);
  const RunRecord run = simulate_run(open_world(), planner, options(), 1);
  ASSERT_TRUE(run.success);
  ASSERT_GT(run.queries, 1);
  EXPECT_EQ(run.preempted, run.queries);
  for (const auto& q : run.query_records) {
    EXPECT_GE(q.planning_time, options().budget);
    EXPECT_LT(q.cpu_time, 0.5 * options().budget) << "a sleeping thread uses (almost) no CPU";
  }
}

// SCHED_FIFO for the calling thread while in scope, when the privileges allow: no ordinary
// process then takes its core, so a computing planner is never preempted.
struct FifoScope {
  int policy = SCHED_OTHER;
  sched_param saved{};
  bool on = false;
  FifoScope() {
    pthread_getschedparam(pthread_self(), &policy, &saved);
    sched_param p{};
    p.sched_priority = kRealtimePriority;
    on = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  ~FifoScope() {
    if (on) pthread_setschedparam(pthread_self(), policy, &saved);
  }
};

TEST(Preempted, SpinningPlannerIsNot) {
  FakePlanner planner(false);
  RunRecord run;
  bool fifo = false;
  {
    const FifoScope scope;
    fifo = scope.on;
    run = simulate_run(open_world(), planner, options(), 1);
  }
  if (fifo) {
    EXPECT_EQ(run.preempted, 0) << "under SCHED_FIFO";
  }
  ASSERT_TRUE(run.success);
  // A loaded machine may still preempt a query now and then (the CPU time then falls short of
  // the wall time); a query computed in full is never counted.
  int computed = 0, preempted = 0;
  for (const auto& q : run.query_records) {
    const bool in_full = q.cpu_time >= 0.9 * q.planning_time;
    computed += in_full ? 1 : 0;
    preempted += is_preempted(q.planning_time, q.cpu_time, options().budget) ? 1 : 0;
    if (in_full) {
      EXPECT_FALSE(is_preempted(q.planning_time, q.cpu_time, options().budget))
          << "wall " << q.planning_time << " s, CPU " << q.cpu_time << " s";
    }
  }
  EXPECT_EQ(preempted, run.preempted);
  if (!fifo && computed == 0) GTEST_SKIP() << "no SCHED_FIFO, and the loaded core preempted every query";
}

TEST(Preempted, CountsReachTheSummaryAndTheJson) {
  FakePlanner sleeper(true), spinner(false);
  std::vector<RunRecord> runs{simulate_run(open_world(), sleeper, options(), 1),
                              simulate_run(open_world(), spinner, options(), 2)};
  const Summary s = summarize(runs);
  EXPECT_EQ(s.preempted_queries, runs[0].preempted + runs[1].preempted);
  EXPECT_DOUBLE_EQ(s.preempted_fraction, static_cast<double>(s.preempted_queries) / s.total_queries);
  EXPECT_GE(s.preempted_fraction, 0.4);

  RunSetConfig c;
  c.world = open_world();
  c.world_source = "open.toml";
  c.planner = "rrt-connect";
  c.options = options();
  c.runs = 2;
  c.realtime = "realtime: pinned to CPU 1; SCHED_FIFO priority 50: yes; mlockall: yes";
  const nlohmann::json j = summary_json(c, s);
  EXPECT_EQ(j["preempted_queries"], s.preempted_queries);
  EXPECT_DOUBLE_EQ(j["preempted_fraction"].get<double>(), s.preempted_fraction);
  EXPECT_EQ(j["config"]["realtime"], c.realtime);
  c.realtime.clear();
  EXPECT_TRUE(config_json(c)["realtime"].is_null());

  // The trace keeps every query's CPU time and every run's count, and reads them back.
  const std::string path =
      ::testing::TempDir() + "/replan_timing_trace_" + std::to_string(::getpid()) + ".json";
  write_file_atomically(path, trace_json(c, runs).dump());
  const Trace t = read_trace(path);
  ASSERT_EQ(t.runs.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(t.runs[k].preempted, runs[k].preempted);
    ASSERT_EQ(t.runs[k].query_records.size(), runs[k].query_records.size());
    for (std::size_t i = 0; i < runs[k].query_records.size(); ++i)
      EXPECT_DOUBLE_EQ(t.runs[k].query_records[i].cpu_time, runs[k].query_records[i].cpu_time);
  }
  // An older trace, without the new fields, still reads (as none preempted).
  nlohmann::json old = trace_json(c, runs);
  for (auto& r : old["runs"]) {
    r.erase("preempted");
    for (auto& q : r["query_records"]) q.erase("cpu_time");
  }
  write_file_atomically(path, old.dump());
  const Trace o = read_trace(path);
  EXPECT_EQ(o.runs[0].preempted, 0);
  EXPECT_EQ(o.runs[0].query_records[0].cpu_time, 0.0);
  std::remove(path.c_str());
}

TEST(Realtime, RefusesMoreJobsThanCpus) {
  const auto cpus = allowed_cpus();
  ASSERT_FALSE(cpus.empty());
  try {
    enable_realtime(static_cast<int>(cpus.size()) + 1, "experiment run");
    FAIL() << "more jobs than CPUs was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--realtime pins each job to its own CPU"));
    EXPECT_THAT(e.what(), HasSubstr("--jobs " + std::to_string(cpus.size() + 1)));
  }
}

// The line --realtime prints: what it got, each part "yes" or "no (why)".
const char* kRealtimeLine =
    "realtime: (pinned to CPU [0-9]+|pinning to CPU [0-9]+: no \\(.*\\)); SCHED_FIFO priority 50: "
    "(yes|no \\(.*\\)); mlockall: (yes|no \\(.*\\))";

std::string realtime_line(const std::string& out) {
  const auto at = out.find("realtime: ");
  if (at == std::string::npos) return "";
  const auto end = out.find('\n', at);
  return out.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(RealtimeCli, RunSaysWhatItGotAndRecordsIt) {
  const std::string summary =
      ::testing::TempDir() + "/replan_realtime_summary_" + std::to_string(::getpid()) + ".json";
  const auto r = testing_cli::run_cli_stderr(
      "run --world wall-gap --planner rrt-connect --runs 2 --realtime --summary '" + summary + "'");
  EXPECT_EQ(r.status, 0) << r.out;
  const std::string line = realtime_line(r.out);
  EXPECT_THAT(line, MatchesRegex(kRealtimeLine)) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(summary));
  EXPECT_EQ(j["config"]["realtime"], line);
  EXPECT_TRUE(j.contains("preempted_queries"));
  std::remove(summary.c_str());
  const auto plain = testing_cli::run_cli("run --world wall-gap --planner rrt-connect --runs 1");
  EXPECT_EQ(plain.status, 0);
  EXPECT_THAT(plain.out, HasSubstr("| preempted "));
}

// Without the privileges (an unprivileged user), --realtime still runs and says what it lacked.
TEST(RealtimeCli, MissingPrivilegesAreReportedNotFatal) {
  if (::geteuid() != 0 || ::access("/usr/bin/setpriv", X_OK) != 0)
    GTEST_SKIP() << "needs root and setpriv to drop to an unprivileged user";
  const auto r = testing_cli::run_shell(
      "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all '" +
      std::string(REPLAN_CLI) + "' run --world wall-gap --planner rrt-connect --realtime 2>&1 >/dev/null");
  if (r.status != 0 && r.out.find("realtime: ") == std::string::npos)
    GTEST_SKIP() << "the binary cannot run as nobody here: " << r.out;
  EXPECT_EQ(r.status, 0) << r.out;
  const std::string line = realtime_line(r.out);
  EXPECT_THAT(line, MatchesRegex(kRealtimeLine)) << r.out;
  EXPECT_THAT(line, HasSubstr("SCHED_FIFO priority 50: no (")) << line;
  EXPECT_THAT(line, HasSubstr("mlockall: no (")) << line;
}

TEST(RealtimeCli, ExperimentRunRefusesMoreJobsThanCpus) {
  const auto n = allowed_cpus().size();
  const auto r = testing_cli::run_cli_stderr("experiment run '" + std::string(REPLAN_SOURCE_DIR) +
                                             "/tests/data/experiment_tiny.toml' --db /nonexistent/x.sqlite "
                                             "--realtime --jobs " +
                                             std::to_string(n + 1));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--realtime pins each job to its own CPU")) << r.out;
}

}  // namespace
}  // namespace replan
