// `replan bench mbm`: arm planners on the MotionBenchMaker problems (benchmarks/mbm.hpp).
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "replan/benchmarks/mbm.hpp"
#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/collision/simd_kernels.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan::cli {

namespace {

constexpr const char* kMbmHelp =
    "usage: replan bench mbm --robot URDF --srdf SRDF --problems DIR [--group NAME] [options]\n\n"
    "One arm planner on every MotionBenchMaker problem under DIR (DIR/FAMILY/requestNNNN.yaml\n"
    "with sceneNNNN.yaml): per family and overall, success, planning time (median, p95), path\n"
    "cost before and after simplification, and how many final paths collide when re-checked\n"
    "against the true scene at --fine-factor x the planner's resolution with unpadded spheres.\n\n"
    "options:\n"
    "  --group NAME          the SRDF group to plan (default: each request's group_name when\n"
    "                        the SRDF defines it, else every movable joint); the robot's\n"
    "                        other joints stay at the request's start values\n"
    "  --planner NAME        rrt-connect (default), rrt-connect-smoothed, rrt-star, eit-star, aorrtc\n"
    "  --param NAME=VALUE    planner parameter (repeatable)\n"
    "  --budget SECONDS      per problem (default 1)\n"
    "  --resolution R        the planner's rake points per unit of joint-space distance (default 32)\n"
    "  --padding M           metres added to every robot sphere against obstacles (default 0)\n"
    "  --coarse-displacement M  certified motions: metres any sphere may move within one\n"
    "                        interval of the adaptive check's coarse level (default 0.2)\n"
    "  --max-intervals N     certified motions: the most intervals one adaptive check visits\n"
    "                        (default 4096)\n"
    "  --uniform             certified motions on a uniform grid instead of adaptive intervals\n"
    "  --max-displacement M  certified motions: metres any sphere may move between check\n"
    "                        points of the uniform grid (default 0.008)\n"
    "  --min-end-inflation M certified motions: the inflation at a motion's end states\n"
    "                        (default 0.0005)\n"
    "  --discrete            discrete motions instead: rake points at --resolution with the\n"
    "                        motion padding (the fine re-check is always discrete)\n"
    "  --motion-padding M    discrete motions (implies --discrete): metres added on top at a\n"
    "                        motion's interior rake points, tapered near a motion end in\n"
    "                        contact (default 0.004)\n"
    "  --fine-factor K       re-check resolution multiple (default 8)\n"
    "  --families A,B        only these families\n"
    "  --limit N             at most N problems per family\n"
    "  --seed S              master seed; problem k uses derive_seed(S, k) (default 1)\n"
    "  --repeats N           solve each problem N times with its seed; time = the median\n"
    "                        (filters preemption on a loaded machine; default 1)\n"
    "  --fresh-planner       construct the planner for every solve, inside the timing\n"
    "  --point-cloud         plan against a cloud sampled from the scene's primitives, padded\n"
    "                        by what its spacing requires; re-check paths against the primitives\n"
    "  --cloud-spacing M     surface point spacing (default 0.02)\n"
    "  --cloud-points N      points per object (overrides the spacing)\n"
    "  --cloud-filter M      filter spacing (default 0 = keep every point)\n"
    "  --cloud-fill M        fill solids for spheres of radius >= M (default: the robot's\n"
    "                        smallest sphere; 0 = surfaces only)\n"
    "  --json FILE           every row (and problem) as JSON\n"
    "  --markdown FILE       the table as Markdown\n"
    "  --quiet               no progress lines\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

int bench_mbm_command(const std::vector<std::string>& argv) {
  Args a("bench mbm", argv,
         {"robot",
          "srdf",
          "problems",
          "planner",
          "param",
          "budget",
          "resolution",
          "padding",
          "motion-padding",
          "fine-factor",
          "families",
          "limit",
          "seed",
          "repeats",
          "cloud-spacing",
          "cloud-points",
          "cloud-filter",
          "cloud-fill",
          "json",
          "markdown",
          "max-displacement",
          "min-end-inflation",
          "coarse-displacement",
          "max-intervals",
          "group"},
         {"help", "quiet", "point-cloud", "fresh-planner", "discrete", "uniform"}, {"param"});
  if (a.has("help")) {
    std::cout << kMbmHelp;
    return 0;
  }
  if (!a.positional().empty())
    throw Error("bench mbm: unexpected argument '" + printable(a.positional()[0]) + "'");
  MbmOptions o;
  const std::string urdf = a.require("robot");
  const std::string srdf = a.get("srdf").value_or("");
  o.problems_dir = a.require("problems");
  o.planner = a.get("planner").value_or("rrt-connect");
  o.params = a.assignments("param");
  resolve_params(find_arm_planner(o.planner), o.params);  // unknown names and ranges fail here
  o.budget = a.number("budget", 1.0);
  if (!(o.budget > 0.0) || o.budget > 3600) throw Error("bench mbm: option '--budget': must be in (0, 3600]");
  o.checker = arm_planning_checker_params();
  o.checker.resolution = a.number("resolution", o.checker.resolution);
  if (!(o.checker.resolution > 0.0) || o.checker.resolution > 1e5)
    throw Error("bench mbm: option '--resolution': must be in (0, 1e5]");
  o.checker.padding = a.number("padding", o.checker.padding);
  if (!(o.checker.padding >= 0.0) || o.checker.padding >= 1.0)
    throw Error("bench mbm: option '--padding': must be in [0, 1) m");
  if (a.has("discrete") || a.has("motion-padding")) {
    o.checker.certified = false;
    o.checker.motion_padding = 0.004;  // the discrete mode's tuned margin
  }
  o.checker.motion_padding = a.number("motion-padding", o.checker.motion_padding);
  if (!(o.checker.motion_padding >= 0.0) || o.checker.motion_padding >= 1.0)
    throw Error("bench mbm: option '--motion-padding': must be in [0, 1) m");
  o.checker.max_displacement = a.number("max-displacement", o.checker.max_displacement);
  if (!(o.checker.max_displacement > 0.0) || o.checker.max_displacement >= 1.0)
    throw Error("bench mbm: option '--max-displacement': must be in (0, 1) m");
  o.checker.min_end_inflation = a.number("min-end-inflation", o.checker.min_end_inflation);
  if (!(o.checker.min_end_inflation >= 1e-6 * o.checker.max_displacement) ||
      !(o.checker.min_end_inflation <= 0.5 * o.checker.max_displacement))
    throw Error("bench mbm: option '--min-end-inflation': must be in [1e-6, 0.5] x the max displacement");
  if (a.has("uniform")) o.checker.adaptive = false;
  o.checker.coarse_displacement = a.number("coarse-displacement", o.checker.coarse_displacement);
  if (!(o.checker.coarse_displacement > 0.0) || o.checker.coarse_displacement >= 10.0)
    throw Error("bench mbm: option '--coarse-displacement': must be in (0, 10) m");
  o.checker.max_intervals = a.integer<int>("max-intervals", o.checker.max_intervals, 1, 1 << 20);
  o.fine_factor = a.integer<int>("fine-factor", 8, 1, 1000);
  if (auto f = a.get("families")) o.families = split(*f);
  o.limit = a.integer<int>("limit", 0, 0, std::numeric_limits<int>::max());  // 0: no limit
  o.seed = a.integer<std::uint64_t>("seed", 1);
  o.repeats = a.integer<int>("repeats", 1, 1, 1000);
  o.point_cloud = a.has("point-cloud");
  o.fresh_planner = a.has("fresh-planner");
  o.cloud.spacing = a.number("cloud-spacing", 0.02);
  if (!(o.cloud.spacing > 0.0) || o.cloud.spacing > 1.0)
    throw Error("bench mbm: option '--cloud-spacing': must be in (0, 1] m");
  o.cloud.points_per_object = a.integer<int>("cloud-points", 0, 0, 1000000);  // 0: by the spacing
  o.cloud.filter_spacing = a.number("cloud-filter", 0.0);
  if (!(o.cloud.filter_spacing >= 0.0) || o.cloud.filter_spacing > 1.0)
    throw Error("bench mbm: option '--cloud-filter': must be in [0, 1] m");
  if (auto f = a.get("cloud-fill")) {
    o.cloud.fill_radius = parse_number(*f, "option '--cloud-fill'");
    if (!(o.cloud.fill_radius >= 0.0) || o.cloud.fill_radius > 1.0)
      throw Error("bench mbm: option '--cloud-fill': must be in [0, 1] m");
  }
  const bool quiet = a.has("quiet");

  const RobotDescription robot = load_robot_description(urdf, srdf);
  const std::string group = a.get("group").value_or("");
  if (!group.empty()) group_joints(robot, group);  // an unknown group fails before any problem
  std::size_t warned = 0;                          // the report's warnings printed so far
  const MbmReport report = run_mbm(robot, group, o, [&](const MbmProblemResult& r) {
    if (quiet) return;
    std::cerr << "  " << r.family << "/" << r.id << ": " << r.status;
    if (!r.invalid_reason.empty()) std::cerr << " (" << r.invalid_reason << ")";
    if (r.status == "solved")
      std::cerr << " " << r.time_us << " us, cost " << r.cost << " -> " << r.cost_simplified
                << (r.fine_invalid ? ", FINE-INVALID" : "") << (r.true_collision ? ", TRUE-COLLISION" : "");
    std::cerr << "\n";
  });
  for (; warned < report.warnings.size(); ++warned)
    std::cerr << "warning: " << report.warnings[warned] << "\n";
  const std::string table = mbm_markdown(report, o);
  std::cout << table;
  if (auto f = a.get("markdown")) write_file_atomically(*f, table);
  if (auto f = a.get("json")) {
    nlohmann::json j;
    j["version"] = replan_version();
    j["simd_kernel"] = default_simd_kernel().name;
    j["group"] = group;
    j["warnings"] = report.warnings;
    j["options"] = {
        {"robot", urdf},
        {"srdf", srdf},
        {"problems", o.problems_dir},
        {"planner", o.planner},
        {"params", resolve_params(find_arm_planner(o.planner), o.params)},
        {"budget", o.budget},
        {"resolution", o.checker.resolution},
        {"padding", o.checker.padding},
        {"certified", o.checker.certified},
        {"adaptive", o.checker.adaptive},
        {"coarse_displacement", o.checker.coarse_displacement},
        {"max_intervals", o.checker.max_intervals},
        {"max_displacement", o.checker.max_displacement},
        {"min_end_inflation", o.checker.min_end_inflation},
        {"motion_padding", o.checker.motion_padding},
        {"motion_padding_taper", o.checker.motion_padding_taper},
        {"end_refinement", o.checker.end_refinement},
        {"self_collision", o.checker.self_collision},
        {"fine_factor", o.fine_factor},
        {"seed", o.seed},
        {"repeats", o.repeats},
        {"fresh_planner", o.fresh_planner},
        {"families", o.families},
        {"limit", o.limit},
        {"point_cloud", o.point_cloud},
        {"cloud_spacing", o.cloud.spacing},
        {"cloud_points", o.cloud.points_per_object},
        {"cloud_filter", o.cloud.filter_spacing},
        {"cloud_fill", o.cloud.fill_radius},
        {"simplifier",
         {{"smoothing_passes", o.simplifier.smoothing_passes}, {"cut_fraction", o.simplifier.cut_fraction}}}};
    for (const MbmRow& r : report.rows) {
      nlohmann::json row = {{"family", r.family},
                            {"problems", r.problems},
                            {"invalid_problems", r.invalid_problems},
                            {"solved", r.solved},
                            {"median_time_us", num(r.median_time_us)},
                            {"p95_time_us", num(r.p95_time_us)},
                            {"max_time_us", num(r.max_time_us)},
                            {"median_simplify_us", num(r.median_simplify_us)},
                            {"median_build_us", num(r.median_build_us)},
                            {"median_cost", num(r.median_cost)},
                            {"median_cost_simplified", num(r.median_cost_simplified)},
                            {"fine_invalid", r.fine_invalid},
                            {"fine_invalid_raw", r.fine_invalid_raw}};
      if (o.point_cloud) {
        row["true_collisions"] = r.true_collisions;
        row["median_padding"] = num(r.median_padding);
        row["median_kept_points"] = num(r.median_kept_points);
        row["median_sample_us"] = num(r.median_sample_us);
        row["median_filter_us"] = num(r.median_filter_us);
        row["median_capt_build_us"] = num(r.median_build_us);
      }
      j["rows"].push_back(row);
    }
    for (const MbmProblemResult& p : report.problems)
      j["problems"].push_back({{"family", p.family},
                               {"id", p.id},
                               {"valid", p.valid},
                               {"status", p.status},
                               {"invalid_reason", p.invalid_reason},
                               {"time_us", p.time_us},
                               {"simplify_us", p.simplify_us},
                               {"build_us", p.build_us},
                               {"cost", p.cost},
                               {"cost_simplified", p.cost_simplified},
                               {"iterations", p.iterations},
                               {"fine_invalid", p.fine_invalid},
                               {"true_collision", p.true_collision}});
    write_file_atomically(*f, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace replan::cli
