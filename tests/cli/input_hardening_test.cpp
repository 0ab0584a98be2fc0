// Inputs found by fuzzing the command line and the files it reads: each must end in exit
// status 2 and one line "replan: error: ..." naming the problem, never an "internal error"
// (exit 3), a crash or a hang.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

using testing_cli::run_cli;
using testing_cli::run_cli_stderr;
using testing_cli::scratch_dir;

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// `replan ARGS` fails with exit status 2 and exactly one stderr line containing `expected`.
void expect_error(const std::string& args, const std::string& expected) {
  SCOPED_TRACE(args.substr(0, 300));
  const auto r = run_cli_stderr(args);
  EXPECT_EQ(r.status, 2) << r.out.substr(0, 500);
  EXPECT_EQ(r.out.rfind("replan: error: ", 0), 0u) << r.out.substr(0, 500);
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "not one line: " << r.out.substr(0, 500);
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out.substr(0, 500);
}

const char* kWorld = "--planner rrt-connect --budget 0.001 --quiet";

TEST(InputHardeningCli, DevicesAndFifosAreRefusedAtOnce) {
  const auto dir = scratch_dir();
  const auto fifo = dir / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error("world check /dev/zero", "cannot read '/dev/zero': not a regular file");
  expect_error(std::string("run --world /dev/zero ") + kWorld, "cannot read '/dev/zero': not a regular file");
  expect_error("world check " + quoted(fifo), "cannot read '" + fifo.string() + "': not a regular file");
  expect_error("run --world " + quoted(fifo) + " " + kWorld, "not a regular file");
  for (const std::string& world : {std::string("/dev/zero"), fifo.string()}) {
    write(dir / "exp.toml", "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"" + world + "\"\n");
    expect_error("experiment run " + quoted(dir / "exp.toml") + " --db " + quoted(dir / "r.sqlite"),
                 "line 4: key 'worlds[0].world': cannot read '" + world + "': not a regular file");
  }
  expect_error("experiment run /dev/zero --db " + quoted(dir / "r.sqlite"), "not a regular file");
  expect_error("plot /dev/zero --out " + quoted(dir / "p.svg"), "not a regular file");
  expect_error("arm experiment /dev/zero", "cannot read '/dev/zero': not a regular file");
  std::filesystem::remove_all(dir);
}

// Bounds of 1e154 passed `world check` and then crashed rrt-star (squared distances overflow).
TEST(InputHardeningCli, WorldsOutsideThePlannersScaleAreRefused) {
  const auto dir = scratch_dir();
  for (const std::string s : {"1e154", "1e308"}) {
    write(dir / "w.toml", "bounds = { lo = [-" + s + ", -" + s + "], hi = [" + s + ", " + s +
                              "] }\nstart = [0.0, 0.0]\ngoal = [1.0, 1.0]\nsensor_range = 0.1\n");
    expect_error("world check " + quoted(dir / "w.toml"), "field 'bounds.lo[0]': must be in [-1e+06, 1e+06]");
    expect_error("run --world " + quoted(dir / "w.toml") + " --planner rrt-star --quiet",
                 "field 'bounds.lo[0]': must be in [-1e+06, 1e+06]");
  }
  write(dir / "w.toml",
        "bounds = { lo = [0.0, 0.0], hi = [1e-300, 1e-300] }\nstart = [0.0, 0.0]\ngoal = [1e-300, 1e-300]\n"
        "sensor_range = 1e-300\n");
  expect_error("run --world " + quoted(dir / "w.toml") + " --planner rrt-connect --quiet",
               "field 'bounds': must extend at least 1e-06 on axis 0");
  write(dir / "w.toml", "bounds = { lo = [0.0, 0.0], hi = [1.0, 1.0] }\nstart = [0.0, nan]\n");
  expect_error("world check " + quoted(dir / "w.toml"), "field 'start[1]': must be a finite number");
  std::filesystem::remove_all(dir);
}

// Integer options are read into their own type with a range: nothing wraps.
TEST(InputHardeningCli, IntegerOptionsNeverWrap) {
  const std::string mbm = "bench mbm --robot x.urdf --problems y ";
  expect_error(mbm + "--limit 4294967297",
               "bench mbm: option '--limit': '4294967297' is not an integer in [0, ");
  expect_error(mbm + "--limit 4294967296", "option '--limit': '4294967296' is not an integer");
  expect_error(mbm + "--fine-factor 4294967304",
               "option '--fine-factor': '4294967304' is not an integer in [1, 1000]");
  expect_error(mbm + "--repeats 4294967297",
               "option '--repeats': '4294967297' is not an integer in [1, 1000]");
  expect_error(mbm + "--cloud-points 1e300", "option '--cloud-points': '1e300' is not an integer");
  expect_error("bench convergence --sensed 4294967297", "option '--sensed': '4294967297' is not an integer");
  expect_error("bench convergence --seeds -1", "option '--seeds': '-1' is not an integer in [1, 100000]");
  expect_error("experiment run x.toml --db x.sqlite --jobs 4294967297", "option '--jobs': '4294967297'");
  expect_error("arm experiment x.toml --max-runs 18446744073709551615", "option '--max-runs'");
  const std::string run = "run --world wall-gap --planner rrt-connect --quiet ";
  expect_error(run + "--runs -1", "run: option '--runs': '-1' is not an integer in [1, 10000000]");
  expect_error(run + "--runs 4294967297", "option '--runs': '4294967297' is not an integer");
  expect_error(run + "--runs 1e3", "option '--runs': '1e3' is not an integer");
  expect_error(run + "--seed 1e30", "option '--seed': '1e30' is not an integer in [0, 18446744073709551615]");
  expect_error(run + "--seed -1", "option '--seed': '-1' is not an integer");
  expect_error(run + "--max-queries 4294967297", "option '--max-queries': '4294967297' is not an integer");
  expect_error(run + "--world-seed ' 1'", "option '--world-seed': ' 1' is not an integer");
  expect_error("plot x.json --out x.svg --run -1", "option '--run': '-1' is not an integer");
}

TEST(InputHardeningCli, NumbersOutOfRangeNameTheOption) {
  const std::string run = "run --world wall-gap --planner rrt-connect --quiet ";
  expect_error(run + "--budget nan", "option '--budget': 'nan' is not a number");
  expect_error(run + "--budget inf", "run: option '--budget': at most 3600 s");
  expect_error(run + "--budget -1", "option 'budget': must be a positive number");
  expect_error(run + "--tau nan", "option '--tau': 'nan' is not a number");
  expect_error(run + "--sensor-range inf",
               "run: option '--sensor-range': must be in [1e-06, 1e+07] (got inf)");
  expect_error(run + "--robot-speed 1e-300", "run: option '--robot-speed': must be in [1e-06, 1e+06]");
  expect_error(run + "--param range=1e999", "option '--param range': '1e999' is not a number");
}

// A 5000-character path used to escape as a std::filesystem_error ("internal error").
TEST(InputHardeningCli, OverlongPathsAreErrorsNotExceptions) {
  const auto dir = scratch_dir();
  const std::string longname = std::string(5000, 'a');
  expect_error("world check " + longname + ".toml", "File name too long");
  expect_error("run --world " + longname + ".toml " + kWorld, "File name too long");
  expect_error("experiment merge --out " + longname + ".db " + longname + ".db", "results database '");
  write(dir / "exp.toml",
        "[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"" + longname + ".toml\"\n");
  expect_error("experiment run " + quoted(dir / "exp.toml") + " --db " + quoted(dir / "r.sqlite"),
               "line 4: key 'worlds[0].world': unknown world 'aaaa");
  const std::string arm = std::string(REPLAN_SOURCE_DIR) + "/tests/data/arm_experiment_tiny.toml";
  expect_error("arm experiment '" + arm + "' --db " + longname + "/x.db",
               "arm experiment: cannot create the directory '");
  expect_error("arm experiment '" + arm + "' --db /dev/null/x/y.db",
               "arm experiment: cannot create the directory '/dev/null/x': Not a directory");
  std::filesystem::remove_all(dir);
}

// 1e999 in a trace was nlohmann's error 406 ("internal error"); fields name themselves.
TEST(InputHardeningCli, BadTracesNameTheFieldAndTheLine) {
  const auto dir = scratch_dir();
  const auto trace = dir / "t.json";
  ASSERT_EQ(run_cli("run --world wall-gap --planner rrt-connect --quiet --trace " + quoted(trace)).status, 0);
  std::string text;
  {
    std::ifstream in(trace);
    std::getline(in, text, '\0');
  }
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = text;
    const auto at = s.find(from, s.find("\"runs\":["));
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    write(dir / "bad.json", s);
    return "plot " + quoted(dir / "bad.json") + " --out " + quoted(dir / "p.svg");
  };
  expect_error(edited("\"path_length\":", "\"path_length\":1e999,\"x\":"),
               "line 1: field 'runs[0].path_length': number overflow parsing '1e999'");
  expect_error(edited("\"queries\":", "\"queries\":-3,\"x\":"),
               "field 'runs[0].queries': must be an integer in [0, ");
  expect_error(edited("\"global_path\":", "\"global_path\":\"no\",\"x\":"),
               "field 'runs[0].global_path': must be an array");
  // A configuration without the fields of the plot's title still plots.
  write(dir / "bare.json", "{\"config\": {\"world_toml\": " +
                               nlohmann::json("bounds = { lo = [-1.0, -1.0], hi = [1.0, 1.0] }\n"
                                              "start = [0.0, 0.0]\ngoal = [0.5, 0.5]\n"
                                              "sensor_range = 0.1\n")
                                   .dump() +
                               "}, \"runs\": " + nlohmann::json::parse(text).at("runs").dump() + "}");
  EXPECT_EQ(run_cli("plot " + quoted(dir / "bare.json") + " --out " + quoted(dir / "p.svg")).status, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "p.svg"));
  std::filesystem::remove_all(dir);
}

// Deep TOML keys overflowed the stack inside toml++ in every TOML reader (SIGSEGV).
TEST(InputHardeningCli, DeepTomlIsRefusedBeforeParsing) {
  const auto dir = scratch_dir();
  std::string key = "a";
  for (int i = 0; i < 50000; ++i) key += ".a";
  write(dir / "key.toml", key + " = 1\n");
  std::string header = "[t";
  for (int i = 0; i < 100000; ++i) header += ".t";
  write(dir / "header.toml", header + "]\n");
  expect_error("world check " + quoted(dir / "key.toml"), "line 1: a dotted key of more than 64 parts");
  expect_error("world check " + quoted(dir / "header.toml"), "line 1: a table header of more than 64 parts");
  expect_error(
      "experiment run " + quoted(dir / "key.toml") + " --db " + quoted(dir / "r.sqlite"),
      "experiment file '" + (dir / "key.toml").string() + "': line 1: a dotted key of more than 64 parts");
  expect_error("arm experiment " + quoted(dir / "header.toml"),
               "line 1: a table header of more than 64 parts");
  std::filesystem::remove_all(dir);
}

TEST(InputHardeningCli, ExperimentErrorsStayOnOneLineAndHugeExperimentsAreRefused) {
  const auto dir = scratch_dir();
  write(dir / "newline.toml",
        "\"a\\nb\" = 1\n[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\nworld = \"wall-gap\"\n");
  expect_error("experiment run " + quoted(dir / "newline.toml") + " --db " + quoted(dir / "r.sqlite"),
               "line 1: key 'a\\nb': unknown key (known: ");
  write(dir / "huge.toml",
        "runs = 10000000\nbudgets = [0.1, 0.2, 0.3]\n[[planners]]\nname = \"rrt-connect\"\n[[worlds]]\n"
        "world = \"random-rectangles\"\nseeds = { first = 1, count = 100 }\n");
  expect_error("experiment run " + quoted(dir / "huge.toml") + " --db " + quoted(dir / "r.sqlite"),
               "key 'max_total_runs': the experiment has 3000000000 runs");
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite")) << "refused before the database is made";
  std::filesystem::remove_all(dir);
}

// Whatever a message echoes (here names given on the command line with a newline in them),
// the CLI prints it on one line.
TEST(InputHardeningCli, EchoedNamesStayOnOneLine) {
  const std::string nl = "\"$(printf 'a\\nb')\"";  // the shell makes it "a<newline>b"
  expect_error("run --world wall-gap --planner " + nl, "unknown planner 'a\\nb'");
  expect_error("run --world " + nl + " --planner rrt-connect", "unknown world 'a\\nb'");
  expect_error("run --world wall-gap --planner rrt-connect --param " + nl + "=1",
               "unknown parameter 'a\\nb'");
  expect_error("world check " + nl, "cannot read 'a\\nb'");
  expect_error("experiment run x.toml --db y --shard " + nl, "option '--shard': 'a\\nb'");
}

}  // namespace
