// The replan command-line tool: `replan run` simulates incremental planning runs, `replan
// world` exports and checks world files. Every user error ends in one line on stderr,
// "replan: error: ...", and exit status 2; anything else is a bug: "replan: internal error: ...",
// exit status 3.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/collision/simd_kernels.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/config.hpp"
#include "replan/incremental/realtime.hpp"
#include "replan/incremental/records_json.hpp"
#include "replan/incremental/trace_svg.hpp"

namespace replan::cli {
namespace {

std::string worlds_help() {
  return "  wall-gap            a wall across X with one 0.04 gap at y = 0; sensor range 0.075\n"
         "  double-enclosure    start and goal in enclosures open away from each other; 0.05\n"
         "  random-rectangles   20 random rectangles, identified by --world-seed; 0.1\n"
         "  FILE.toml           any world file (see docs/worlds-and-sensing.md)\n";
}

}  // namespace

std::string planners_help(const std::vector<PlannerSpec>& catalog) {
  std::ostringstream s;
  for (const auto& p : catalog) {
    s << "  " << p.name << "  (" << p.display_name << "): " << p.summary << "\n";
    for (const auto& q : p.params)
      s << "      " << q.name << " = " << q.default_value << "  " << q.doc << "\n";
  }
  return s.str();
}

namespace {

const char* kMainHelp =
    "replan: real-time incremental motion planning by independent replanning.\n\n"
    "usage:\n"
    "  replan run --world W --planner P [options]   simulate incremental planning runs\n"
    "  replan world export --world W [--world-seed N] [--out FILE]   write a world file\n"
    "  replan world check FILE                      validate a world file\n"
    "  replan bench convergence [options]           single-query convergence of every planner\n"
    "  replan plot TRACE.json [--run K] --out FILE.svg   draw run K (default 0) of a trace\n"
    "  replan experiment run|report|merge|export|status ...   experiment files, results database,\n"
    "                                               tables and figures ('replan experiment --help')\n"
    "  replan arm demo [--scenario S] [--planner P] [--seed N] [--summary F] [--html F]\n"
    "                                               the FR3 replanning around moving obstacles\n"
    "  replan arm experiment FILE.toml              many arm runs into a results database, a report\n"
    "  replan arm view TRACE.json --out PAGE.html   a 3D replay page of an arm trace\n"
    "                                               ('replan arm --help' lists the arm commands)\n"
    "  replan --version\n\n"
    "'replan run --help' lists the options.\n\n";

const char* kRunHelp =
    "usage: replan run --world W --planner P [options]\n\n"
    "Simulates Sabbadini et al.'s incremental loop: plan from the robot's position with what it\n"
    "has sensed, follow the path to the edge of the sensed disc, sense, plan again.\n\n"
    "options:\n"
    "  --world W          built-in world name or world file (required)\n"
    "  --world-seed N     seed of a random-rectangles world (default 1)\n"
    "  --planner P        planner name (required)\n"
    "  --param NAME=VALUE planner parameter (repeatable)\n"
    "  --budget SECONDS   planning budget per query (default 0.001)\n"
    "  --runs N           number of runs (default 1)\n"
    "  --seed S           master seed; run k uses a seed derived from S and k (default 1)\n"
    "  --max-queries N    a run that needs more queries fails (default 1000)\n"
    "  --sensor-range R   override the world's sensor range\n"
    "  --tau SECONDS      retrospective horizon in robot time (default: infinite)\n"
    "  --robot-speed V    robot speed, units per second of robot time (default 1)\n"
    "  --trace FILE       write every run's queries as JSON\n"
    "  --summary FILE     write the summary as a JSON object\n"
    "  --svg FILE         draw the first run as SVG\n"
    "  --realtime         pin to one CPU, try SCHED_FIFO and mlockall; says what it got on\n"
    "                     stderr and records it (a missing privilege is reported, not fatal)\n"
    "  --quiet            print only the summary line\n\n"
    "A query whose wall time exceeds its CPU time by more than half the budget is counted as\n"
    "preempted: the machine's load, not the planner, set its timing.\n\n";

World load_world(const std::string& spec, std::uint64_t world_seed) {
  if (is_builtin_world(spec)) return make_builtin_world(spec, world_seed);
  if (spec.find('.') == std::string::npos && spec.find('/') == std::string::npos)
    throw Error("unknown world '" + printable(spec) +
                "' (built-in: wall-gap, double-enclosure, random-rectangles; or a .toml file)");
  return load_world_file(spec);
}

std::string format_summary(const RunSetConfig& c, const Summary& s) {
  auto num = [](double v, const char* unit) {
    if (!std::isfinite(v)) return std::string("inf");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g%s", v, unit);
    return std::string(buf);
  };
  std::ostringstream o;
  o << c.world.name << (c.world.seed ? " #" + std::to_string(c.world.seed) : "") << " | "
    << find_planner(c.planner).display_name << " | budget " << num(c.options.budget, " s") << " | " << s.runs
    << " runs | success " << num(100.0 * s.success_rate, "%") << " | median path length "
    << num(s.median_path_length, "") << " | median solution time " << num(s.median_solution_time, " s")
    << " | median queries " << num(s.median_queries, "") << " | median query time "
    << num(s.median_query_time * 1e6, " us") << " | max overrun " << num(s.max_overrun * 1e6, " us")
    << " | preempted " << s.preempted_queries << " (" << num(100.0 * s.preempted_fraction, "%") << ")";
  return o.str();
}

// "world: planner, budget B s" from a run set's configuration (a trace's is checked by
// read_trace; a planner this build lacks is named as written).
std::string plot_title(const nlohmann::json& config) {
  auto text = [&](const char* key) {
    const auto it = config.find(key);
    return it != config.end() && it->is_string() ? it->get<std::string>() : std::string("?");
  };
  std::string planner = text("planner");
  for (const auto& p : planner_catalog())
    if (p.name == planner) planner = p.display_name;
  std::ostringstream t;
  t << printable(text("world_name")) << ": " << printable(planner);
  if (const auto b = config.find("budget"); b != config.end() && b->is_number())
    t << ", budget " << b->get<double>() << " s";
  return t.str();
}

int run_command(const std::vector<std::string>& argv) {
  Args a("run", argv,
         {"world", "world-seed", "planner", "param", "budget", "runs", "seed", "max-queries", "sensor-range",
          "tau", "robot-speed", "trace", "summary", "svg"},
         {"help", "quiet", "realtime"}, {"param"});
  if (a.has("help")) {
    std::cout << kRunHelp << "worlds:\n"
              << worlds_help() << "\nplanners and parameters:\n"
              << planners_help(planner_catalog());
    return 0;
  }
  if (!a.positional().empty()) throw Error("run: unexpected argument '" + printable(a.positional()[0]) + "'");
  RunSetConfig c;
  c.world_source = a.require("world");
  c.world = load_world(c.world_source, a.integer<std::uint64_t>("world-seed", 1));
  c.planner = a.require("planner");
  c.planner_params = resolve_params(find_planner(c.planner), a.assignments("param"));
  c.options.budget = a.number("budget", 0.001);
  if (c.options.budget > experiments::kMaxBudgetSeconds)
    throw Error("run: option '--budget': at most " +
                std::to_string(static_cast<int>(experiments::kMaxBudgetSeconds)) + " s");
  c.runs = a.integer<int>("runs", 1, 1, 10000000);
  c.seed = a.integer<std::uint64_t>("seed", 1);
  c.options.max_queries = a.integer<int>("max-queries", 1000, 1, 100000000);
  // The world's scale (world_file.hpp) bounds what a run may override.
  c.options.sensor_range = a.number("sensor-range", 0.0, kWorldMinSensorRange, kWorldMaxSensorRange);
  c.options.tau = a.number("tau", c.options.tau);
  c.options.robot_speed = a.number("robot-speed", 1.0, kMinRobotSpeed, kMaxRobotSpeed);
  validate(c.options);

  auto planner = make_planner(c.planner, c.planner_params);
  const bool quiet = a.has("quiet");
  if (a.has("realtime")) {
    c.realtime = enable_realtime(1, "run").description;
    std::cerr << c.realtime << "\n";
  }
  // Each run is summarized and traced as it finishes, then dropped: what stays is a few numbers
  // per run and per query, whatever --runs is. The trace appears whole at the end, or not at all.
  SummaryBuilder summary;
  std::optional<TraceWriter> trace;
  if (auto f = a.get("trace")) trace.emplace(*f, c);
  std::optional<RunRecord> first_run;  // for --svg
  for (int k = 0; k < c.runs; ++k) {
    RunRecord r = simulate_run(c.world, *planner, c.options, derive_seed(c.seed, k));
    summary.add(r);
    if (trace) trace->add(r);
    if (k == 0 && a.has("svg")) first_run = std::move(r);
    if (!quiet && c.runs >= 10 && (k + 1) % std::max(1, c.runs / 10) == 0)
      std::cerr << "  " << (k + 1) << "/" << c.runs << " runs\n";
  }
  const Summary s = summary.finish();
  std::cout << format_summary(c, s) << "\n";
  if (auto f = a.get("summary")) write_file_atomically(*f, summary_json(c, s).dump(2) + "\n");
  if (trace) trace->commit();
  if (auto f = a.get("svg"))
    write_file_atomically(*f, run_to_svg(c.world, *first_run, plot_title(config_json(c))));
  return 0;
}

int world_command(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help") {
    std::cout << "usage:\n  replan world export --world W [--world-seed N] [--out FILE]\n"
                 "  replan world check FILE\n\nworlds:\n"
              << worlds_help();
    return argv.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "export") {
    Args a("world export", rest, {"world", "world-seed", "out"});
    const World w = load_world(a.require("world"), a.integer<std::uint64_t>("world-seed", 1));
    const std::string text = world_to_toml(w);
    if (auto out = a.get("out"))
      write_file_atomically(*out, text);
    else
      std::cout << text;
    return 0;
  }
  if (argv[0] == "check") {
    if (rest.size() != 1) throw Error("world check: expects exactly one FILE");
    const World w = load_world_file(rest[0]);
    std::cout << rest[0] << ": ok (" << w.obstacles.size() << " obstacles, goal reachable)\n";
    return 0;
  }
  throw Error("world: unknown subcommand '" + printable(argv[0]) + "' (export, check)");
}

int plot_command(const std::vector<std::string>& argv) {
  Args a("plot", argv, {"run", "out"}, {"help"});
  if (a.has("help") || a.positional().size() != 1) {
    std::cout << "usage: replan plot TRACE.json [--run K] --out FILE.svg\n";
    return a.has("help") ? 0 : 2;
  }
  const std::string out = a.require("out");
  const auto k = a.integer<std::uint64_t>("run", 0);  // options first, then files
  const Trace t = read_trace(a.positional()[0]);
  if (k >= t.runs.size())
    throw Error("plot: option '--run': " + std::to_string(k) + " is past the trace's " +
                std::to_string(t.runs.size()) + " runs");
  write_file_atomically(out, run_to_svg(t.world, t.runs[k], plot_title(t.config)));
  return 0;
}

int main_impl(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    std::cout << kMainHelp << "worlds:\n"
              << worlds_help() << "\nplanners and parameters:\n"
              << planners_help(planner_catalog());
    return argv.empty() ? 2 : 0;
  }
  if (argv[0] == "--version") {
    std::cout << "replan " << replan_version() << "\n" << simd_kernel_summary() << "\n";
    return 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "run") return run_command(rest);
  if (argv[0] == "world") return world_command(rest);
  if (argv[0] == "plot") return plot_command(rest);
  if (argv[0] == "bench") return bench_command(rest);
  if (argv[0] == "experiment") return experiment_command(rest);
  if (argv[0] == "arm") return arm_command(rest);
  throw Error("unknown command '" + printable(argv[0]) + "' (see 'replan --help')");
}

}  // namespace
}  // namespace replan::cli

int main(int argc, char** argv) {
  try {
    return replan::cli::main_impl(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const replan::Error& e) {
    // One line whatever the message echoes (a name with a newline from any reader).
    std::cerr << "replan: error: " << replan::printable(e.what(), 8192) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "replan: internal error: " << replan::printable(e.what(), 8192) << "\n";
    return 3;
  }
}
