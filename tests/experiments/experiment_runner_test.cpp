// The experiment runner and its results database: every run stored whole, resuming, a
// SIGKILL mid-run, shards merged into the same content as one run, CSV export, the report
// and the optimal-cost hook. Experiments are tiny and iteration-bounded (max_iterations with
// a generous budget), so their content does not depend on timing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/csv_export.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/optimal_cost.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"
#include "replan/experiments/runner.hpp"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fresh directory per test.
std::string scratch(const std::string& name) {
  const fs::path p =
      fs::path(::testing::TempDir()) / ("replan_experiment_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// Two planners x (wall gap + 2 random worlds) x 2 budgets x `runs`; deterministic.
std::string tiny_experiment(int runs, const std::string& extra = "") {
  return "name = \"tiny\"\nseed = 3\nruns = " + std::to_string(runs) +
         "\nbudgets = [1.0, 0.5]\nmax_queries = 300\n" + extra +
         "[[planners]]\nname = \"rrt-connect\"\nparams = { max_iterations = 2000 }\n"
         "[[planners]]\nname = \"RRT-Connect (smoothed)\"\nparams = { max_iterations = 2000 }\n"
         "[[worlds]]\nworld = \"wall-gap\"\n"
         "[[worlds]]\nworld = \"random-rectangles\"\nseeds = [2, 3]\n";
}

ExperimentConfig write_and_load(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/exp.toml";
  write_file_atomically(path, text);
  return load_experiment_file(path);
}

// Everything a run produces that does not depend on timing or on which session wrote it.
std::string content(const std::string& db_path) {
  ResultsDatabase db = ResultsDatabase::open_existing(db_path);
  Connection& c = db.connection();
  std::ostringstream o;
  auto dump = [&](const std::string& sql) {
    auto s = c.prepare(sql);
    while (s.step()) {
      for (int i = 0; i < s.column_count(); ++i) {
        switch (s.column_type(i)) {
          case Statement::Type::null:
            o << "NULL";
            break;
          case Statement::Type::integer:
            o << s.integer(i);
            break;
          case Statement::Type::real: {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g", s.real(i));
            o << buf;
            break;
          }
          case Statement::Type::text:
            o << s.text(i);
            break;
          case Statement::Type::blob:
            for (const double v : s.blob(i)) o << v << ' ';
            break;
        }
        o << '|';
      }
      o << '\n';
    }
  };
  dump("SELECT name, description, config_json, config_hash, master_seed FROM experiment");
  dump("SELECT * FROM planners ORDER BY id");
  dump("SELECT * FROM planner_params ORDER BY planner_id, name");
  dump("SELECT * FROM worlds ORDER BY id");
  dump("SELECT * FROM budgets ORDER BY id");
  dump(
      "SELECT id, planner_id, world_id, budget_id, run_index, seed, outcome, success, path_length, "
      "queries, sensor_range, global_path, jobs, optimal_cost_lower, optimal_cost_upper FROM runs ORDER BY "
      "id");
  dump(
      "SELECT run_id, idx, start_x, start_y, robot_time, first_sensed_query, sensed_pieces, status, "
      "iterations, planned_path, followed_path, planned_cost, followed_length, optimal_cost_lower, "
      "optimal_cost_upper FROM queries ORDER BY run_id, idx");
  return o.str();
}

std::int64_t count(const std::string& db_path, const std::string& sql) {
  ResultsDatabase db = ResultsDatabase::open_existing(db_path);
  auto s = db.connection().prepare(sql);
  s.step();
  return s.integer(0);
}

TEST(ExperimentRunner, StoresEveryRunWithItsQueriesAndResumes) {
  const std::string dir = scratch("store");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(3));
  const std::string db = dir + "/r.sqlite";
  const RunnerResult first = run_experiment(c, db, {});
  EXPECT_EQ(first.runs_total, 2 * 3 * 2 * 3);
  EXPECT_EQ(first.ran, first.runs_total);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM runs"), first.runs_total);
  // Every run's queries are all there, and their followed lengths add up to its path length.
  EXPECT_EQ(count(db,
                  "SELECT COUNT(*) FROM runs r WHERE r.queries != (SELECT COUNT(*) FROM queries q "
                  "WHERE q.run_id = r.id)"),
            0);
  EXPECT_EQ(count(db,
                  "SELECT COUNT(*) FROM runs r WHERE abs(r.path_length - (SELECT SUM(followed_length) "
                  "FROM queries q WHERE q.run_id = r.id)) > 1e-9"),
            0);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM runs WHERE success = 1"), first.runs_total);
  const std::string before = content(db);
  // The same command again finds everything finished and changes nothing.
  const RunnerResult again = run_experiment(c, db, {});
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.already_done, first.runs_total);
  EXPECT_EQ(content(db), before);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM sessions"), 1);
  // A different experiment is refused, naming both.
  const ExperimentConfig other = write_and_load(dir, tiny_experiment(4));
  try {
    run_experiment(other, db, {});
    ADD_FAILURE() << "a different experiment was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds a different experiment"));
  }
}

TEST(ExperimentRunner, SameSeedSameContentAndJobsAreRecorded) {
  const std::string dir = scratch("jobs");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(2));
  run_experiment(c, dir + "/a.sqlite", {});
  RunnerOptions two;
  two.jobs = 2;
  run_experiment(c, dir + "/b.sqlite", two);
  EXPECT_EQ(count(dir + "/b.sqlite", "SELECT MIN(jobs) FROM runs"), 2);
  EXPECT_EQ(count(dir + "/b.sqlite", "SELECT jobs FROM sessions"), 2);
  // Iteration-bounded runs are identical whatever ran beside them (the jobs column aside).
  ResultsDatabase::open_existing(dir + "/b.sqlite", true).connection().exec("UPDATE runs SET jobs = 1");
  EXPECT_EQ(content(dir + "/a.sqlite"), content(dir + "/b.sqlite"));
}

TEST(ExperimentRunner, ShardsMergedEqualOneRun) {
  const std::string dir = scratch("shards");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(3));
  run_experiment(c, dir + "/whole.sqlite", {});
  std::int64_t in_shards = 0;
  for (int k = 1; k <= 3; ++k) {
    RunnerOptions o;
    o.shard = {k, 3};
    const RunnerResult r = run_experiment(c, dir + "/shard" + std::to_string(k) + ".sqlite", o);
    EXPECT_EQ(r.ran, r.runs_in_shard);
    EXPECT_LT(r.ran, r.runs_total);
    in_shards += r.ran;
  }
  EXPECT_EQ(in_shards, 36);
  ResultsDatabase merged = ResultsDatabase::create(dir + "/merged.sqlite");
  std::int64_t skipped = 0, added = 0;
  for (int k = 3; k >= 1; --k)
    added += merged.merge_from(dir + "/shard" + std::to_string(k) + ".sqlite", skipped);
  EXPECT_EQ(added, 36);
  EXPECT_EQ(skipped, 0);
  // Merging a shard again adds nothing.
  EXPECT_EQ(merged.merge_from(dir + "/shard1.sqlite", skipped), 0);
  EXPECT_GT(skipped, 0);
  EXPECT_EQ(content(dir + "/merged.sqlite"), content(dir + "/whole.sqlite"));
  EXPECT_EQ(count(dir + "/merged.sqlite", "SELECT COUNT(*) FROM sessions"), 4);
  // A shard of another experiment is refused.
  const ExperimentConfig other = write_and_load(dir, tiny_experiment(1));
  run_experiment(other, dir + "/other.sqlite", {});
  EXPECT_THROW(merged.merge_from(dir + "/other.sqlite", skipped), Error);
}

// Runs `replan ARGS...` in a child process; returns its pid.
pid_t spawn_cli(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string exe = REPLAN_CLI;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

std::int64_t runs_in(const std::string& db) {
  try {
    return count(db, "SELECT COUNT(*) FROM runs");
  } catch (const Error&) {
    return 0;  // not created yet
  }
}

TEST(ExperimentRunner, SigkillMidRunLosesNoFinishedRunAndLeavesNoPartialOne) {
  const std::string dir = scratch("kill");
  // Enough runs that the kill lands mid-experiment, each a few hundred queries.
  const std::string text =
      "name = \"kill\"\nseed = 5\nruns = 150\nbudgets = [1.0]\n"
      "[[planners]]\nname = \"rrt-connect\"\nparams = { max_iterations = 5000 }\n"
      "[[worlds]]\nworld = \"double-enclosure\"\n";
  write_file_atomically(dir + "/exp.toml", text);
  const std::string db = dir + "/r.sqlite";
  const pid_t pid = spawn_cli({"experiment", "run", dir + "/exp.toml", "--db", db, "--quiet"});
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (runs_in(db) < 5 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the runner finished before it could be killed";
  const std::int64_t survived = runs_in(db);
  ASSERT_GE(survived, 5);
  ASSERT_LT(survived, 150) << "the kill came after the last run";
  // Whole runs only: every stored run has all its queries, no query lacks its run.
  EXPECT_EQ(count(db,
                  "SELECT COUNT(*) FROM runs r WHERE r.queries != (SELECT COUNT(*) FROM queries q "
                  "WHERE q.run_id = r.id)"),
            0);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM queries WHERE run_id NOT IN (SELECT id FROM runs)"), 0);
  std::string before;
  {
    ResultsDatabase d = ResultsDatabase::open_existing(db);
    auto s = d.connection().prepare("PRAGMA integrity_check");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.text(0), "ok");
    auto f = d.connection().prepare("SELECT id, finished_utc, session_id FROM runs ORDER BY id");
    while (f.step()) before += std::to_string(f.integer(0)) + f.text(1) + std::to_string(f.integer(2)) + ";";
  }
  // The same command again finishes the experiment and keeps the runs that survived as they were.
  const pid_t again = spawn_cli({"experiment", "run", dir + "/exp.toml", "--db", db, "--quiet"});
  ASSERT_EQ(::waitpid(again, &status, 0), again);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(runs_in(db), 150);
  std::string after;
  {
    ResultsDatabase d = ResultsDatabase::open_existing(db);
    std::int64_t n = 0;
    auto ids = d.connection().prepare(
        "SELECT id, finished_utc, session_id FROM runs WHERE session_id = 1 ORDER BY id");
    while (ids.step()) {
      after += std::to_string(ids.integer(0)) + ids.text(1) + std::to_string(ids.integer(2)) + ";";
      ++n;
    }
    EXPECT_EQ(n, survived);
  }
  EXPECT_EQ(after, before);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM sessions"), 2);
  // And the result is the one an uninterrupted run gives.
  run_experiment(load_experiment_file(dir + "/exp.toml"), dir + "/clean.sqlite", {});
  EXPECT_EQ(content(db), content(dir + "/clean.sqlite"));
}

TEST(ExperimentRunner, CsvExportWritesEveryTable) {
  const std::string dir = scratch("csv");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(1));
  run_experiment(c, dir + "/r.sqlite", {});
  const auto files = export_csv(dir + "/r.sqlite", dir + "/csv");
  EXPECT_EQ(files.size(), 12u);  // every table, the later ones (query_setup, query_cpu, ...) included
  std::ifstream runs(dir + "/csv/runs.csv");
  std::string header, line;
  std::getline(runs, header);
  EXPECT_THAT(header,
              HasSubstr("id,planner_id,world_id,budget_id,run_index,seed,outcome,success,path_length"));
  EXPECT_THAT(header, HasSubstr(",planner,world,budget"));
  int rows = 0;
  while (std::getline(runs, line)) ++rows;
  EXPECT_EQ(rows, 12);
  std::ifstream queries(dir + "/csv/queries.csv");
  std::getline(queries, header);
  ASSERT_TRUE(std::getline(queries, line));
  EXPECT_THAT(line, HasSubstr("-0.15 0.1;"));  // the wall gap's start begins the first planned path
}

TEST(ExperimentRunner, ReportHasTableOneAndFigureData) {
  const std::string dir = scratch("report");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(6));
  run_experiment(c, dir + "/r.sqlite", {});
  const Results r = load_results(dir + "/r.sqlite");
  EXPECT_EQ(r.runs.size(), 72u);
  EXPECT_EQ(r.expected_runs, 72);
  const std::string md = table_markdown(r, 0);
  EXPECT_THAT(md, HasSubstr("| Environment | Metric | RRT-Connect | RRT-Connect (smoothed) |"));
  EXPECT_THAT(md, HasSubstr("| **wall-gap** | Succ. Rate | **100%** [54.1, 100.0] |"));  // 6/6
  EXPECT_THAT(md, HasSubstr("random-rectangles #2 (example)"));
  EXPECT_THAT(md, HasSubstr("Total Succ. | **100%** [73.5, 100.0]"));  // 12/12
  EXPECT_THAT(md, HasSubstr("Med. Rank"));
  const std::string tex = table_latex(r, 0);
  EXPECT_THAT(tex, HasSubstr("\\toprule"));
  EXPECT_THAT(tex, HasSubstr("\\textbf{100\\%} {\\scriptsize[54.1, 100.0]}"));
  EXPECT_THAT(tex, HasSubstr("\\bottomrule"));
  const auto figs = figure_data(r);
  int paths = 0, snaps = 0, curves = 0, budgets = 0;
  for (const auto& f : figs.at("figures")) {
    const std::string kind = f.at("kind");
    paths += kind == "paths";
    snaps += kind == "snapshots";
    curves += kind == "success_vs_query";
    budgets += kind == "success_vs_budget";
    if (kind == "paths") {
      ASSERT_EQ(f.at("panels").size(), 2u);
      EXPECT_EQ(f.at("panels")[0].at("runs").size(), 6u);
    }
    if (kind == "success_vs_query") {
      for (const auto& s : f.at("series")) EXPECT_DOUBLE_EQ(s.at("rate").back().get<double>(), 1.0);
    }
  }
  EXPECT_EQ(paths, 4);  // 2 featured worlds x 2 budgets
  EXPECT_EQ(snaps, 4);
  EXPECT_EQ(curves, 4);
  EXPECT_EQ(budgets, 1);  // the random-rectangles set
  ReportRequest req;
  req.out_dir = dir + "/out";
  req.figures = false;
  const ReportOutput out = write_report(r, req);
  const std::string report = read_file(out.report_md);
  EXPECT_THAT(report, HasSubstr("# Experiment report: tiny"));
  EXPECT_THAT(report, HasSubstr("Runs: 72 of 72"));
  EXPECT_THAT(report, HasSubstr("[LaTeX](table-1000ms.tex)"));
  EXPECT_TRUE(fs::exists(dir + "/out/table-500ms.tex"));
  EXPECT_THAT(report, HasSubstr("name = \"tiny\""));  // the experiment file itself
}

TEST(ExperimentRunner, ReportLinksTheFiguresItsDrawerDrew) {
  const std::string dir = scratch("drawer");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(2));
  run_experiment(c, dir + "/r.sqlite", {});
  const Results r = load_results(dir + "/r.sqlite");
  ReportRequest req;
  req.out_dir = dir + "/out";
  req.formats = {"png", "pdf"};
  std::string given_json, given_dir;
  // A stand-in for the figure script: draws the first figure only, as an empty PNG and PDF.
  std::string first, second;
  req.draw_figures = [&](const std::string& json, const std::string& fig_dir) {
    given_json = json;
    given_dir = fig_dir;
    const auto figures = nlohmann::json::parse(read_file(json)).at("figures");
    first = figures.at(0).at("file").get<std::string>();
    second = figures.at(1).at("file").get<std::string>();
    for (const char* ext : {".png", ".pdf"}) std::ofstream(fig_dir + "/" + first + ext) << "";
    return std::string();
  };
  const ReportOutput out = write_report(r, req);
  EXPECT_EQ(fs::path(given_json), fs::path(dir) / "out" / "figures.json");
  EXPECT_EQ(fs::path(given_dir), fs::path(dir) / "out" / "figures");
  EXPECT_TRUE(out.figures_problem.empty()) << out.figures_problem;
  const std::string report = read_file(out.report_md);
  EXPECT_THAT(report, HasSubstr("](figures/" + first + ".png)\n([PDF](figures/" + first + ".pdf))"));
  EXPECT_THAT(out.files, ::testing::Contains("figures/" + first + ".pdf"));
  EXPECT_THAT(report, ::testing::Not(HasSubstr("figures/" + second + ".png")));  // not drawn: not shown

  // The drawer's problem reaches report.md; no drawer at all is a problem too.
  req.draw_figures = [](const std::string&, const std::string&) {
    return std::string("matplotlib is missing");
  };
  req.out_dir = dir + "/failed";
  EXPECT_THAT(read_file(write_report(r, req).report_md),
              HasSubstr("**Figures are missing**: matplotlib is missing"));
  req.draw_figures = nullptr;
  req.out_dir = dir + "/none";
  const ReportOutput none = write_report(r, req);
  EXPECT_THAT(none.figures_problem, HasSubstr("no figure drawer"));
  EXPECT_TRUE(fs::exists(dir + "/none/figures.json"));
}

TEST(ExperimentRunner, ReportOfAnUnfinishedExperimentSaysSo) {
  const std::string dir = scratch("partial");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(2));
  RunnerOptions o;
  o.shard = {2, 5};
  const RunnerResult part = run_experiment(c, dir + "/r.sqlite", o);
  const Results r = load_results(dir + "/r.sqlite");
  EXPECT_EQ(static_cast<std::int64_t>(r.runs.size()), part.ran);
  ReportRequest req;
  req.out_dir = dir + "/out";
  req.figures = false;
  const std::string report = read_file(write_report(r, req).report_md);
  EXPECT_THAT(report, HasSubstr("Runs: " + std::to_string(part.ran) + " of 24 — **incomplete**"));
  EXPECT_THAT(report, HasSubstr("**Figures are missing**: figures were turned off"));
}

TEST(ExperimentRunner, OptimalCostHookFillsSuboptimality) {
  const std::string dir = scratch("oracle");
  const ExperimentConfig c = write_and_load(dir, tiny_experiment(2));
  // A stand-in oracle: the straight-line distance, a lower bound on every optimum.
  set_optimal_cost_provider(
      {[](const SensedView&, const Vec2& s, const Vec2& g) -> std::optional<OptimalCost> {
         const double d = distance(s, g);
         return OptimalCost{d, d};
       },
       [](const World& w) -> std::optional<OptimalCost> {
         const double d = distance(w.start, w.goal);
         return OptimalCost{d, d};
       }});
  run_experiment(c, dir + "/r.sqlite", {});
  set_optimal_cost_provider({});
  EXPECT_EQ(count(dir + "/r.sqlite", "SELECT COUNT(*) FROM queries WHERE optimal_cost_lower IS NULL"), 0);
  EXPECT_EQ(count(dir + "/r.sqlite", "SELECT COUNT(*) FROM runs WHERE optimal_cost_lower IS NULL"), 0);
  EXPECT_EQ(count(dir + "/r.sqlite", "SELECT COUNT(*) FROM worlds WHERE optimal_cost_lower IS NULL"), 0);
  // No planned path is shorter than the straight line.
  EXPECT_EQ(count(dir + "/r.sqlite",
                  "SELECT COUNT(*) FROM queries WHERE planned_cost < optimal_cost_lower - 1e-12"),
            0);
  const Results r = load_results(dir + "/r.sqlite");
  const CellStats s = cell_stats(r, 0, 0, 0);
  ASSERT_TRUE(s.suboptimality.has_value());
  EXPECT_GE(s.suboptimality->median, 1.0);
  ASSERT_TRUE(s.query_suboptimality.has_value());
  EXPECT_GE(s.query_suboptimality->median, 1.0 - 1e-12);
  const std::string md = table_markdown(r, 0);
  EXPECT_THAT(md, HasSubstr("| Subopt. |"));
  EXPECT_THAT(md, HasSubstr("| Query subopt. |"));
  // Without a provider the rows are absent.
  run_experiment(c, dir + "/plain.sqlite", {});
  EXPECT_THAT(table_markdown(load_results(dir + "/plain.sqlite"), 0), ::testing::Not(HasSubstr("Subopt.")));
}

}  // namespace
}  // namespace replan::experiments
