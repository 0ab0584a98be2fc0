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

template <int D>
using ArmEntry = CatalogEntry<ArmPlanner<D>>;

template <int D, class Planner, auto Table>
ArmEntry<D> arm_entry(const char* name, const char* display_name, const char* summary) {
  return adapter_entry<ArmPlanner<D>, Planner, Table>(name, display_name, summary);
}

template <int D>
const std::vector<ArmEntry<D>>& arm_entries() {
  using C = ArmChecker<D>;
  static const std::vector<ArmEntry<D>> entries{
      arm_entry<D, RrtConnect<D, C>, arm_rrt_connect>("rrt-connect", "RRT-Connect",
                                                      "bidirectional RRT, first path"),
      arm_entry<D, RrtConnect<D, C>, arm_rrt_connect_smoothed>(
          "rrt-connect-smoothed", "RRT-Connect (smoothed)",
          "RRT-Connect, then shortcutting and corner cutting"),
      arm_entry<D, RrtStar<D, C>, arm_rrt_star>("rrt-star", "RRT*",
                                                "RRT with choose-parent and rewiring; anytime"),
      arm_entry<D, EitStar<D, C>, arm_eit_star>("eit-star", "EIT*", "effort informed trees; anytime"),
      arm_entry<D, Aorrtc<D, C>, arm_aorrtc>("aorrtc", "AORRTC",
                                             "asymptotically optimal RRT-Connect; anytime, time-bounded"),
  };
  return entries;
}

// The specs are the same in every dimension: those of the first compiled one.
constexpr int kSpecDim = kArmDims[0];

template <int D>
const ArmEntry<D>& find_arm_entry(const std::string& name) {
  return find_by_name(arm_entries<D>(), name, "arm planner", ", ");
}

}  // namespace

const std::vector<PlannerSpec>& arm_planner_catalog() {
  static const std::vector<PlannerSpec> catalog = specs_of(arm_entries<kSpecDim>());
  return catalog;
}

const PlannerSpec& find_arm_planner(const std::string& name) { return find_arm_entry<kSpecDim>(name).spec; }

void check_arm_planner(const std::string& name, const ParamValues& overrides) {
  resolve_params(find_arm_planner(name), overrides);
}

template <int D>
std::unique_ptr<ArmPlanner<D>> make_arm_planner(const std::string& name, const ParamValues& overrides) {
  const ArmEntry<D>& e = find_arm_entry<D>(name);
  return e.make(resolve_params(e.spec, overrides));
}

#define REPLAN_ARM_PLANNERS_OF(D) \
  template std::unique_ptr<ArmPlanner<D>> make_arm_planner<D>(const std::string&, const ParamValues&);
REPLAN_ARM_DIMS(REPLAN_ARM_PLANNERS_OF)
#undef REPLAN_ARM_PLANNERS_OF

}  // namespace replan
