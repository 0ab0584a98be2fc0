#include "replan/benchmarks/mbm.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include "replan/benchmarks/motion_request.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/collision/simd_kernels.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"
#include "replan/core/statistics.hpp"
#include "replan/planners/simplifier.hpp"
#include "replan/robots/state_diagnosis.hpp"

#include "replan/collision/cloud_scene.hpp"

namespace replan {

namespace {

double seconds_to_us(double s) { return s * 1e6; }

// The planner kept between problems (its buffers warm, as a robot's planner is), with the
// dimension it was made for: problems of another group get a planner of their own.
struct PlannerSlot {
  int dim = 0;
  std::shared_ptr<void> planner;
};

// One problem in dimension D (the robot's joint count), with the slot's planner unless every
// solve gets a fresh one.
template <int D>
void run_problem(const RobotModel& robot, const MotionRequest& request, const Scene& truth,
                 const MbmOptions& o, std::size_t k, PlannerSlot& slot, MbmProblemResult& r) {
  if (slot.dim != D) slot = {D, std::shared_ptr<ArmPlanner<D>>(make_arm_planner<D>(o.planner, o.params))};
  auto planner = std::static_pointer_cast<ArmPlanner<D>>(slot.planner);
  ArmCheckerParams fine_params = o.checker;
  fine_params.resolution = o.checker.resolution * o.fine_factor;
  fine_params.padding = 0.0;
  fine_params.motion_padding = 0.0;
  fine_params.certified = false;  // an independent check: the discrete rake at the fine resolution
  // The truth: unpadded robot, true primitives, fine resolution.
  const ArmChecker<D> true_fine(robot, truth, fine_params);
  const Problem<D> problem = arm_problem(true_fine, request.start, request.goal);
  r.valid = true_fine.state_valid(problem.start) && true_fine.state_valid(problem.goal);
  if (!r.valid) {
    const std::string start = explain_invalid_state(robot, truth, request.start);
    r.invalid_reason =
        !start.empty() ? "start: " + start : "goal: " + explain_invalid_state(robot, truth, request.goal);
  }

  Scene planned_scene = truth;
  ArmCheckerParams plan_params = o.checker;
  if (o.point_cloud) {
    // Filled clouds see every robot sphere wholly inside a solid (cloud_scene.hpp).
    double smallest_sphere = 1e300;
    for (const RobotSphere& sp : robot.spheres) smallest_sphere = std::min(smallest_sphere, sp.radius);
    CloudSceneParams cp;
    cp.spacing = o.cloud.spacing;
    cp.points_per_object = o.cloud.points_per_object;
    cp.filter_spacing = o.cloud.filter_spacing;
    cp.fill_radius = o.cloud.fill_radius >= 0.0 ? o.cloud.fill_radius : smallest_sphere;
    const CloudScene cloud = make_cloud_scene(truth, cp);
    planned_scene = cloud.scene;
    r.padding = cloud.padding;
    plan_params.padding += cloud.padding;
    r.raw_points = cloud.raw_points;
    r.kept_points = cloud.kept_points;
    r.sample_us = seconds_to_us(cloud.sample_seconds);
    r.filter_us = seconds_to_us(cloud.filter_seconds);
  }
  const Stopwatch build;
  const ArmChecker<D> checker(robot, planned_scene, plan_params);
  r.build_us = seconds_to_us(build.seconds());
  if (!r.valid) {
    r.status = "invalid_problem";
    return;
  }
  // Repeats plan the same query with the same seed (the same work when no deadline
  // intervenes); the median time filters out preemption on a loaded machine.
  PlanResult<D> result;
  std::vector<double> times;
  for (int rep = 0; rep < std::max(1, o.repeats); ++rep) {
    Rng rng(derive_seed(o.seed, k));
    const Stopwatch plan;
    if (o.fresh_planner) planner = make_arm_planner<D>(o.planner, o.params);  // timed: set-up
    PlanResult<D> res = planner->solve(problem, checker, Deadline::in(o.budget), rng);
    times.push_back(seconds_to_us(plan.seconds()));
    if (rep == 0) result = std::move(res);
  }
  r.time_us = quantile(times, 0.5);
  r.status = std::string(to_string(result.status));
  r.iterations = result.iterations;
  if (!result.solved()) return;
  r.cost = path_length(result.path);
  Path<D> path = result.path, scratch;
  const Stopwatch simplify;
  simplify_path(path, checker, o.simplifier, Deadline::in(o.budget), scratch);
  r.simplify_us = seconds_to_us(simplify.seconds());
  r.cost_simplified = path_length(path);
  if (o.point_cloud) {
    const ArmChecker<D> planned_fine(robot, planned_scene, fine_params);
    r.fine_invalid = !arm_path_valid(planned_fine, path);
    r.fine_invalid_raw = !arm_path_valid(planned_fine, result.path);
    r.true_collision = !arm_path_valid(true_fine, path);
  } else {
    r.fine_invalid = !arm_path_valid(true_fine, path);
    r.fine_invalid_raw = !arm_path_valid(true_fine, result.path);
  }
  if (path.front() != problem.start || path.back() != problem.goal) r.fine_invalid = true;
}

}  // namespace

MbmReport run_mbm(const RobotDescription& robot, const std::string& group, const MbmOptions& o,
                  const std::function<void(const MbmProblemResult&)>& progress) {
  if (!(o.budget > 0.0)) throw Error("bench mbm: budget must be positive");
  if (o.fine_factor < 1) throw Error("bench mbm: fine factor must be at least 1");
  check_arm_planner(o.planner, o.params);
  std::vector<MbmProblemFiles> files = list_mbm_problems(o.problems_dir);
  if (!o.families.empty()) {
    const std::set<std::string> want(o.families.begin(), o.families.end());
    std::set<std::string> have;
    for (const auto& f : files) have.insert(f.family);
    for (const auto& w : want)
      if (!have.count(w))
        throw Error("bench mbm: option '--families': no family '" + w + "' in '" + o.problems_dir + "'");
    std::erase_if(files, [&](const MbmProblemFiles& f) { return !want.count(f.family); });
  }
  if (o.limit > 0) {
    std::map<std::string, int> seen;
    std::erase_if(files, [&](const MbmProblemFiles& f) { return ++seen[f.family] > o.limit; });
  }

  MbmReport report;
  std::set<std::string> seen_warnings;
  int requests_warned = 0;
  constexpr int kRequestWarningsShown = 3;
  PlannerSlot planner;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const MbmProblemFiles& f = files[k];
    MbmProblemResult r;
    r.family = f.family;
    r.id = f.id;
    // No group given: the request's own, when the SRDF defines it (MoveIt's requests name theirs).
    std::string planned = group;
    if (planned.empty()) {
      const std::string named = load_request_group(f.request_file);
      if (robot.find_group(named) != nullptr) planned = named;
    }
    const MotionRequest request = load_motion_request(f.request_file, robot, planned);
    const RobotModel model = make_robot_model(robot, planned, request.held);
    for (const std::string& w : model.warnings)
      if (seen_warnings.insert(w).second) report.warnings.push_back(w);
    if (!request.warnings.empty() && ++requests_warned <= kRequestWarningsShown)
      report.warnings.insert(report.warnings.end(), request.warnings.begin(), request.warnings.end());
    const Scene truth = load_moveit_scene(f.scene_file);
    dispatch_arm_dim(model.dof(), "bench mbm: robot '" + model.name + "'", [&](auto dim) {
      run_problem<decltype(dim)::value>(model, request, truth, o, k, planner, r);
    });
    if (progress) progress(r);
    report.problems.push_back(std::move(r));
  }
  // A self-collision pair that makes many problems invalid is likely a missing SRDF entry.
  std::map<std::string, int> pair_count;
  static const std::regex pair_re("self collision: links '([^']*)' and '([^']*)'");
  for (const MbmProblemResult& r : report.problems) {
    std::smatch m;
    if (std::regex_search(r.invalid_reason, m, pair_re)) ++pair_count[m[1].str() + "\n" + m[2].str()];
  }
  for (const auto& [pair, n] : pair_count) {
    if (n < 2) continue;
    const std::string a = pair.substr(0, pair.find('\n')), b = pair.substr(pair.find('\n') + 1);
    report.warnings.push_back("links '" + a + "' and '" + b + "' collide in the start or goal of " +
                              std::to_string(n) + " of " + std::to_string(report.problems.size()) +
                              " problems; if the robot never reaches those configurations otherwise, "
                              "add to the SRDF: <disable_collisions link1=\"" +
                              a + "\" link2=\"" + b + "\" reason=\"Default\"/>");
  }
  if (requests_warned > kRequestWarningsShown)
    report.warnings.push_back(std::to_string(requests_warned) + " of " + std::to_string(files.size()) +
                              " requests had warnings (the first " + std::to_string(kRequestWarningsShown) +
                              " are listed)");
  report.rows = summarize_mbm(report.problems);
  return report;
}

std::vector<MbmRow> summarize_mbm(const std::vector<MbmProblemResult>& problems) {
  std::vector<std::string> families;
  for (const auto& p : problems)
    if (std::find(families.begin(), families.end(), p.family) == families.end()) families.push_back(p.family);
  families.push_back("all");
  std::vector<MbmRow> rows;
  for (const std::string& fam : families) {
    MbmRow row;
    row.family = fam;
    std::vector<double> time, simp, build, cost, costs, pad, sample, filter, kept;
    for (const auto& p : problems) {
      if (fam != "all" && p.family != fam) continue;
      build.push_back(p.build_us);
      pad.push_back(p.padding);
      sample.push_back(p.sample_us);
      filter.push_back(p.filter_us);
      kept.push_back(static_cast<double>(p.kept_points));
      if (!p.valid) {
        ++row.invalid_problems;
        continue;
      }
      ++row.problems;
      if (p.status != "solved") continue;
      ++row.solved;
      time.push_back(p.time_us);
      simp.push_back(p.simplify_us);
      cost.push_back(p.cost);
      costs.push_back(p.cost_simplified);
      row.fine_invalid += p.fine_invalid;
      row.fine_invalid_raw += p.fine_invalid_raw;
      row.true_collisions += p.true_collision;
    }
    row.median_time_us = quantile(time, 0.5);
    row.p95_time_us = quantile(time, 0.95);
    row.max_time_us = quantile(time, 1.0);
    row.median_simplify_us = quantile(simp, 0.5);
    row.median_build_us = quantile(build, 0.5);
    row.median_cost = quantile(cost, 0.5);
    row.median_cost_simplified = quantile(costs, 0.5);
    row.median_padding = quantile(pad, 0.5);
    row.median_sample_us = quantile(sample, 0.5);
    row.median_filter_us = quantile(filter, 0.5);
    row.median_kept_points = quantile(kept, 0.5);
    rows.push_back(row);
  }
  return rows;
}

std::string mbm_markdown(const MbmReport& report, const MbmOptions& o) {
  std::ostringstream s;
  auto num = [](double v, int prec) {
    std::ostringstream t;
    if (std::isnan(v)) return std::string("-");
    t << std::fixed << std::setprecision(prec) << v;
    return t.str();
  };
  s << "planner " << o.planner << ", budget " << o.budget << " s, ";
  if (o.checker.certified) {
    if (o.checker.adaptive)
      s << "certified motions (adaptive, coarse displacement " << o.checker.coarse_displacement
        << " m, min end inflation " << o.checker.min_end_inflation << " m), resolution "
        << o.checker.resolution;
    else
      s << "certified motions (uniform, max displacement " << o.checker.max_displacement
        << " m, min end inflation " << o.checker.min_end_inflation << " m), resolution "
        << o.checker.resolution;
  } else {
    s << "discrete motions, resolution " << o.checker.resolution;
  }
  s << ", padding " << o.checker.padding << " m, motion padding " << o.checker.motion_padding
    << " m, fine re-check x" << o.fine_factor << ", seed " << o.seed << (o.point_cloud ? ", point cloud" : "")
    << ", simd " << default_simd_kernel().name << "\n\n";
  s << "| family | problems | solved | time p50 (us) | time p95 (us) | simplify p50 (us) | cost p50 | "
       "simplified cost p50 | fine invalid (raw) |";
  if (o.point_cloud)
    s << " true collisions | padding (m) | points | sample p50 (us) | filter p50 (us) | CAPT build p50 (us) "
         "|";
  s << "\n|---|---|---|---|---|---|---|---|---|";
  if (o.point_cloud) s << "---|---|---|---|---|---|";
  s << "\n";
  for (const MbmRow& r : report.rows) {
    s << "| " << r.family << " | " << r.problems;
    if (r.invalid_problems) s << " (+" << r.invalid_problems << " invalid)";
    s << " | " << r.solved << " | " << num(r.median_time_us, 1) << " | " << num(r.p95_time_us, 1) << " | "
      << num(r.median_simplify_us, 1) << " | " << num(r.median_cost, 2) << " | "
      << num(r.median_cost_simplified, 2) << " | " << r.fine_invalid << " (" << r.fine_invalid_raw << ") |";
    if (o.point_cloud)
      s << " " << r.true_collisions << " | " << num(r.median_padding, 4) << " | "
        << num(r.median_kept_points, 0) << " | " << num(r.median_sample_us, 0) << " | "
        << num(r.median_filter_us, 0) << " | " << num(r.median_build_us, 0) << " |";
    s << "\n";
  }
  return s.str();
}

}  // namespace replan
