#pragma once
// Path simplification shared by all planners: shortcutting to a fixed point, then optional
// corner cutting (Chaikin's scheme, whose limit is the quadratic B-spline of the path).
// Every segment the simplifier creates is checked with the validator; an unchecked segment
// never enters a path. Both steps only shorten the path and return within one motion check of
// the deadline.
#include <cstddef>

#include "replan/core/deadline.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

struct SimplifierParams {
  int smoothing_passes = 0;    // corner-cutting passes after shortcutting (0 = none)
  double cut_fraction = 0.25;  // each corner is cut this fraction along its two segments
};

// The most vertices corner cutting makes: each pass nearly doubles them (n -> 2n - 2), so
// smoothing_passes = 64 would otherwise ask for 2^64. A pass that would exceed this is not run
// (a 10-vertex path reaches it after 9 passes, long after the passes stop changing the path
// visibly: they converge to its quadratic B-spline). It also bounds the work a planner does
// with a path after the deadline (its copy and its length: 2^16 vertices took 0.2 ms).
inline constexpr std::size_t kMaxSmoothedVertices = std::size_t{1} << 12;

// Greedy shortcutting: from each kept vertex jump to the farthest later vertex it can reach
// with a valid motion; repeat until a pass removes nothing. Works in place. The deadline is
// polled before every motion check; when it has passed, the rest of the path is kept as it
// is (every kept segment is valid) and the function returns at once.
template <int D, MotionValidator<D> Checker>
void shortcut_path(Path<D>& path, const Checker& checker, const Deadline& deadline) {
  for (bool changed = true; changed && path.size() > 2;) {
    changed = false;
    std::size_t out = 1, i = 0;
    while (i + 1 < path.size()) {
      std::size_t j = path.size() - 1;
      // j = i + 1 is an edge of the valid input path: no check needed.
      for (; j > i + 1; --j) {
        if (deadline.expired()) {
          for (std::size_t k = i + 1; k < path.size(); ++k) path[out++] = path[k];
          path.resize(out);
          return;
        }
        if (checker.motion_valid(path[i], path[j])) break;
      }
      if (j > i + 1) changed = true;
      path[out++] = path[j];
      i = j;
    }
    path.resize(out);
  }
}

// Corner cutting: replace corner v (between u and w) by v + f(u - v) and v + f(w - v) when the
// new segment between them is valid; the two shortened old segments are parts of valid ones.
// The deadline is polled before every corner; when it has passed, the corners not reached
// keep their vertices and the function returns at once. Passes stop at kMaxSmoothedVertices.
template <int D, MotionValidator<D> Checker>
void smooth_corners(Path<D>& path, const Checker& checker, const SimplifierParams& p,
                    const Deadline& deadline, Path<D>& scratch) {
  for (int pass = 0; pass < p.smoothing_passes && path.size() > 2; ++pass) {
    if (2 * path.size() - 2 > kMaxSmoothedVertices) return;
    scratch.clear();
    // Room for the whole pass up front: the copy of the rest at the deadline never allocates
    // (a fresh 512 KB block costs ~0.4 ms of page faults after the deadline).
    scratch.reserve(2 * path.size() - 2);
    scratch.push_back(path.front());
    std::size_t i = 1;
    for (; i + 1 < path.size(); ++i) {
      if (deadline.expired()) break;
      const Vec<D> a = lerp(path[i], path[i - 1], p.cut_fraction);
      const Vec<D> b = lerp(path[i], path[i + 1], p.cut_fraction);
      if (checker.motion_valid(a, b)) {
        scratch.push_back(a);
        scratch.push_back(b);
      } else {
        scratch.push_back(path[i]);
      }
    }
    const bool out_of_time = i + 1 < path.size();
    // The last cut point lies on the segment to path[i]: the rest of the path joins it validly.
    for (; i < path.size(); ++i) scratch.push_back(path[i]);
    path.swap(scratch);
    if (out_of_time) return;
  }
}

template <int D, MotionValidator<D> Checker>
void simplify_path(Path<D>& path, const Checker& checker, const SimplifierParams& p, const Deadline& deadline,
                   Path<D>& scratch) {
  shortcut_path(path, checker, deadline);
  smooth_corners(path, checker, p, deadline, scratch);
}

}  // namespace replan
