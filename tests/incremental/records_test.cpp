// Results rebuilt from raw files: traces read back exactly, reports from summaries.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <limits>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/incremental/records_json.hpp"
#include "replan/incremental/trace_svg.hpp"

namespace replan {
namespace {

using testing::HasSubstr;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("replan_records_test_" + name)).string();
}

RunSetConfig double_enclosure_config(std::vector<RunRecord>& runs) {
  RunSetConfig c;
  c.world = double_enclosure();
  c.world_source = "double-enclosure";
  c.planner = "rrt-connect-smoothed";
  // The iteration cap, not the clock, ends a query: runs repeat exactly even on a slow machine.
  c.planner_params = resolve_params(find_planner(c.planner), {{"max_iterations", 1e6}});
  c.options.budget = 10.0;
  c.runs = 3;
  c.seed = 7;
  auto planner = make_planner(c.planner, c.planner_params);
  for (int k = 0; k < c.runs; ++k)
    runs.push_back(simulate_run(c.world, *planner, c.options, derive_seed(c.seed, k)));
  return c;
}

TEST(Records, TraceReadsBackExactly) {
  std::vector<RunRecord> runs;
  const RunSetConfig c = double_enclosure_config(runs);
  const std::string path = temp_path("trace.json");
  write_file_atomically(path, trace_json(c, runs).dump());
  const Trace t = read_trace(path);
  std::filesystem::remove(path);
  EXPECT_EQ(t.world.obstacles.size(), c.world.obstacles.size());
  EXPECT_EQ(t.config.at("seed").get<std::uint64_t>(), 7u);
  ASSERT_EQ(t.runs.size(), runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunRecord& a = runs[k];
    const RunRecord& b = t.runs[k];
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.path_length, b.path_length);
    EXPECT_EQ(a.global_path, b.global_path);
    ASSERT_EQ(a.query_records.size(), b.query_records.size());
    for (std::size_t i = 0; i < a.query_records.size(); ++i) {
      EXPECT_EQ(a.query_records[i].planned, b.query_records[i].planned);
      EXPECT_EQ(a.query_records[i].followed, b.query_records[i].followed);
      EXPECT_EQ(a.query_records[i].status, b.query_records[i].status);
    }
    // The picture rebuilt from the trace is the picture of the original run.
    EXPECT_EQ(run_to_svg(c.world, a, "t"), run_to_svg(t.world, b, "t"));
  }
}

// The trace written run by run is, byte for byte, the trace built whole, and reads back as
// the runs; a writer dropped before commit() leaves nothing behind.
TEST(Records, TraceWrittenRunByRunIsTheWholeTrace) {
  std::vector<RunRecord> runs;
  const RunSetConfig c = double_enclosure_config(runs);
  const std::filesystem::path dir = temp_path("stream");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "trace.json").string();
  {
    TraceWriter w(path, c);
    for (const RunRecord& r : runs) w.add(r);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appears whole, at commit()";
    w.commit();
  }
  EXPECT_EQ(read_file(path), trace_json(c, runs).dump() + "\n");
  const Trace t = read_trace(path);
  EXPECT_EQ(t.config, config_json(c));
  ASSERT_EQ(t.runs.size(), runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(run_json(t.runs[k]), run_json(runs[k]));
  {
    TraceWriter empty(path + ".empty", c);
    empty.commit();
  }
  EXPECT_EQ(read_file(path + ".empty"), trace_json(c, {}).dump() + "\n");
  {
    TraceWriter dropped((dir / "dropped.json").string(), c);
    dropped.add(runs[0]);
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2) << "no temporary file is left";
  EXPECT_THROW(TraceWriter((dir / "no-such-dir" / "t.json").string(), c), Error);
  std::filesystem::remove_all(dir);
}

// Summarized one run at a time, the summary is bit for bit the one of the whole set, computed
// here as summarize() did from every record.
TEST(Records, SummaryBuiltRunByRunIsTheWholeSetSummary) {
  std::vector<RunRecord> runs;
  double_enclosure_config(runs);
  runs[1].success = false;  // a failure among the successes: infinite values in the medians
  SummaryBuilder b;
  for (const RunRecord& r : runs) b.add(r);
  const Summary s = b.finish();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lengths, times, queries, query_times, overruns;
  int successes = 0, total_queries = 0;
  double max_overrun = 0.0;
  for (const RunRecord& r : runs) {
    successes += r.success ? 1 : 0;
    lengths.push_back(r.success ? r.path_length : inf);
    times.push_back(r.success ? r.solution_time : inf);
    queries.push_back(r.success ? r.queries : inf);
    total_queries += r.queries;
    max_overrun = std::max(max_overrun, r.max_overrun);
    for (const QueryRecord& q : r.query_records) {
      query_times.push_back(q.planning_time);
      overruns.push_back(q.overrun);
    }
  }
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.successes, successes);
  EXPECT_TRUE(same(s.success_rate, static_cast<double>(successes) / 3));
  EXPECT_TRUE(same(s.median_path_length, median(lengths)));
  EXPECT_TRUE(same(s.median_solution_time, median(times)));
  EXPECT_TRUE(same(s.median_queries, median(queries)));
  EXPECT_EQ(s.total_queries, total_queries);
  EXPECT_TRUE(same(s.median_query_time, median(query_times)));
  EXPECT_TRUE(same(s.max_overrun, max_overrun));
  EXPECT_TRUE(same(s.p99_overrun, quantile(overruns, 0.99)));
}

// Wall-clock fields removed, two traces of the same configuration and seed are identical.
nlohmann::json without_timings(nlohmann::json trace) {
  for (auto& run : trace.at("runs")) {
    run.erase("solution_time");
    run.erase("max_overrun");
    run.erase("preempted");
    for (auto& q : run.at("query_records")) {
      q.erase("planning_time");
      q.erase("overrun");
      q.erase("cpu_time");
    }
  }
  return trace;
}

TEST(Records, SameSeedGivesAnIdenticalTrace) {
  std::vector<RunRecord> a, b, other;
  RunSetConfig c = double_enclosure_config(a);
  double_enclosure_config(b);
  EXPECT_EQ(without_timings(trace_json(c, a)), without_timings(trace_json(c, b)));
  c.seed = 8;
  auto planner = make_planner(c.planner, c.planner_params);
  other.push_back(simulate_run(c.world, *planner, c.options, derive_seed(c.seed, 0)));
  EXPECT_NE(other[0].global_path, a[0].global_path);
}

TEST(Records, BrokenTraceNamesTheFile) {
  const std::string path = temp_path("broken.json");
  write_file_atomically(path, "{\"config\": {}}");
  try {
    read_trace(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  std::filesystem::remove(path);
}

// Every failure to read a trace is a replan::Error naming the file, the field (and, for what
// the JSON parser finds, the line): never a bare nlohmann exception.
TEST(Records, BadTraceFieldsNameTheFieldAndTheLine) {
  std::vector<RunRecord> runs;
  const RunSetConfig c = double_enclosure_config(runs);
  const std::string good = trace_json(c, runs).dump(1);
  const std::string path = temp_path("bad_fields.json");
  auto error_of = [&](const std::string& text) -> std::string {
    write_file_atomically(path, text);
    try {
      read_trace(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from, s.find("\"runs\": ["));  // in the runs, not the config
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  const std::string prefix = "trace file '" + path + "': ";
  // 1e999 overflows a double: the parser's error becomes the field's, with its line.
  const std::string overflow = replaced("\"path_length\": ", "\"path_length\": 1e999, \"was\": ");
  const auto line =
      1 + std::count(overflow.begin(), overflow.begin() + static_cast<long>(overflow.find("1e999")), '\n');
  EXPECT_EQ(error_of(overflow), prefix + "line " + std::to_string(line) +
                                    ": field 'runs[0].path_length': number overflow parsing '1e999'");
  EXPECT_EQ(error_of(replaced("\"queries\": ", "\"queries\": 1e30, \"was\": ")),
            prefix + "field 'runs[0].queries': must be an integer in [0, 2147483647]");
  EXPECT_EQ(error_of(replaced("\"seed\": ", "\"seed\": -1, \"was\": ")),
            prefix + "field 'runs[0].seed': must be an integer in [0, 18446744073709551615]");
  EXPECT_EQ(error_of(replaced("\"outcome\": ", "\"outcome\": 3, \"was\": ")),
            prefix + "field 'runs[0].outcome': must be a string");
  EXPECT_EQ(error_of(replaced("\"status\": \"", "\"status\": \"bogus\\n")),
            prefix + "field 'runs[0].query_records[0].status': unknown status 'bogus\\n" +
                std::string(to_string(runs[0].query_records[0].status)) + "'");
  EXPECT_EQ(error_of(replaced("\"first_query\": 0", "\"first_query\": 5")),
            prefix + "field 'runs[0].query_records[0].sensed.first_query': must be an integer in [0, 0]");
  EXPECT_EQ(error_of("{\"config\": {\"world_toml\": 1}, \"runs\": []}"),
            prefix + "field 'config.world_toml': must be a string");
  EXPECT_EQ(error_of("{\"config\": {\"world_toml\": \"x = 1\"}}"),
            prefix + "world file '" + path + ":config.world_toml': field 'x': unknown key");
  EXPECT_EQ(error_of("[1, 2]"), prefix + "field '(top level)': must be an object");
  // Nesting is bounded while parsing: a deep document would overflow the stack when copied.
  EXPECT_EQ(
      error_of("{\"config\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}"),
      prefix + "line 2: field 'config" +
          [] {
            std::string f;
            for (int i = 0; i < 63; ++i) f += "[0]";
            return f;
          }() +
          "': nested more than 64 deep");
  EXPECT_THAT(error_of("{\"config\": tru}"),
              HasSubstr(prefix + "line 1: field 'config': parse error at line 1"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace replan
