#include "replan/arm/arm_planners.hpp"

#include "replan/core/error.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {

namespace {

// Arm defaults. Joint space is ~6 rad per axis: RRT-Connect steps far (VAMP-like), and the
// ASAO planners' first-solution phase uses the same range.
constexpr double kArmRange = 1.0;
constexpr double kArmRewireFactor = 0.01;  // RRT*: k = ceil(7.95 ln n) neighbours in 7-D

template <class Planner>
class Wrapped final : public ArmPlanner {
 public:
  template <class Params>
  explicit Wrapped(const Params& p) : planner_(p) {}
  PlanResult<kArmDof> solve(const Problem<kArmDof>& problem, const ArmChecker7& checker,
                            const Deadline& deadline, Rng& rng) override {
    return planner_.solve(problem, checker, deadline, rng);
  }

 private:
  Planner planner_;
};

const ParamSpec kMaxIterations{"max_iterations", 0, 0, 1e15, true,
                               "stop after this many samples (0 = only the time budget)"};
const ParamSpec kRange{"range", kArmRange, 1e-9, 1e9, false, "longest edge added by one extension step (rad)"};
const ParamSpec kBalance{"balance_ratio", 2.0, 1.0, 1e9, false,
                         "grow the smaller tree while the tree sizes differ by more than this factor"};
const ParamSpec kPasses{"smoothing_passes", 2, 0, 64, true, "corner-cutting passes after shortcutting"};
const ParamSpec kCut{"cut_fraction", 0.25, 1e-6, 0.5, false,
                     "how far along its two segments each smoothing pass cuts a corner"};

std::vector<PlannerSpec> build_catalog() {
  const EitStarParams e;
  const AorrtcParams a;
  return {
      {"rrt-connect", "RRT-Connect", "bidirectional RRT, first path", {kRange, kBalance, kMaxIterations}},
      {"rrt-connect-smoothed", "RRT-Connect (smoothed)", "RRT-Connect, then shortcutting and corner cutting",
       {kRange, kBalance, kPasses, kCut, kMaxIterations}},
      {"rrt-star", "RRT*", "RRT with choose-parent and rewiring; anytime",
       {kRange,
        // 1.001 (the 2D default) makes k = 795 ln n in 7-D: every vertex, O(n^2) checks.
        {"rewire_factor", kArmRewireFactor, 1e-4, 1e3, false, "f in k = ceil(f * 2^(d+1) e (1 + 1/d) * ln n)"},
        {"goal_bias", RrtStarParams{}.goal_bias, 0, 1, false, "probability that a sample is the goal"},
        {"informed", 1, 0, 1, true, "1 = sample the informed set of the best solution"},
        kMaxIterations}},
      {"eit-star", "EIT*", "effort informed trees; anytime",
       {{"batch_size", double(e.batch_size), 1, 1e7, true, "informed samples added per batch"},
        {"radius_factor", e.radius_factor, 1e-3, 1e3, false, "f in k = ceil(f * (e + e/d) * ln n)"},
        {"repair_factor", e.repair_factor, 1.0, 100, false, "growth of the sparse checks per edge after a repair"},
        {"initial_sparse_checks", double(e.initial_sparse_checks), 1, 1e6, true,
         "points per edge the reverse search checks before any repair"},
        kMaxIterations}},
      {"aorrtc", "AORRTC", "asymptotically optimal RRT-Connect; anytime, time-bounded",
       {kRange, kBalance,
        {"cost_resamples", double(a.cost_resamples), 0, 1e7, true, "most cheaper-parent retries after each extension"},
        kPasses, kCut, kMaxIterations}},
  };
}

}  // namespace

const std::vector<PlannerSpec>& arm_planner_catalog() {
  static const std::vector<PlannerSpec> catalog = build_catalog();
  return catalog;
}

const PlannerSpec& find_arm_planner(const std::string& name) {
  std::string known;
  for (const PlannerSpec& s : arm_planner_catalog()) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw Error("unknown arm planner '" + name + "' (known: " + known + ")");
}

std::unique_ptr<ArmPlanner> make_arm_planner(const std::string& name, const ParamValues& overrides) {
  const PlannerSpec& spec = find_arm_planner(name);
  const ParamValues v = resolve_params(spec, overrides);
  if (name == "rrt-connect" || name == "rrt-connect-smoothed")
    return std::make_unique<Wrapped<RrtConnect<kArmDof, ArmChecker7>>>(
        rrt_connect_params(v, name == "rrt-connect-smoothed"));
  if (name == "rrt-star") return std::make_unique<Wrapped<RrtStar<kArmDof, ArmChecker7>>>(rrt_star_params(v));
  if (name == "eit-star") return std::make_unique<Wrapped<EitStar<kArmDof, ArmChecker7>>>(eit_star_params(v));
  return std::make_unique<Wrapped<Aorrtc<kArmDof, ArmChecker7>>>(aorrtc_params(v));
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
