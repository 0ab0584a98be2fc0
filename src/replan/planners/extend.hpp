#pragma once
// The steps RRT-Connect and AORRTC share: steering toward a state, one checked extension,
// greedy connection, choosing which of two trees grows next, and joining the two trees'
// branches into a start-goal path where they meet.
#include <algorithm>
#include <cstdint>

#include "replan/planners/problem.hpp"
#include "replan/planners/termination.hpp"

namespace replan {

// The state a step of at most `range` from `from` toward q reaches, whether it is q, and
// the distance from `from` to q.
template <int D>
struct Steer {
  Vec<D> to;
  bool reaches;
  double distance;
};

template <int D>
Steer<D> steer(const Vec<D>& from, const Vec<D>& q, double range) {
  const double d = distance(from, q);
  const bool reaches = d <= range;
  return {reaches ? q : lerp(from, q, range / d), reaches, d};
}

enum class Step { trapped, advanced, reached };

// Steers from `from` toward q and, when the motion is valid, calls add(to) (which may move
// `from`: it is not used after).
template <int D, MotionValidator<D> Checker, class Add>
Step extend_step(const Vec<D>& from, const Vec<D>& q, double range, const Checker& checker, Add&& add) {
  const Steer<D> s = steer(from, q, range);
  if (!checker.motion_valid(from, s.to)) return Step::trapped;
  add(s.to);
  return s.reaches ? Step::reached : Step::advanced;
}

// Repeats step() until it reaches its target (true), is trapped, or the deadline passes
// (false). One clock read per step: each step is a motion check.
template <class StepFn>
bool connect_greedily(StepFn&& step, const Termination& termination) {
  for (;;) {
    const Step s = step();
    if (s == Step::reached) return true;
    if (s == Step::trapped || termination.expired()) return false;
  }
}

// The tree to grow after tree `grew`: the smaller one while the sizes differ by more than
// `balance_ratio`, else the other one.
inline int next_tree(std::size_t size0, std::size_t size1, double balance_ratio, int grew) {
  const double n0 = static_cast<double>(size0);
  const double n1 = static_cast<double>(size1);
  if (n0 > balance_ratio * n1) return 1;
  if (n1 > balance_ratio * n0) return 0;
  return 1 - grew;
}

// start -> ... -> goal through the vertex where the trees meet: `at_start` in the tree rooted
// at the start and `at_goal`, the same state, in the tree rooted at the goal (its copy is
// skipped). Trees offer append_path_to_root(v, path) and parent(v).
template <int D, class StartTree, class GoalTree>
void join_trees(const StartTree& from_start, std::uint32_t at_start, const GoalTree& from_goal,
                std::uint32_t at_goal, Path<D>& out) {
  out.clear();
  from_start.append_path_to_root(at_start, out);
  std::reverse(out.begin(), out.end());
  from_goal.append_path_to_root(from_goal.parent(at_goal), out);
}

}  // namespace replan
