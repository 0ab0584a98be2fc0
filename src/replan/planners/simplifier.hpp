#pragma once
// Path simplification shared by all planners: shortcutting to a fixed point, then optional
// corner cutting (Chaikin's scheme, whose limit is the quadratic B-spline of the path).
// Every segment the simplifier creates is checked with the validator; an unchecked segment
// never enters a path. Both steps only shorten the path and stop at the deadline.
#include <cstddef>

#include "replan/core/deadline.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

struct SimplifierParams {
  int smoothing_passes = 0;    // corner-cutting passes after shortcutting (0 = none)
  double cut_fraction = 0.25;  // each corner is cut this fraction along its two segments
};

// Greedy shortcutting: from each kept vertex jump to the farthest later vertex it can reach
// with a valid motion; repeat until a pass removes nothing. Works in place.
template <int D, MotionValidator<D> Checker>
void shortcut_path(Path<D>& path, const Checker& checker, const Deadline& deadline) {
  for (bool changed = true; changed && path.size() > 2;) {
    changed = false;
    std::size_t out = 1, i = 0;
    while (i + 1 < path.size()) {
      std::size_t j = path.size() - 1;
      // j = i + 1 is an edge of the valid input path: no check needed.
      while (j > i + 1 && (deadline.expired() || !checker.motion_valid(path[i], path[j]))) --j;
      if (j > i + 1) changed = true;
      path[out++] = path[j];
      i = j;
    }
    path.resize(out);
    if (deadline.expired()) return;
  }
}

// Corner cutting: replace corner v (between u and w) by v + f(u - v) and v + f(w - v) when the
// new segment between them is valid; the two shortened old segments are parts of valid ones.
template <int D, MotionValidator<D> Checker>
void smooth_corners(Path<D>& path, const Checker& checker, const SimplifierParams& p,
                    const Deadline& deadline, Path<D>& scratch) {
  for (int pass = 0; pass < p.smoothing_passes && path.size() > 2; ++pass) {
    scratch.clear();
    scratch.push_back(path.front());
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const Vec<D> a = lerp(path[i], path[i - 1], p.cut_fraction);
      const Vec<D> b = lerp(path[i], path[i + 1], p.cut_fraction);
      if (!deadline.expired() && checker.motion_valid(a, b)) {
        scratch.push_back(a);
        scratch.push_back(b);
      } else {
        scratch.push_back(path[i]);
      }
    }
    scratch.push_back(path.back());
    path.swap(scratch);
  }
}

template <int D, MotionValidator<D> Checker>
void simplify_path(Path<D>& path, const Checker& checker, const SimplifierParams& p, const Deadline& deadline,
                   Path<D>& scratch) {
  shortcut_path(path, checker, deadline);
  smooth_corners(path, checker, p, deadline, scratch);
}

}  // namespace replan
