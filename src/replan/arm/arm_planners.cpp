#include "replan/arm/arm_planners.hpp"

#include "replan/core/error.hpp"
#include "replan/planners/planner_adapter.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

namespace {

// Arm defaults. Joint space is ~6 rad per axis: RRT-Connect steps far (VAMP-like), and the
// ASAO planners' first-solution phase uses the same range.
constexpr double kArmRange = 1.0;
constexpr double kArmRewireFactor = 0.01;  // RRT*: k = ceil(7.95 ln n) neighbours in 7-D

// The 2D tables with the arm's defaults.
const ParamTable<RrtConnectParams>& arm_rrt_connect() {
  static const ParamTable<RrtConnectParams> t =
      rrt_connect_table().with_defaults([](RrtConnectParams& p) { p.range = kArmRange; });
  return t;
}
const ParamTable<RrtConnectParams>& arm_rrt_connect_smoothed() {
  static const ParamTable<RrtConnectParams> t =
      rrt_connect_smoothed_table().with_defaults([](RrtConnectParams& p) { p.range = kArmRange; });
  return t;
}
const ParamTable<RrtStarParams>& arm_rrt_star() {
  // 1.001 (the 2D default rewire factor) makes k = 795 ln n in 7-D: every vertex, O(n^2) checks.
  static const ParamTable<RrtStarParams> t = rrt_star_table()
                                                 .with_defaults([](RrtStarParams& p) {
                                                   p.range = kArmRange;
                                                   p.rewire_factor = kArmRewireFactor;
                                                   p.informed = true;
                                                 })
                                                 .with_range("rewire_factor", 1e-4, 1e3);
  return t;
}
const ParamTable<EitStarParams>& arm_eit_star() {
  // The arm's checker reports its own motion effort.
  static const ParamTable<EitStarParams> t = eit_star_table().without("effort_resolution");
  return t;
}
const ParamTable<AorrtcParams>& arm_aorrtc() {
  static const ParamTable<AorrtcParams> t =
      aorrtc_table().with_defaults([](AorrtcParams& p) { p.range = kArmRange; });
  return t;
}

using ArmEntry = CatalogEntry<ArmPlanner>;

template <class Planner, auto Table>
ArmEntry arm_entry(const char* name, const char* display_name, const char* summary) {
  return adapter_entry<ArmPlanner, Planner, Table>(name, display_name, summary);
}

const std::vector<ArmEntry>& arm_entries() {
  static const std::vector<ArmEntry> entries{
      arm_entry<RrtConnect<kArmDof, ArmChecker7>, arm_rrt_connect>("rrt-connect", "RRT-Connect",
                                                                   "bidirectional RRT, first path"),
      arm_entry<RrtConnect<kArmDof, ArmChecker7>, arm_rrt_connect_smoothed>(
          "rrt-connect-smoothed", "RRT-Connect (smoothed)",
          "RRT-Connect, then shortcutting and corner cutting"),
      arm_entry<RrtStar<kArmDof, ArmChecker7>, arm_rrt_star>("rrt-star", "RRT*",
                                                             "RRT with choose-parent and rewiring; anytime"),
      arm_entry<EitStar<kArmDof, ArmChecker7>, arm_eit_star>("eit-star", "EIT*",
                                                             "effort informed trees; anytime"),
      arm_entry<Aorrtc<kArmDof, ArmChecker7>, arm_aorrtc>(
          "aorrtc", "AORRTC", "asymptotically optimal RRT-Connect; anytime, time-bounded"),
  };
  return entries;
}

const ArmEntry& find_arm_entry(const std::string& name) {
  return find_by_name(arm_entries(), name, "arm planner", ", ");
}

}  // namespace

const std::vector<PlannerSpec>& arm_planner_catalog() {
  static const std::vector<PlannerSpec> catalog = specs_of(arm_entries());
  return catalog;
}

const PlannerSpec& find_arm_planner(const std::string& name) { return find_arm_entry(name).spec; }

std::unique_ptr<ArmPlanner> make_arm_planner(const std::string& name, const ParamValues& overrides) {
  const ArmEntry& e = find_arm_entry(name);
  return e.make(resolve_params(e.spec, overrides));
}

Problem<kArmDof> arm_problem(const ArmChecker7& checker, const std::vector<double>& start,
                             const std::vector<double>& goal) {
  if (start.size() != kArmDof || goal.size() != kArmDof)
    throw Error("arm problem: start and goal need " + std::to_string(kArmDof) + " joint values");
  Box<kArmDof> bounds;
  Vec<kArmDof> s, g;
  for (int j = 0; j < kArmDof; ++j) {
    bounds.lo[j] = checker.robot().lower[static_cast<std::size_t>(j)];
    bounds.hi[j] = checker.robot().upper[static_cast<std::size_t>(j)];
    s[j] = start[static_cast<std::size_t>(j)];
    g[j] = goal[static_cast<std::size_t>(j)];
  }
  return {EuclideanSpace<kArmDof>(bounds), s, g};
}

}  // namespace replan
