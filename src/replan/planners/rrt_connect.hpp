#pragma once
// RRT-Connect (Kuffner & LaValle, 2000): two trees, rooted at start and goal. Each iteration
// extends one tree a step of at most `range` toward a uniform sample, then greedily connects
// the other tree toward the new vertex; the trees swap roles. The straight start-goal motion is
// tried first, and the trees are kept balanced (the smaller one grows while the sizes differ
// by more than `balance_ratio`). With `simplify`, the path is shortcut (and optionally
// corner-smoothed) before it is returned: "RRT-Connect (smoothed)" of Sabbadini et al..
//
// One template for every dimension and checker. The planner object owns its trees and reuses
// their memory from query to query; each solve() starts from empty trees (no plan reuse).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/simplifier.hpp"
#include "replan/planners/termination.hpp"
#include "replan/planners/tree.hpp"

namespace replan {

struct RrtConnectParams {
  double range = 0.3;               // longest edge added by one extension step
  double balance_ratio = 2.0;       // grow the smaller tree while sizes differ by more
  bool simplify = false;            // shortcut the path (the "smoothed" variant)
  SimplifierParams simplifier{};    // corner-smoothing passes after shortcutting
  std::uint64_t max_iterations = 0; // 0 = no limit; a limit makes runs exactly repeatable
};

template <int D, MotionValidator<D> Checker>
class RrtConnect {
 public:
  explicit RrtConnect(RrtConnectParams params = {}) : params_(params) {
    trees_[0].reserve(kInitialVertices);
    trees_[1].reserve(kInitialVertices);
  }
  const RrtConnectParams& params() const { return params_; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline,
                      Rng& rng) {
    const Stopwatch clock;
    const Termination termination(deadline, params_.max_iterations);
    PlanResult<D> result;
    if (answered_without_search(problem, checker, result, clock)) return result;
    trees_[0].clear();
    trees_[1].clear();
    trees_[0].add(problem.start, Tree<D>::no_parent);
    trees_[1].add(problem.goal, Tree<D>::no_parent);
    int grow = 0;  // index of the tree extended toward the sample this iteration
    for (;;) {
      if (const auto stop = termination.stop(result.iterations); stop != Termination::Stop::none) {
        result.status = unsolved_status(stop);
        return result;
      }
      ++result.iterations;
      Tree<D>& a = trees_[grow];
      Tree<D>& b = trees_[1 - grow];
      const Vec<D> sample = problem.space.sample_uniform(rng);
      std::uint32_t added = 0;
      if (extend(a, sample, checker, added) != Step::trapped) {
        std::uint32_t reached = 0;
        if (connect(b, a.state(added), checker, termination, reached)) {
          // Tree 0 is rooted at the start: build start -> ... -> goal.
          const Tree<D>& from_start = grow == 0 ? a : b;
          const Tree<D>& from_goal = grow == 0 ? b : a;
          const std::uint32_t i_start = grow == 0 ? added : reached;
          const std::uint32_t i_goal = grow == 0 ? reached : added;
          from_start.append_path_to_root(i_start, result.path);
          std::reverse(result.path.begin(), result.path.end());
          // The meeting vertex is in both trees: skip its copy in the goal tree.
          const std::uint32_t after = from_goal.parent(i_goal);
          if (after != Tree<D>::no_parent) from_goal.append_path_to_root(after, result.path);
          return finish(result, checker, termination, clock);
        }
      }
      grow = choose_next(grow);
    }
  }

 private:
  enum class Step { trapped, advanced, reached };

  // Moves from the nearest vertex of `tree` toward q by at most `range`.
  Step extend(Tree<D>& tree, const Vec<D>& q, const Checker& checker, std::uint32_t& added) {
    const std::uint32_t near = tree.nearest(q);
    const Vec<D>& from = tree.state(near);
    const double d = distance(from, q);
    const bool reaches = d <= params_.range;
    const Vec<D> to = reaches ? q : lerp(from, q, params_.range / d);
    if (!checker.motion_valid(from, to)) return Step::trapped;
    added = tree.add(to, near);
    return reaches ? Step::reached : Step::advanced;
  }

  // Extends `tree` toward q repeatedly until it reaches q (true) or is blocked (false).
  bool connect(Tree<D>& tree, const Vec<D>& q, const Checker& checker,
               const Termination& termination, std::uint32_t& reached) {
    for (;;) {
      const Step s = extend(tree, q, checker, reached);
      if (s == Step::reached) return true;
      if (s == Step::trapped || termination.expired()) return false;
    }
  }

  int choose_next(int grew) const {
    const double n0 = static_cast<double>(trees_[0].size());
    const double n1 = static_cast<double>(trees_[1].size());
    if (n0 > params_.balance_ratio * n1) return 1;
    if (n1 > params_.balance_ratio * n0) return 0;
    return 1 - grew;
  }

  PlanResult<D>& finish(PlanResult<D>& result, const Checker& checker,
                        const Termination& termination, const Stopwatch& clock) {
    if (params_.simplify)
      simplify_path(result.path, checker, params_.simplifier, termination.deadline(), scratch_);
    record_improvement(result, clock);
    return result;
  }

  // 64 KiB of states per tree to start with (4096 in 2D): larger blocks come from mmap and
  // cost page faults on every fresh planner (34 us per query in 7-D with 4096).
  static constexpr std::size_t kInitialVertices = 64 * 1024 / sizeof(Vec<D>);

  RrtConnectParams params_;
  Tree<D> trees_[2];
  Path<D> scratch_;
};

}  // namespace replan
