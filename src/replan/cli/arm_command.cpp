// `replan arm demo | scenarios | experiment | view`: replanning around moving obstacles
// (arm/replanning.hpp).
#include <iomanip>
#include <iostream>

#include <filesystem>
#include <limits>
#include <system_error>

#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/arm_experiment.hpp"
#include "replan/robots/fr3_model.hpp"
#include "replan/viewer/trace_json.hpp"
#include "replan/viewer/viewer_page.hpp"

namespace replan::cli {

namespace {

constexpr const char* kArmHelp =
    "usage: replan arm demo [options]        one run: summary, trace (and a viewer page)\n"
    "       replan arm scenarios             the built-in scenarios\n"
    "       replan arm experiment FILE ...   many runs into a results database, and a report\n"
    "       replan arm report DB [--out F.md]  the report again, from the database\n"
    "       replan arm params                the replanning and planner parameters, defaults\n"
    "       replan arm view TRACE --out PAGE.html\n";

constexpr const char* kDemoHelp =
    "usage: replan arm demo [options]\n\n"
    "The FR3 replans from scratch every control period around obstacles moving on trajectories\n"
    "it is not told, seeing them only through a simulated depth camera; afterwards an\n"
    "independent audit checks the executed motion against the true obstacles.\n\n"
    "options:\n"
    "  --scenario NAME|FILE  box-crossing (default), swinging-sphere, blocking-box, or a .yaml\n"
    "  --seed S              variation S of the scenario (0 = nominal) and the run's seed (default 1)\n"
    "  --planner NAME        aorrtc (default), rrt-connect-smoothed, eit-star, rrt-connect, rrt-star\n"
    "  --param NAME=VALUE    planner parameter (repeatable; see 'replan bench mbm --help')\n"
    "  --budget S            planning budget per cycle, s of wall time (default 0.005)\n"
    "  --iterations N        stop each plan after N planner iterations instead (repeatable runs)\n"
    "  --period S            control period (default 0.02)\n"
    "  --speed-bound V       m/s the map assumes obstacles never exceed (default 0.6)\n"
    "  --noise M             camera range noise, standard deviation in m (default: the scenario's)\n"
    "  --shadow M            space assumed occupied behind each seen point (default 0.3)\n"
    "  --spacing M           the filtered cloud keeps points at least M apart (default 0.03)\n"
    "  --set NAME=VALUE      any replanning parameter (repeatable; 'replan arm params' lists them)\n"
    "  --robot URDF --srdf SRDF   another robot (default: the built-in FR3)\n"
    "  --group NAME          the SRDF group it plans (default: every movable joint); the\n"
    "                        others stay at 0, clamped into their limits\n"
    "  --summary FILE.json   the run's metrics\n"
    "  --trace FILE.json     the whole run for the viewer (default arm-demo.trace.json)\n"
    "  --record-cloud        trace frames carry the filtered cloud\n"
    "  --html FILE.html      also write the viewer page\n";

RobotModel robot_from(const Args& a) {
  if (!a.has("robot")) {
    if (a.has("srdf")) throw Error("arm demo: --srdf needs --robot");
    if (a.has("group")) throw Error("arm demo: --group needs --robot");
    return builtin_fr3();
  }
  RobotModel m = make_robot_model(load_robot_description(a.require("robot"), a.get("srdf").value_or("")),
                                  a.get("group").value_or(""));
  for (const std::string& w : m.warnings) std::cerr << "warning: " << w << "\n";
  return m;
}

int demo(const std::vector<std::string>& argv) {
  for (const std::string& s : argv)
    if (s == "--help" || s == "-h") {
      std::cout << kDemoHelp;
      return 0;
    }
  const Args a("arm demo", argv,
               {"scenario", "seed", "planner", "budget", "iterations", "period", "speed-bound", "noise",
                "shadow", "spacing", "robot", "srdf", "group", "summary", "trace", "html", "param", "set"},
               {"record-cloud"}, {"param", "set"});
  if (!a.positional().empty())
    throw Error("arm demo: unexpected argument '" + printable(a.positional().front()) + "'");
  if (a.has("html") && !viewer_available()) (void)viewer_html("", "");  // says how to get the viewer
  const RobotModel robot = robot_from(a);
  const ScenarioSpec spec = load_scenario(a.get("scenario").value_or("box-crossing"));
  const auto seed = a.integer<std::uint64_t>("seed", 1);
  ArmScenario scenario = vary_scenario(spec, seed);
  if (a.has("noise")) scenario.camera.noise_stddev = a.number("noise", 0.0);
  ArmReplanningParams p;
  p.planner = a.get("planner").value_or("aorrtc");
  p.planner_params = a.assignments("param");
  p.planning_budget = a.number("budget", p.planning_budget);
  p.planning_iterations = a.number("iterations", 0);
  p.control_period = a.number("period", p.control_period);
  p.obstacle_speed_bound = a.number("speed-bound", p.obstacle_speed_bound);
  p.shadow_depth = a.number("shadow", p.shadow_depth);
  p.cloud_spacing = a.number("spacing", p.cloud_spacing);
  p.record_cloud = a.has("record-cloud");
  for (const auto& [name, value] : a.assignments("set")) set_replanning_param(p, name, value, "--set");

  const ArmRunResult r = run_arm_replanning(robot, scenario, p, seed);
  const nlohmann::json trace = arm_trace_json(r, scenario, robot, p);
  const std::string trace_path = a.get("trace").value_or("arm-demo.trace.json");
  write_file_atomically(trace_path, trace.dump() + "\n");
  if (a.has("summary")) write_file_atomically(a.require("summary"), trace["summary"].dump(2) + "\n");
  if (a.has("html"))
    write_file_atomically(a.require("html"),
                          viewer_html(trace.dump(), "replan arm demo: " + r.scenario + ", " + r.planner));

  std::cout << std::fixed << std::setprecision(1);
  std::cout << "scenario " << r.scenario << ", planner " << r.planner << ", seed " << r.seed << "\n"
            << "  reached goal:   " << (r.reached_goal ? "yes" : "no") << ", after " << std::setprecision(2)
            << r.time_to_goal << " s (stopped " << r.stopped_time << " s, " << r.failed_plans << " of "
            << r.cycles << " plans failed, " << r.evasions << " evasions)\n"
            << "  path length:    " << r.path_length << " rad\n"
            << std::setprecision(2) << "  planning:       p50 " << 1e3 * r.planning_p50 << " ms, p99 "
            << 1e3 * r.planning_p99 << " ms\n"
            << "  cycle:          p50 " << 1e3 * r.cycle_p50 << " ms, p99 " << 1e3 * r.cycle_p99 << " ms, "
            << r.overruns << " over the period (cloud filter p50 " << 1e3 * r.filter_p50 << " ms, CAPT p50 "
            << 1e3 * r.capt_p50 << " ms, " << std::setprecision(0) << r.points_p50 << " points)\n"
            << std::setprecision(1) << "  map padding:    " << 1e3 * r.sensor_padding << " mm sensor + "
            << 1e3 * r.speed_padding << " mm obstacle motion\n"
            << "  audit:          " << r.audit.collisions << " collisions with the true obstacles over "
            << r.audit.samples << " samples; closest " << 1e3 * r.audit.min_clearance << " mm\n";
  if (r.audit.collisions > 0)
    std::cout << "  first contact:  " << r.audit.first_collision << " at t = " << std::setprecision(3)
              << r.audit.first_collision_time << " s\n";
  std::cout << "  trace:          " << trace_path << "\n";
  if (a.has("html")) std::cout << "  viewer page:    " << a.require("html") << "\n";
  return 0;
}

constexpr const char* kExperimentHelp =
    "usage: replan arm experiment FILE.toml [--db FILE.db] [--report FILE.md] [--max-runs N]\n"
    "                             [--shard K/N] [--quiet]\n\n"
    "Runs every scenario x planner x budget x seed of the experiment file that the results\n"
    "database lacks (an interrupted experiment resumes), then writes the report, rebuilt from the\n"
    "database. Defaults: --db results/<name>.arm.db, --report results/<name>.arm.md.\n"
    "--shard K/N runs only run i with i % N == K - 1; shards may run into one --db at once.\n"
    "The file format is in docs/arm-replanning.md.\n";

int experiment(const std::vector<std::string>& argv) {
  for (const std::string& s : argv)
    if (s == "--help" || s == "-h") {
      std::cout << kExperimentHelp;
      return 0;
    }
  const Args a("arm experiment", argv, {"db", "report", "max-runs", "shard", "robot", "srdf", "group"},
               {"quiet"});
  if (a.positional().size() != 1) throw Error("arm experiment: expected one experiment file (see --help)");
  const long max_runs = a.integer<long>("max-runs", -1, 0, std::numeric_limits<long>::max());  // -1: all
  const experiments::Shard shard =
      a.has("shard") ? experiments::parse_shard(a.require("shard")) : experiments::Shard{};
  const ArmExperimentConfig c = load_arm_experiment(a.positional().front());
  const RobotModel robot = robot_from(a);
  const std::string db = a.get("db").value_or("results/" + c.name + ".arm.db");
  const std::string report = a.get("report").value_or("results/" + c.name + ".arm.md");
  for (const std::string& f : {db, report})
    if (const auto dir = std::filesystem::path(f).parent_path(); !dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec)
        throw Error("arm experiment: cannot create the directory '" + printable(dir.string(), 1000) +
                    "': " + ec.message());
    }
  std::string command = "replan arm experiment";
  for (const std::string& s : argv) command += " " + s;
  const ArmExperimentProgress p =
      run_arm_experiment(c, db, robot, command, std::cout, a.has("quiet"), max_runs, shard);
  write_file_atomically(report, arm_report_markdown(db));
  std::cout << "arm experiment '" << c.name << "': " << p.ran << " runs now, " << p.already_done
            << " already in the database, " << (p.total - p.ran - p.already_done) << " left, of " << p.total
            << "\n  database: " << db << "\n  report:   " << report << "\n";
  return 0;
}

int report(const std::vector<std::string>& argv) {
  const Args a("arm report", argv, {"out"}, {});
  if (a.positional().size() != 1) throw Error("arm report: expected one results database");
  const std::string text = arm_report_markdown(a.positional().front());
  if (a.has("out"))
    write_file_atomically(a.require("out"), text);
  else
    std::cout << text;
  return 0;
}

int params_list() {
  const ArmReplanningParams defaults;
  const nlohmann::json j = arm_params_json(defaults);
  for (const std::string& n : replanning_param_names())
    std::cout << n << " = " << (j.contains(n) ? j[n].dump() : std::string("?")) << "\n";
  std::cout << "\nplanners (--planner P, --param NAME=VALUE):\n" << planners_help(arm_planner_catalog());
  return 0;
}

int scenarios() {
  for (const std::string& name : builtin_scenario_names()) {
    const ScenarioSpec s = builtin_scenario(name);
    std::cout << name << ": " << s.nominal.obstacles.size() << " moving obstacle(s), up to "
              << std::setprecision(2) << s.nominal.max_obstacle_speed() << " m/s, " << s.nominal.duration
              << " s\n";
  }
  return 0;
}

}  // namespace

int arm_command(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    std::cout << kArmHelp;
    return argv.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "demo") return demo(rest);
  if (argv[0] == "scenarios") return scenarios();
  if (argv[0] == "experiment") return experiment(rest);
  if (argv[0] == "report") return report(rest);
  if (argv[0] == "params") return params_list();
  if (argv[0] == "view") return arm_view_command(rest);
  throw Error("unknown arm command '" + printable(argv[0]) +
              "' (demo, scenarios, experiment, report, params, view)");
}

}  // namespace replan::cli
