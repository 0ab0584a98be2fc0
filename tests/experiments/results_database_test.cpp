// The results database against damage and odd surroundings: a corrupted page, rows that name
// deleted rows, values of the wrong type or size, a read-only copy (reading never writes),
// shards starting at the same moment on one new file, and user text in the report's Markdown
// and LaTeX tables. Every damaged database is an Error naming the database, the table, the
// row and the column, never a crash, an internal error or a success.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/arm_experiment.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/csv_export.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"
#include "replan/experiments/runner.hpp"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string scratch(const std::string& name) {
  const fs::path p =
      fs::path(::testing::TempDir()) / ("replan_resultsdb_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// Two planners x (wall gap + 2 random worlds) x 2 budgets x 2 runs = 24 runs; deterministic.
const char* kExperiment =
    "name = \"damage\"\nseed = 3\nruns = 2\nbudgets = [1.0, 0.5]\nmax_queries = 300\n"
    "[[planners]]\nname = \"rrt-connect\"\nparams = { max_iterations = 2000 }\n"
    "[[planners]]\nname = \"RRT-Connect (smoothed)\"\nparams = { max_iterations = 2000 }\n"
    "[[worlds]]\nworld = \"wall-gap\"\n"
    "[[worlds]]\nworld = \"random-rectangles\"\nseeds = [2, 3]\n";

// A finished database (closed: no -wal file beside it) in `dir`; returns its path.
std::string finished_database(const std::string& dir) {
  write_file_atomically(dir + "/exp.toml", kExperiment);
  const std::string db = dir + "/r.sqlite";
  run_experiment(load_experiment_file(dir + "/exp.toml"), db, {});
  EXPECT_FALSE(fs::exists(db + "-wal"));
  return db;
}

// The message of the Error `f` throws ("" and a test failure when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a replan::Error: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

// Changes a copy of `db` with `sql` (foreign keys off, as a careless tool would).
std::string damaged_copy(const std::string& db, const std::string& name, const std::string& sql) {
  const std::string copy = fs::path(db).parent_path().string() + "/" + name + ".sqlite";
  fs::copy_file(db, copy, fs::copy_options::overwrite_existing);
  {
    Connection c(copy, Connection::Mode::read_write_create);
    c.exec("PRAGMA foreign_keys=OFF");
    c.exec(sql);
  }
  EXPECT_FALSE(fs::exists(copy + "-wal"));
  return copy;
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.insert(e.path().filename().string() + " " + std::to_string(fs::file_size(e.path())) + " " +
                 std::to_string(fs::last_write_time(e.path()).time_since_epoch().count()));
  return names;
}

TEST(ResultsDatabase, CorruptRunsPageIsReportedAsCorruptionNotSuccess) {
  const std::string dir = scratch("corrupt");
  const std::string db = finished_database(dir);
  // Garble the records of a leaf page of `runs` (its ids stay readable: resuming used to find
  // every run finished and exit 0).
  std::int64_t page = 0, page_size = 0;
  {
    Connection c(db, Connection::Mode::read_only);
    auto s = c.prepare("PRAGMA page_size");
    s.step();
    page_size = s.integer(0);
    try {
      auto l = c.prepare("SELECT pageno FROM dbstat WHERE name = 'runs' AND pagetype = 'leaf' LIMIT 1");
      if (l.step()) page = l.integer(0);
    } catch (const Error&) {  // SQLite without the dbstat table: the root page
    }
    if (page == 0) {
      auto r = c.prepare("SELECT rootpage FROM sqlite_master WHERE name = 'runs'");
      r.step();
      page = r.integer(0);
    }
  }
  ASSERT_GT(page, 1);
  {
    const int fd = ::open(db.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    const std::string junk(static_cast<std::size_t>(page_size / 2), '\xff');
    ASSERT_EQ(::pwrite(fd, junk.data(), junk.size(), (page - 1) * page_size + page_size / 4),
              static_cast<::ssize_t>(junk.size()));
    ::close(fd);
  }
  const ExperimentConfig config = load_experiment_file(dir + "/exp.toml");
  const std::string corrupt = "results database '" + db + "': corrupt: ";
  EXPECT_THAT(error_of([&] { run_experiment(config, db, {}); }), StartsWith(corrupt));  // resume
  EXPECT_THAT(error_of([&] { load_results(db); }), StartsWith(corrupt));                // report, status
  EXPECT_THAT(error_of([&] { export_csv(db, dir + "/csv"); }), StartsWith(corrupt));
  EXPECT_FALSE(fs::exists(dir + "/csv"));
  ResultsDatabase merged = ResultsDatabase::create(dir + "/merged.sqlite");
  std::int64_t skipped = 0;
  EXPECT_THAT(error_of([&] { merged.merge_from(db, skipped); }), StartsWith(corrupt));
  EXPECT_EQ(merged.finished_run_ids().size(), 0u);
  // Through the CLI: exit status 2 and the one-line message, for every subcommand.
  for (const std::string& args :
       {"experiment run '" + dir + "/exp.toml' --db '" + db + "' --quiet", "experiment status '" + db + "'",
        "experiment report '" + db + "' --out '" + dir + "/report' --no-figures --quiet",
        "experiment export '" + db + "' --csv '" + dir + "/csv'",
        "experiment merge --out '" + dir + "/m2.sqlite' '" + db + "'"}) {
    const auto r = testing_cli::run_cli_stderr(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_THAT(r.out, StartsWith("replan: error: " + corrupt)) << args;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  // A file that is no database at all.
  write_file_atomically(dir + "/text.sqlite", std::string(4096, 'x'));
  EXPECT_THAT(error_of([&] { load_results(dir + "/text.sqlite"); }),
              HasSubstr("'" + dir + "/text.sqlite': corrupt: not an SQLite database"));
}

TEST(ResultsDatabase, RowsNamingDeletedRowsAreInconsistencyNotInternalErrors) {
  const std::string dir = scratch("references");
  const std::string db = finished_database(dir);
  const ExperimentConfig config = load_experiment_file(dir + "/exp.toml");
  struct Case {
    std::string sql, message;
  };
  const std::vector<Case> cases{
      // Was "internal error: map::at".
      {"DELETE FROM query_cpu WHERE run_id < 3; DELETE FROM run_timing WHERE run_id < 3; DELETE FROM runs "
       "WHERE id < 3",
       "inconsistent: table 'queries', row run_id 0, idx 0, column run_id: 0 is not the id of any row of "
       "table 'runs'"},
      // Was "vector::_M_range_check".
      {"DELETE FROM planners", "is not the id of any row of table 'planners'"},
      {"UPDATE runs SET world_id = 9 WHERE id = 5",
       "inconsistent: table 'runs', row id 5, column world_id: 9 is not the id of any row of table 'worlds'"},
      {"DELETE FROM budgets WHERE id = 1", "column budget_id: 1 is not the id of any row of table 'budgets'"},
      {"DELETE FROM sessions", "column session_id: 1 is not the id of any row of table 'sessions'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string copy = damaged_copy(db, "case" + std::to_string(i), cases[i].sql);
    const std::string prefix = "results database '" + copy + "': ";
    for (const std::string& e :
         {error_of([&] { load_results(copy); }), error_of([&] { export_csv(copy, dir + "/csv"); }),
          error_of([&] { run_experiment(config, copy, {}); })}) {
      EXPECT_THAT(e, StartsWith(prefix)) << cases[i].sql;
      EXPECT_THAT(e, HasSubstr(cases[i].message)) << cases[i].sql;
    }
  }
}

TEST(ResultsDatabase, EveryValueReadBackIsChecked) {
  const std::string dir = scratch("values");
  const std::string db = finished_database(dir);
  struct Case {
    std::string sql, message;
  };
  const std::vector<Case> cases{
      // Was "internal error: stoull".
      {"UPDATE runs SET seed = 'x1' WHERE id = 4",
       "table 'runs', row id 4, column seed: the text 'x1' is not a seed"},
      {"UPDATE worlds SET world_seed = '-1' WHERE id = 0", "table 'worlds', row id 0, column world_seed"},
      {"UPDATE experiment SET master_seed = '18446744073709551616'",
       "table 'experiment', row id 1, column master_seed"},
      {"UPDATE runs SET outcome = 'bo' || char(10) || 'gus' WHERE id = 5",
       "table 'runs', row id 5, column outcome: unknown outcome 'bo\\ngus'"},
      {"UPDATE queries SET status = 'lost' WHERE run_id = 2 AND idx = 0",
       "table 'queries', row run_id 2, idx 0, column status: unknown status 'lost'"},
      {"UPDATE runs SET path_length = 'abc' WHERE id = 5",
       "table 'runs', row id 5, column path_length: expected a number, found the text 'abc'"},
      {"UPDATE runs SET success = 2 WHERE id = 1",
       "table 'runs', row id 1, column success: 2 is out of range"},
      {"UPDATE runs SET run_index = 2 WHERE id = 0",
       "table 'runs', row id 0, column run_index: 2 is out of range"},
      {"UPDATE budgets SET seconds = 0 WHERE id = 1", "table 'budgets', row id 1, column seconds"},
      {"UPDATE budgets SET id = 5 WHERE id = 1; UPDATE runs SET budget_id = 5 WHERE budget_id = 1",
       "table 'budgets', row id 5, column id: expected id 1"},
      {"UPDATE sessions SET jobs = 0", "table 'sessions', row id 1, column jobs: 0 is out of range"},
      {"UPDATE queries SET first_sensed_query = 99 WHERE run_id = 2 AND idx = 0",
       "table 'queries', row run_id 2, idx 0, column first_sensed_query: 99 is out of range"},
      {"UPDATE queries SET idx = 77 WHERE run_id = 3 AND idx = 1",
       "table 'queries', row run_id 3, idx 77, column idx: 77 is out of range"},
      {"DELETE FROM queries WHERE run_id = 3 AND idx = 1", "table 'runs', row id 3, column queries"},
      {"UPDATE worlds SET world_toml = 'not = [toml' WHERE id = 1",
       "table 'worlds', row id 1, column world_toml: not a valid world file: line 1"},
      {"DELETE FROM query_setup; DELETE FROM query_cpu; DELETE FROM run_timing; DELETE FROM queries; "
       "DELETE FROM runs; DELETE FROM planner_params; DELETE "
       "FROM "
       "planners",
       "table 'planners' is empty"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string copy = damaged_copy(db, "case" + std::to_string(i), cases[i].sql);
    const std::string e = error_of([&] { load_results(copy); });
    EXPECT_THAT(e, StartsWith("results database '" + copy + "': ")) << cases[i].sql;
    EXPECT_THAT(e, HasSubstr(cases[i].message)) << cases[i].sql;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // Paths: whole x y pairs of doubles (16 bytes each), in the figures and the export.
  {
    const std::string copy = damaged_copy(db, "global", "UPDATE runs SET global_path = x'00' WHERE id = 0");
    const Results r = load_results(copy);  // the report's tables do not need the paths
    EXPECT_THAT(
        error_of([&] { figure_data(r); }),
        HasSubstr("'" + copy + "': table 'runs', row id 0, column global_path: a path BLOB of 1 bytes"));
  }
  {
    const std::string copy =
        damaged_copy(db, "planned", "UPDATE queries SET planned_path = x'0102' WHERE run_id = 2 AND idx = 0");
    // An export that fails writes no file: an older export stays as it was.
    fs::create_directories(dir + "/csv");
    write_file_atomically(dir + "/csv/runs.csv", "older\n");
    EXPECT_THAT(
        error_of([&] { export_csv(copy, dir + "/csv"); }),
        HasSubstr("table 'queries', row run_id 2, idx 0, column planned_path: a path BLOB of 2 bytes"));
    EXPECT_EQ(read_file(dir + "/csv/runs.csv"), "older\n");
    EXPECT_FALSE(fs::exists(dir + "/csv/queries.csv"));
  }
  {  // 24 bytes: whole doubles, but not whole points.
    const std::string copy = damaged_copy(
        db, "odd", "UPDATE queries SET followed_path = zeroblob(24) WHERE run_id = 0 AND idx = 0");
    EXPECT_THAT(error_of([&] { export_csv(copy, dir + "/csv-odd"); }),
                HasSubstr("column followed_path: a path BLOB of 24 bytes"));
  }
  // The undamaged database loads, reports and exports.
  const Results r = load_results(db);
  EXPECT_EQ(r.runs.size(), 24u);
  EXPECT_NO_THROW(figure_data(r));
  EXPECT_EQ(export_csv(db, dir + "/good").size(), 12u);
}

// Runs a shell command as another user when this one is root (root ignores file modes):
// `setpriv` to nobody. Returns false when that is not possible here.
bool as_unprivileged(std::string& prefix) {
  if (::geteuid() != 0) return true;
  if (testing_cli::run_shell("command -v setpriv >/dev/null 2>&1 && echo yes").out != "yes\n") return false;
  prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  return testing_cli::run_shell(prefix + "true && echo yes").out == "yes\n";
}

TEST(ResultsDatabase, ReadingNeverWritesBesideTheFile) {
  const std::string dir = scratch("readonly_listing");
  const std::string db = finished_database(dir);
  const auto before = listing(dir);
  {
    ResultsDatabase d = ResultsDatabase::open_existing(db);
    EXPECT_TRUE(d.connection().immutable());  // no process has it open
  }
  const std::string out = scratch("readonly_listing_out");
  const Results r = load_results(db);  // report, status
  EXPECT_EQ(r.runs.size(), 24u);
  figure_data(r);
  ReportRequest req;
  req.out_dir = out + "/report";
  req.figures = false;
  write_report(r, req);
  export_csv(db, out + "/csv");
  std::int64_t skipped = 0;
  EXPECT_EQ(ResultsDatabase::create(out + "/merged.sqlite").merge_from(db, skipped), 24);
  EXPECT_EQ(listing(dir), before);  // no -wal, no -shm, the file untouched

  // A reader that read it as immutable while a process opened it for writing (its -wal file
  // appeared) reads it again, through the log.
  {
    int reads = 0;
    std::vector<ResultsDatabase> writers;
    read_existing(db, [&](ResultsDatabase& d) {
      ++reads;
      EXPECT_EQ(d.connection().immutable(), reads == 1);
      if (reads == 1) writers.push_back(ResultsDatabase::open_existing(db, true));
    });
    EXPECT_EQ(reads, 2);
  }
  EXPECT_FALSE(fs::exists(db + "-wal"));  // the writer checkpointed and removed it on closing

  // While a process has it open for writing, a reader reads through its log (it sees what the
  // writer committed and has not yet copied into the file).
  {
    ResultsDatabase writer = ResultsDatabase::open_existing(db, true);
    writer.connection().exec("PRAGMA wal_autocheckpoint=0; UPDATE sessions SET command = 'changed'");
    ASSERT_TRUE(fs::exists(db + "-wal"));
    ResultsDatabase reader = ResultsDatabase::open_existing(db);
    EXPECT_FALSE(reader.connection().immutable());
    EXPECT_EQ(load_results(db).sessions.at(0).command, "changed");
  }
}

TEST(ResultsDatabase, ReadOnlyCopyIsReportedExportedAndMerged) {
  std::string as;
  if (!as_unprivileged(as)) GTEST_SKIP() << "root, and no setpriv to read as another user";
  const std::string src = scratch("readonly_src");
  const std::string db = finished_database(src);
  // A read-only copy of the finished database: file and directory a-w.
  const std::string dir = scratch("readonly_copy");
  const std::string out = scratch("readonly_out");
  fs::permissions(out, fs::perms::all);
  fs::copy_file(db, dir + "/r.sqlite");
  const std::string copy = dir + "/r.sqlite";
  auto lock = [&](bool on) {
    fs::permissions(copy, on ? fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read
                             : fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
    fs::permissions(dir, on ? fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                  fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec
                            : fs::perms::all);
  };
  lock(true);
  const auto before = listing(dir);
  const std::string cli = as + "'" + REPLAN_CLI + "' ";
  auto run = [&](const std::string& args) { return testing_cli::run_shell(cli + args + " 2>&1"); };
  auto r = run("experiment status '" + copy + "'");
  EXPECT_EQ(r.status, 0) << r.out;  // was "holds no experiment"
  EXPECT_THAT(r.out, HasSubstr("24 of 24 runs finished"));
  r = run("experiment report '" + copy + "' --out '" + out + "/report' --no-figures --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(out + "/report/report.md"));
  r = run("experiment export '" + copy + "' --csv '" + out + "/csv'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(out + "/csv/queries.csv"));
  r = run("experiment merge --out '" + out + "/merged.sqlite' '" + copy + "'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("24 runs (24 added)"));
  EXPECT_EQ(listing(dir), before);

  // An empty -wal file (left by an older reader) and no -shm: still readable.
  lock(false);
  write_file_atomically(copy + "-wal", "");
  lock(true);
  r = run("experiment status '" + copy + "'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(copy + "-shm"));

  // A log with changes not yet in the file cannot be read there: said so, not "no experiment".
  lock(false);
  fs::remove(copy + "-wal");
  {
    ResultsDatabase writer = ResultsDatabase::open_existing(db, true);
    writer.connection().exec("PRAGMA wal_autocheckpoint=0; UPDATE sessions SET command = 'changed'");
    fs::copy_file(db, copy, fs::copy_options::overwrite_existing);
    fs::copy_file(db + "-wal", copy + "-wal");
  }
  lock(true);
  r = run("experiment status '" + copy + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("cannot read it: its write-ahead log '" + copy + "-wal' holds changes"));
  lock(false);
}

TEST(ResultsDatabase, ShardsStartingTogetherOnANewFileStoreEveryRunOnce) {
  const std::string dir = scratch("together");
  const std::string experiment = std::string(REPLAN_SOURCE_DIR) + "/tests/data/experiment_tiny.toml";
  const std::int64_t runs = total_runs(load_experiment_file(experiment));
  // Before the busy timeout and the one-transaction start, about 1 try in 20 failed.
  for (int attempt = 0; attempt < 20; ++attempt) {
    const std::string db = dir + "/r" + std::to_string(attempt) + ".sqlite";
    std::vector<std::string> shards;
    for (int k = 1; k <= 4; ++k)
      shards.push_back("experiment run '" + experiment + "' --db '" + db + "' --shard " + std::to_string(k) +
                       "/4 --quiet");
    for (const testing_cli::CliResult& r : testing_cli::run_cli_at_once(shards)) {
      EXPECT_EQ(r.status, 0) << "attempt " << attempt << ": " << r.out;
      EXPECT_THAT(r.out, Not(HasSubstr("error")));
    }
    ResultsDatabase d = ResultsDatabase::open_existing(db);
    auto s = d.connection().prepare(
        "SELECT COUNT(*), COUNT(DISTINCT id), MIN(id), MAX(id), (SELECT COUNT(*) FROM sessions), "
        "(SELECT COUNT(*) FROM experiment), (SELECT COUNT(*) FROM schema_version) FROM runs");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.integer(0), runs) << "attempt " << attempt;
    EXPECT_EQ(s.integer(1), runs);
    EXPECT_EQ(s.integer(2), 0);
    EXPECT_EQ(s.integer(3), runs - 1);
    EXPECT_EQ(s.integer(4), 4);  // one session per shard
    EXPECT_EQ(s.integer(5), 1);
    EXPECT_EQ(s.integer(6), 1);
    const std::string header = read_file(db).substr(0, 20);  // bytes 18, 19: 2, 2 in WAL mode
    EXPECT_EQ(header[18], 2);
    EXPECT_EQ(header[19], 2);
  }
}

// The number of '|' that end cells in a Markdown table line (not escaped ones).
int cell_bars(const std::string& line) {
  int bars = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\') {
      ++i;
      continue;
    }
    bars += line[i] == '|';
  }
  return bars;
}

// Every Markdown table of `md` (runs of lines starting with '|'): the same cells on each line.
void expect_whole_tables(const std::string& md) {
  std::istringstream lines(md);
  int bars = -1, tables = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] != '|') {
      bars = -1;
      continue;
    }
    if (bars < 0) {
      bars = cell_bars(line);
      ++tables;
    }
    EXPECT_EQ(cell_bars(line), bars) << line;
  }
  EXPECT_GT(tables, 0);
}

TEST(ReportEscaping, UserTextCannotBreakMarkdownOrLatexTables) {
  const std::string dir = scratch("escape");
  Results r = load_results(finished_database(dir));
  r.planners[0].label = "a|b\nc\\";
  r.planners[1].label = "R&D 50% $x$ #1 a_b {c} ~d ^ e \\f RRT^X";
  r.worlds[0].label = "wall|gap";
  r.name = "two\nlines";
  const std::string md = table_markdown(r, 0);
  expect_whole_tables(md);
  EXPECT_THAT(md, HasSubstr("| a\\|b<br>c\\\\ | R&D 50% $x$ #1 a_b {c} ~d ^ e \\\\f RRT^X |"));
  EXPECT_THAT(md, HasSubstr("| **wall\\|gap** | Succ. Rate |"));
  ReportRequest req;
  req.out_dir = dir + "/out";
  req.figures = false;
  const std::string report = read_file(write_report(r, req).report_md);
  expect_whole_tables(report);  // Table I, timing, the worlds of a set, the configuration
  EXPECT_THAT(report, HasSubstr("# Experiment report: two lines\n"));

  const std::string tex = table_latex(r, 0);
  EXPECT_THAT(
      tex, HasSubstr("& a|b c\\textbackslash{} & R\\&D 50\\% \\$x\\$ \\#1 a\\_b \\{c\\} "
                     "\\textasciitilde{}d \\textasciicircum{} e \\textbackslash{}f RRT\\textsuperscript{X} "
                     "\\\\\n"));
  EXPECT_THAT(tex, HasSubstr("\\textbf{wall|gap}"));
  EXPECT_THAT(tex, HasSubstr("% Table I layout: experiment 'two lines'"));
  // Every row between the rules has the same columns: 2 + 2 planners, 3 unescaped '&'.
  std::istringstream lines(tex);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.size() < 2 || line.compare(line.size() - 2, 2, "\\\\") != 0) continue;
    if (line.rfind("& & \\multicolumn", 0) == 0) continue;  // the "Planner" heading
    int amps = 0;
    for (std::size_t i = 0; i < line.size(); ++i) amps += line[i] == '&' && (i == 0 || line[i - 1] != '\\');
    EXPECT_EQ(amps, 3) << line;
    ++rows;
  }
  EXPECT_GT(rows, 4);
}

// An arm database as `replan arm experiment` writes it (its schema, two runs).
std::string arm_database(const std::string& dir, const std::string& extra_sql = "") {
  const std::string db = dir + "/arm.sqlite";
  fs::remove(db);
  Connection c(db, Connection::Mode::read_write_create);
  c.exec(R"sql(
CREATE TABLE arm_experiment (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL, description TEXT NOT NULL, file_path TEXT NOT NULL, file_text TEXT NOT NULL,
  config_json TEXT NOT NULL, config_hash TEXT NOT NULL, created_utc TEXT NOT NULL);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, replan_version TEXT NOT NULL,
  machine TEXT NOT NULL, jobs INTEGER NOT NULL, shard TEXT NOT NULL, command TEXT NOT NULL);
CREATE TABLE arm_runs (
  id INTEGER PRIMARY KEY,
  scenario TEXT NOT NULL, planner TEXT NOT NULL, label TEXT NOT NULL, budget REAL NOT NULL,
  seed INTEGER NOT NULL, reached_goal INTEGER NOT NULL, collisions INTEGER NOT NULL,
  time_to_goal REAL NOT NULL, stopped_time REAL NOT NULL, path_length REAL NOT NULL,
  planning_p50 REAL NOT NULL, planning_p99 REAL NOT NULL, cycle_p50 REAL NOT NULL,
  cycle_p99 REAL NOT NULL, cycle_max REAL NOT NULL, capt_p50 REAL NOT NULL,
  min_clearance REAL NOT NULL, cycles INTEGER NOT NULL, failed_plans INTEGER NOT NULL,
  cycle_times BLOB NOT NULL, plan_times BLOB NOT NULL, summary_json TEXT NOT NULL,
  session_id INTEGER NOT NULL REFERENCES sessions(id), finished_utc TEXT NOT NULL,
  UNIQUE (scenario, label, budget, seed));
INSERT INTO arm_experiment VALUES (1, 'arm', '', 'arm.toml', '', '{}', 'h', 'now');
INSERT INTO sessions VALUES (1, 'now', 'v', 'm', 1, '', 'cmd');
INSERT INTO arm_runs VALUES (1, 'box|crossing', 'aorrtc', 'fast|safe', 0.01, 1, 1, 0, 2.0, 0.1, 1.5,
  0, 0, 0, 0, 0, 0, 0.05, 10, 0, zeroblob(16), zeroblob(8), '{}', 1, 'now');
INSERT INTO arm_runs VALUES (2, 'box|crossing', 'rrtc', 'two' || char(10) || 'lines', 0.01, 1, 0, 1, 0, 0.2, 1.0,
  0, 0, 0, 0, 0, 0, 0.01, 10, 1, zeroblob(8), zeroblob(8), '{}', 1, 'now');
)sql");
  if (!extra_sql.empty()) c.exec(extra_sql);
  return db;
}

TEST(ReportEscaping, ArmReportTablesHoldLabelsWithBarsAndNewlines) {
  const std::string dir = scratch("arm");
  const std::string md = arm_report_markdown(arm_database(dir));
  expect_whole_tables(md);
  EXPECT_THAT(md, HasSubstr("| | fast\\|safe | two<br>lines |"));
  EXPECT_THAT(md, HasSubstr("## box|crossing\n"));
  // Its values are checked too.
  const std::string bad = arm_database(dir, "UPDATE arm_runs SET cycle_times = zeroblob(7) WHERE id = 2");
  EXPECT_THAT(error_of([&] { arm_report_markdown(bad); }),
              HasSubstr("'" + bad + "': table 'arm_runs', row id 2, column cycle_times: a BLOB of 7 bytes"));
  const std::string dangling = arm_database(dir, "PRAGMA foreign_keys=OFF; DELETE FROM sessions");
  EXPECT_THAT(error_of([&] { arm_report_markdown(dangling); }),
              HasSubstr("inconsistent: table 'arm_runs', row id 1, column session_id"));
}

}  // namespace
}  // namespace replan::experiments
