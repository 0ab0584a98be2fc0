// The OMPL bridge (ompl:* planners): every path of every query of incremental runs re-checked
// by the independent exact checker, invalid OMPL paths recorded as failures, set-up time
// recorded, clear errors for unknown names. Without OMPL: the names say how to enable it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_run.hpp"
#include "exact_checker.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/runner.hpp"
#include "replan/incremental/simulation.hpp"

namespace replan {
namespace {

std::string error_of(const std::string& planner) {
  try {
    make_planner(planner, {});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

#ifndef REPLAN_WITH_OMPL

TEST(OmplBridge, BuiltWithoutOmplSaysHowToEnableIt) {
  const std::string e = error_of("ompl:RRTConnect");
  EXPECT_NE(e.find("built without OMPL"), std::string::npos) << e;
  EXPECT_NE(e.find("libompl-dev"), std::string::npos) << e;
  EXPECT_NE(e.find("REPLAN_WITH_OMPL"), std::string::npos) << e;
}

#else

const std::vector<std::string> kOmpl{"ompl:RRTConnect", "ompl:RRTstar", "ompl:InformedRRTstar",
                                     "ompl:RRTXstatic", "ompl:BITstar", "ompl:ABITstar",
                                     "ompl:AITstar"};

SensedView full_view(const World& w) {
  SensedView v(w.bounds);
  v.sense(w.boxes_at(0.0), Disc{{0.0, 0.0}, 100.0});
  return v;
}

// Parameters whose cost OMPL cannot interrupt have ranges that keep it to milliseconds:
// samples_per_batch = 1e6 overran a 1 ms budget by 16.7 s (1e9 never returned), so BIT*,
// ABIT* and AIT* take at most 1000; number_sampling_attempts at most 10000; discrete_resolution
// at least 1e-4. The overruns at the range ends are measured by
// tests/planners/deadline_property_test.cpp.
TEST(OmplBridge, UninterruptibleParametersHaveBoundedRanges) {
  for (const std::string name : {"ompl:BITstar", "ompl:ABITstar", "ompl:AITstar"}) {
    EXPECT_NO_THROW(make_planner(name, {{"samples_per_batch", 1000}})) << name;
    for (const double n : {1001.0, 1e6, 1e9}) {
      try {
        make_planner(name, {{"samples_per_batch", n}});
        ADD_FAILURE() << name << " accepted samples_per_batch = " << n;
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("must be an integer in [1, 1000]"), std::string::npos)
            << e.what();
      }
    }
  }
  for (const std::string name : {"ompl:RRTstar", "ompl:InformedRRTstar", "ompl:RRTXstatic"}) {
    EXPECT_NO_THROW(make_planner(name, {{"number_sampling_attempts", 10000}})) << name;
    EXPECT_THROW(make_planner(name, {{"number_sampling_attempts", 10001}}), Error) << name;
  }
  // OMPL's discrete motion validator at 1e-6 of the space's extent: ~10 ms per motion check.
  EXPECT_NO_THROW(
      make_planner("ompl:RRTConnect", {{"exact_motion_check", 0}, {"discrete_resolution", 1e-4}}));
  EXPECT_THROW(make_planner("ompl:RRTConnect", {{"exact_motion_check", 0}, {"discrete_resolution", 1e-5}}),
               Error);
  // OMPL throws for a resolution of 1 (std::terminate in a query): the range stops below it.
  EXPECT_THROW(make_planner("ompl:RRTConnect", {{"exact_motion_check", 0}, {"discrete_resolution", 1.0}}),
               Error);
  EXPECT_NO_THROW(
      make_planner("ompl:RRTConnect", {{"exact_motion_check", 0}, {"discrete_resolution", 0.99}}));
}

TEST(OmplBridge, CatalogListsEveryPlannerAndRejectsUnknownNames) {
  for (const auto& name : kOmpl) EXPECT_EQ(find_planner(name).name, name);
  const std::string e = error_of("ompl:Foo");
  EXPECT_NE(e.find("unknown OMPL planner 'ompl:Foo'"), std::string::npos) << e;
  for (const auto& name : kOmpl) EXPECT_NE(e.find(name), std::string::npos) << e;
  EXPECT_THROW(make_planner("ompl:RRTstar", {{"goal_bias", 2.0}}), Error);
  EXPECT_THROW(make_planner("ompl:BITstar", {{"range", 0.1}}), Error);  // BIT* has no range
  const auto cli = testing_cli::run_cli("run --world wall-gap --planner ompl:Foo --quiet");
  EXPECT_EQ(cli.status, 2);
}

// Every query of incremental runs on the built-in and random worlds, small budgets: each
// planned path avoids the obstacles sensed for its query, the followed path avoids every
// obstacle, and set-up time is recorded as a part of the planning time.
TEST(OmplBridge, EveryPathOfEveryQueryPassesTheExactChecker) {
  std::vector<World> worlds{wall_gap(), double_enclosure(), random_rectangles(1), random_rectangles(7)};
  // Runs may fail (a timeout when the process is preempted; OMPL's RRT-Connect wanders, so
  // its runs need many queries): only paths are asserted, and that most planners succeed.
  SimulationOptions options;
  options.budget = 0.003;
  options.max_queries = 40;
  int planners_with_successes = 0;
  for (const auto& name : kOmpl) {
    auto planner = make_planner(name, {});
    int successes = 0, checked = 0;
    for (const World& w : worlds) {
      const std::vector<Box2> boxes = w.boxes_at(0.0);
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const RunRecord run = simulate_run(w, *planner, options, seed);
        successes += run.success;
        EXPECT_FALSE(exact::path_hits_boxes(run.global_path, boxes)) << name << " " << w.name;
        for (const QueryRecord& q : run.query_records) {
          EXPECT_NE(q.status, PlanStatus::invalid_path) << name << " " << w.name;
          EXPECT_GT(q.setup_time, 0.0) << name;
          EXPECT_LT(q.setup_time, q.planning_time) << name;
          if (q.status != PlanStatus::solved) continue;
          std::vector<Disc> discs;
          for (int j = q.first_sensed_query; j <= q.index; ++j)
            discs.push_back({run.query_records[static_cast<std::size_t>(j)].start, run.sensor_range});
          ASSERT_GE(q.planned.size(), 2u);
          EXPECT_EQ(q.planned.front(), q.start);
          EXPECT_EQ(q.planned.back(), w.goal);
          EXPECT_FALSE(exact::path_hits_sensed(q.planned, boxes, discs))
              << name << " " << w.name << " query " << q.index;
          ++checked;
        }
      }
    }
    planners_with_successes += successes > 0;
    EXPECT_GE(checked, 8) << name;
  }
  EXPECT_GE(planners_with_successes, 4);
}

// OMPL's own discrete motion validator, set coarse, lets paths jump the wall: replan's check
// rejects them (invalid_path), and the run records the failure.
TEST(OmplBridge, InvalidOmplPathsAreRecordedAsFailures) {
  const World w = wall_gap();
  const SensedView view = full_view(w);
  const Problem<2> problem{EuclideanSpace<2>(w.bounds), w.start, w.goal};
  const ParamValues coarse{{"exact_motion_check", 0}, {"discrete_resolution", 0.9}};
  auto planner = make_planner("ompl:RRTConnect", coarse);
  Rng rng(3);
  const PlanResult<2> r = planner->solve(problem, view, Deadline::in(1.0), rng);
  EXPECT_EQ(r.status, PlanStatus::invalid_path);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_TRUE(exact::path_hits_boxes(r.path, w.boxes_at(0.0)));  // the checker agrees
  EXPECT_TRUE(r.improvements.empty());

  // In a run: the first query in which the wall is sensed plans through it and fails the run.
  World blind = w;
  blind.sensor_range = 1.0;  // the wall is known at once
  SimulationOptions options;
  options.budget = 0.05;
  const RunRecord run = simulate_run(blind, *planner, options, 1);
  EXPECT_FALSE(run.success);
  EXPECT_EQ(run.outcome, RunOutcome::planning_failed);
  ASSERT_FALSE(run.query_records.empty());
  EXPECT_EQ(run.query_records.back().status, PlanStatus::invalid_path);

  // The exact validator on the same query: valid.
  auto exact_planner = make_planner("ompl:RRTConnect", {});
  Rng rng2(3);
  const PlanResult<2> ok = exact_planner->solve(problem, view, Deadline::in(1.0), rng2);
  ASSERT_EQ(ok.status, PlanStatus::solved);
  EXPECT_FALSE(exact::path_hits_boxes(ok.path, w.boxes_at(0.0)));
}

// Seeds: OMPL's generator is reseeded from replan's per query, so a first-solution planner
// repeats its path for the same seed, and another seed gives another path.
TEST(OmplBridge, SameSeedSamePath) {
  const World w = random_rectangles(2);
  const SensedView view = full_view(w);
  const Problem<2> problem{EuclideanSpace<2>(w.bounds), w.start, w.goal};
  auto solve = [&](std::uint64_t seed) {
    auto planner = make_planner("ompl:RRTConnect", {{"range", 0.05}});
    Rng rng(seed);
    return planner->solve(problem, view, Deadline::in(5.0), rng);
  };
  const PlanResult<2> a = solve(11), b = solve(11), c = solve(12);
  ASSERT_TRUE(a.solved() && b.solved() && c.solved());
  EXPECT_EQ(a.path, b.path);
  EXPECT_NE(a.path, c.path);
}

// The anytime planners record their improvements (for convergence curves) and stop at the
// straight-line cost when the straight line is free.
TEST(OmplBridge, AnytimePlannersRecordImprovements) {
  const World w = random_rectangles(1);
  const SensedView view = full_view(w);
  const Problem<2> problem{EuclideanSpace<2>(w.bounds), w.start, w.goal};
  for (const auto& name : kOmpl) {
    auto planner = make_planner(name, {});
    Rng rng(5);
    const PlanResult<2> r = planner->solve(problem, view, Deadline::in(0.05), rng);
    ASSERT_TRUE(r.solved()) << name;
    ASSERT_FALSE(r.improvements.empty()) << name;
    for (std::size_t i = 1; i < r.improvements.size(); ++i)
      EXPECT_LT(r.improvements[i].cost, r.improvements[i - 1].cost) << name;
    EXPECT_NEAR(r.cost, path_length(r.path), 1e-12) << name;
    EXPECT_LE(r.cost, r.improvements.front().cost + 1e-9) << name;
    EXPECT_GT(r.setup_seconds, 0.0) << name;
    EXPECT_LT(r.improvements.front().time, 0.05 + 0.01) << name;
  }
}

TEST(OmplBridge, AnytimePlannerStopsAtTheStraightLine) {
  const SensedView empty;
  const Problem<2> problem{EuclideanSpace<2>(empty.bounds()), {-0.1, -0.1}, {0.1, 0.1}};
  auto planner = make_planner("ompl:RRTstar", {});
  Rng rng(1);
  const Stopwatch watch;
  const PlanResult<2> r = planner->solve(problem, empty, Deadline::in(5.0), rng);
  ASSERT_TRUE(r.solved());
  EXPECT_LT(watch.seconds(), 2.0);
  EXPECT_NEAR(r.cost, distance(problem.start, problem.goal), 1e-9);
}

// In an experiment file: the planner's parameters are recorded, and so is each query's set-up
// time (query_setup), next to its planning time.
TEST(OmplBridge, ExperimentRecordsParametersAndSetUpTimes) {
  const auto dir = testing_cli::scratch_dir();
  const std::string toml = (dir / "ompl.toml").string(), db = (dir / "ompl.sqlite").string();
  std::filesystem::remove(db);
  write_file_atomically(toml,
                        "name = \"ompl\"\nruns = 2\nbudgets = [0.005]\n"
                        "[[planners]]\nname = \"ompl:RRTConnect\"\nparams = { range = 0.2 }\n"
                        "[[planners]]\nname = \"OMPL BITstar\"\n"
                        "[[worlds]]\nworld = \"wall-gap\"\n");
  experiments::run_experiment(experiments::load_experiment_file(toml), db, {});
  auto d = experiments::ResultsDatabase::open_existing(db);
  auto& c = d.connection();
  auto one = [&](const std::string& sql) {
    auto s = c.prepare(sql);
    EXPECT_TRUE(s.step()) << sql;
    return s.real(0);
  };
  EXPECT_EQ(one("SELECT value FROM planner_params WHERE planner_id = 0 AND name = 'range'"), 0.2);
  EXPECT_EQ(one("SELECT value FROM planner_params WHERE planner_id = 1 AND name = 'samples_per_batch'"), 100);
  EXPECT_EQ(one("SELECT value FROM planner_params WHERE planner_id = 1 AND name = 'exact_motion_check'"), 1);
  EXPECT_GT(one("SELECT COUNT(*) FROM queries"), 3);
  EXPECT_EQ(one("SELECT COUNT(*) FROM queries"), one("SELECT COUNT(*) FROM query_setup"));
  EXPECT_EQ(one("SELECT COUNT(*) FROM query_setup s JOIN queries q USING (run_id, idx) "
                "WHERE s.setup_time <= 0 OR s.setup_time >= q.planning_time"),
            0);
}

// The shipped OMPL experiment (experiments/ompl/, apart from the files every build must load).
TEST(OmplBridge, ShippedExperimentFileIsValid) {
  const auto c = experiments::load_experiment_file(std::string(REPLAN_SOURCE_DIR) +
                                                   "/experiments/ompl/vs-ompl-10ms.toml");
  EXPECT_EQ(c.planners.size(), 11u);
  EXPECT_EQ(c.worlds.size(), 7u);
  EXPECT_EQ(c.budgets, std::vector<double>{0.01});
}

// replan bench vs-ompl: one row per pair, both sides' statistics and the ratios, no invalid path.
TEST(OmplBridge, BenchVsOmplWritesTableAndJson) {
  const auto dir = testing_cli::scratch_dir();
  const auto json = dir / "v.json", md = dir / "v.md";
  const auto r = testing_cli::run_cli(
      "bench vs-ompl --seeds 1 --random-worlds 1 --sensed 1 --budget 0.002 --quiet --json '" + json.string() +
      "' --markdown '" + md.string() + "'");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("| aorrtc | ompl:ABITstar |"), std::string::npos) << r.out;
  const auto j = testing_cli::read_json(json);
  ASSERT_EQ(j.at("rows").size(), 6u);
  for (const auto& row : j.at("rows")) {
    EXPECT_EQ(row.at("ompl").at("invalid"), 0);
    EXPECT_EQ(row.at("replan").at("invalid"), 0);
    EXPECT_GT(row.at("ompl").at("solves").get<int>(), 0);
    EXPECT_EQ(row.at("ompl").at("planner").get<std::string>().rfind("ompl:", 0), 0u);
    EXPECT_TRUE(row.at("ratio").contains("median_first_time"));
  }
  EXPECT_TRUE(std::filesystem::exists(md));
  std::filesystem::remove_all(dir);
}

#endif

}  // namespace
}  // namespace replan
