#pragma once
// RRT-Connect (Kuffner & LaValle, 2000): two trees, rooted at start and goal. Each iteration
// extends one tree a step of at most `range` toward a uniform sample, then greedily connects
// the other tree toward the new vertex; the trees swap roles. The straight start-goal motion is
// tried first, and the trees are kept balanced (the smaller one grows while the sizes differ
// by more than `balance_ratio`). With `simplify`, the path is shortcut (and optionally
// corner-smoothed) before it is returned: "RRT-Connect (smoothed)" of Sabbadini et al..
//
// One template for every dimension and checker; Index is the trees' nearest-neighbour policy
// (nearest_index.hpp). The planner object owns its trees and reuses their memory from query
// to query; each solve() starts from empty trees (no plan reuse).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/extend.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/simplifier.hpp"
#include "replan/planners/termination.hpp"
#include "replan/planners/tree.hpp"

namespace replan {

struct RrtConnectParams {
  double range = 0.3;                // longest edge added by one extension step
  double balance_ratio = 2.0;        // grow the smaller tree while sizes differ by more
  bool simplify = false;             // shortcut the path (the "smoothed" variant)
  SimplifierParams simplifier{};     // corner-smoothing passes after shortcutting
  std::uint64_t max_iterations = 0;  // 0 = no limit; a limit makes runs exactly repeatable
};

template <int D, MotionValidator<D> Checker, template <int> class Index = NearestOnlyIndex>
class RrtConnect {
  using TreeD = Tree<D, Index<D>>;

 public:
  explicit RrtConnect(RrtConnectParams params = {}) : params_(params) {
    trees_[0].reserve(kInitialVertices);
    trees_[1].reserve(kInitialVertices);
  }
  const RrtConnectParams& params() const { return params_; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline, Rng& rng) {
    const Stopwatch clock;
    const Termination termination(deadline, params_.max_iterations);
    PlanResult<D> result;
    if (answered_without_search(problem, checker, result, clock)) return result;
    trees_[0].clear();
    trees_[1].clear();
    trees_[0].add(problem.start, TreeD::no_parent);
    trees_[1].add(problem.goal, TreeD::no_parent);
    int grow = 0;  // index of the tree extended toward the sample this iteration
    for (;;) {
      if (const auto stop = termination.stop(result.iterations); stop != Termination::Stop::none) {
        result.status = unsolved_status(stop);
        return result;
      }
      ++result.iterations;
      TreeD& a = trees_[grow];
      TreeD& b = trees_[1 - grow];
      const Vec<D> sample = problem.space.sample_uniform(rng);
      std::uint32_t added = 0;
      if (extend(a, sample, checker, added) != Step::trapped) {
        std::uint32_t reached = 0;
        if (connect_greedily([&] { return extend(b, a.state(added), checker, reached); }, termination)) {
          // Tree 0 is rooted at the start.
          if (grow == 0)
            join_trees<D>(a, added, b, reached, result.path);
          else
            join_trees<D>(b, reached, a, added, result.path);
          return finish(result, checker, termination, clock);
        }
      }
      grow = next_tree(trees_[0].size(), trees_[1].size(), params_.balance_ratio, grow);
    }
  }

 private:
  // Moves from the nearest vertex of `tree` toward q by at most `range`.
  Step extend(TreeD& tree, const Vec<D>& q, const Checker& checker, std::uint32_t& added) {
    const std::uint32_t near = tree.nearest(q);
    return extend_step(tree.state(near), q, params_.range, checker,
                       [&](const Vec<D>& to) { added = tree.add(to, near); });
  }

  PlanResult<D>& finish(PlanResult<D>& result, const Checker& checker, const Termination& termination,
                        const Stopwatch& clock) {
    if (params_.simplify)
      simplify_path(result.path, checker, params_.simplifier, termination.deadline(), scratch_);
    record_improvement(result, clock);
    return result;
  }

  // 64 KiB of states per tree to start with (4096 in 2D): larger blocks come from mmap and
  // cost page faults on every fresh planner (34 us per query in 7-D with 4096).
  static constexpr std::size_t kInitialVertices = 64 * 1024 / sizeof(Vec<D>);

  RrtConnectParams params_;
  TreeD trees_[2];
  Path<D> scratch_;
};

}  // namespace replan
