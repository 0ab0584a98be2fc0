// `replan arm demo | experiment | report`: the summary and trace files, repeatable runs, and
// an experiment that resumes into its results database. (Bad input: tests/cli/cli_tests.cmake.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"
#include "replan/experiments/sqlite.hpp"

namespace {

using testing_cli::read_json;
using testing_cli::run_cli;
using testing_cli::run_cli_stderr;
using testing_cli::scratch_dir;

const std::string kData = std::string(REPLAN_SOURCE_DIR) + "/tests/data/";

TEST(ArmCli, DemoWritesTheSummaryAndTheTrace) {
  const auto dir = scratch_dir();
  const auto summary = dir / "s.json", trace = dir / "t.json";
  const auto r = run_cli("arm demo --scenario swinging-sphere --seed 4 --iterations 200 --summary '" +
                         summary.string() + "' --trace '" + trace.string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0 collisions"), std::string::npos) << r.out;
  const auto s = read_json(summary);
  for (const char* key :
       {"reached_goal", "collisions", "time_to_goal", "stopped_time", "cycle_time_p99", "cycle_time_p50",
        "planning_time_p50", "planning_time_p99", "path_length", "seed", "replan_version", "params"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["reached_goal"], true);
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["seed"], 4);
  EXPECT_GT(s["time_to_goal"].get<double>(), 0.0);
  EXPECT_GT(s["cycle_time_p99"].get<double>(), 0.0);
  const auto t = read_json(trace);
  EXPECT_EQ(t["format"], "replan-arm-trace");
  EXPECT_EQ(t["version"], 1);
  const std::size_t spheres = t["robot"]["sphere_radii"].size();
  ASSERT_GT(spheres, 10u);
  ASSERT_GT(t["frames"].size(), 10u);
  for (const auto& f : t["frames"]) {
    EXPECT_EQ(f["spheres"].size(), 3 * spheres);
    EXPECT_EQ(f["obstacles"].size(), t["obstacles"].size());
  }
  EXPECT_EQ(t["frames"].back()["status"], "reached");
  EXPECT_EQ(t["summary"], s);
}

TEST(ArmCli, TheSameSeedWithIterationsGivesTheSameTrace) {
  const auto dir = scratch_dir();
  auto run = [&](const std::string& name, int seed) {
    const auto trace = dir / name;
    const auto r = run_cli("arm demo --scenario blocking-box --planner eit-star --iterations 100 --seed " +
                           std::to_string(seed) + " --trace '" + trace.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out;
    return read_json(trace)["frames"];
  };
  const auto a = run("a.json", 7), b = run("b.json", 7), c = run("c.json", 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(ArmCli, ExperimentResumesAndReportsThePlannersSideBySide) {
  const auto dir = scratch_dir();
  std::filesystem::remove(dir / "e.db");
  const std::string args = "arm experiment '" + kData + "arm_experiment_tiny.toml' --quiet --db '" +
                           (dir / "e.db").string() + "' --report '" + (dir / "e.md").string() + "'";
  auto first = run_cli(args + " --max-runs 3");
  ASSERT_EQ(first.status, 0) << first.out;
  EXPECT_NE(first.out.find("3 runs now, 0 already"), std::string::npos) << first.out;
  auto second = run_cli(args);
  ASSERT_EQ(second.status, 0) << second.out;
  EXPECT_NE(second.out.find("5 runs now, 3 already in the database, 0 left, of 8"), std::string::npos)
      << second.out;
  {
    replan::experiments::Connection db((dir / "e.db").string(),
                                       replan::experiments::Connection::Mode::read_only);
    replan::experiments::Statement q(db,
                                     "SELECT COUNT(*), SUM(collisions), COUNT(DISTINCT scenario), "
                                     "COUNT(DISTINCT label), COUNT(DISTINCT seed) FROM arm_runs");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.integer(0), 8);
    EXPECT_EQ(q.integer(1), 0);
    EXPECT_EQ(q.integer(2), 2);
    EXPECT_EQ(q.integer(3), 2);
    EXPECT_EQ(q.integer(4), 2);
    replan::experiments::Statement s(db, "SELECT COUNT(*) FROM sessions");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.integer(0), 2);
  }
  std::ifstream in(dir / "e.md");
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(md.find("| | AORRTC | rrt-connect-smoothed |"), std::string::npos) << md;
  EXPECT_NE(md.find("## box-crossing"), std::string::npos);
  EXPECT_NE(md.find("## arm_scenario_tiny"), std::string::npos)
      << "a scenario file's section is named after it";
  EXPECT_NE(md.find("| reached the goal (95% CI) |"), std::string::npos);
  EXPECT_NE(md.find("| stopped time, s (mean) |"), std::string::npos);
  // The report is rebuilt from the database alone.
  const auto again = run_cli("arm report '" + (dir / "e.db").string() + "'");
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(again.out, md);
  // Another experiment cannot write into this database.
  std::ofstream(dir / "other.toml")
      << "scenarios = [\"box-crossing\"]\nseeds = { count = 1 }\n[[planners]]\nname = \"aorrtc\"\n";
  const auto other = run_cli("arm experiment '" + (dir / "other.toml").string() + "' --max-runs 0 --db '" +
                             (dir / "e.db").string() + "' --report '" + (dir / "o.md").string() + "'");
  EXPECT_EQ(other.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o.md"));
}

// The replanning parameters and every arm planner's parameters come from their tables.
TEST(ArmCli, ParamsListsTheReplanningAndThePlannerParameters) {
  const auto r = run_cli("arm params");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("control_period = 0.02\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evade = true\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  rrt-star  (RRT*): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("      rewire_factor = 0.01  "), std::string::npos) << "the arm's default" << r.out;
  EXPECT_NE(r.out.find("      max_iterations = 0  stop after"), std::string::npos) << r.out;
}

// Inputs a fuzzing campaign found reported as success: a scenario of duration 1e300 ran 0
// control cycles and exited 0; an FR3 with an axis of 1e300 "solved" a problem through the
// post; a 1000 m box was sampled into a cloud of gigabytes. Each is now a clean error (exit 2)
// naming the file, the line and the field.
TEST(ArmCli, OutOfScaleInputsAreErrorsNamingTheFileLineAndField) {
  const auto dir = scratch_dir();
  const auto scenario = dir / "forever.yaml";
  std::ofstream(scenario) << "start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]\n"
                             "goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]\n"
                             "duration: 1e300\n";
  const auto demo = run_cli_stderr("arm demo --scenario '" + scenario.string() + "'");
  EXPECT_EQ(demo.status, 2) << demo.out;
  EXPECT_NE(demo.out.find("scenario '" + scenario.string() +
                          "': line 3: field 'duration': must be positive and at most 3600 s, got '1e300'"),
            std::string::npos)
      << demo.out;

  std::ifstream in(std::string(REPLAN_SOURCE_DIR) + "/robots/fr3/fr3.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), {});
  const std::string axis = R"(<axis xyz="0 0 1"/>)";
  ASSERT_NE(urdf.find(axis), std::string::npos);
  urdf.replace(urdf.find(axis), axis.size(), R"(<axis xyz="1e300 1e300 1e300"/>)");
  std::ofstream(dir / "huge.urdf") << urdf;
  const std::string robot = "--robot '" + (dir / "huge.urdf").string() + "' --srdf '" +
                            std::string(REPLAN_SOURCE_DIR) + "/robots/fr3/fr3.srdf'";
  const auto bench = run_cli_stderr("bench mbm " + robot + " --problems '" + kData + "mbm_fr3' --quiet");
  EXPECT_EQ(bench.status, 2) << bench.out;
  EXPECT_NE(bench.out.find("urdf '" + (dir / "huge.urdf").string() +
                           "': line 83: <axis>: attribute 'xyz': 1e300 "
                           "is out of range"),
            std::string::npos)
      << bench.out;

  std::filesystem::create_directories(dir / "big" / "post");
  std::filesystem::copy_file(kData + "mbm_fr3/post/request0001.yaml",
                             dir / "big" / "post" / "request0001.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream sin(kData + "mbm_fr3/post/scene0001.yaml");
  std::string scene((std::istreambuf_iterator<char>(sin)), {});
  const std::string table = "dimensions: [0.6, 1.2, 0.04]";
  ASSERT_NE(scene.find(table), std::string::npos);
  scene.replace(scene.find(table), table.size(), "dimensions: [0.7, 0.7, 1000]");
  std::ofstream(dir / "big" / "post" / "scene0001.yaml") << scene;
  const auto cloud = run_cli_stderr("bench mbm --robot '" + std::string(REPLAN_SOURCE_DIR) +
                                    "/robots/fr3/fr3.urdf' --srdf '" + std::string(REPLAN_SOURCE_DIR) +
                                    "/robots/fr3/fr3.srdf' --problems '" + (dir / "big").string() +
                                    "' --point-cloud --quiet");
  EXPECT_EQ(cloud.status, 2) << cloud.out;
  EXPECT_NE(cloud.out.find("scene0001.yaml': line 7: field 'world.collision_objects[0] (id 'table')"
                           ".primitives[0].dimensions[2]': must be positive and at most 100 m, got '1000'"),
            std::string::npos)
      << cloud.out;
}

TEST(ArmCli, ExperimentPlannerParametersAreCheckedWhereWritten) {
  const auto dir = scratch_dir();
  std::ofstream(dir / "p.toml") << "scenarios = [\"box-crossing\"]\nseeds = { count = 1 }\n[[planners]]\n"
                                   "name = \"eit-star\"\nparams = { batch_size = 2.5 }\n";
  const auto r = run_cli_stderr("arm experiment '" + (dir / "p.toml").string() + "' --max-runs 0 --db '" +
                                (dir / "p.db").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.out.find("line 5: key 'planners[0].params.batch_size': planner 'eit-star': parameter 'batch_size' = "
                 "2.5 is out of range: must be an integer"),
      std::string::npos)
      << r.out;
}

}  // namespace
