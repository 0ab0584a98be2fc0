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
// new segment between them is valid. Every segment that enters the path is checked, the
// shortened old ones too (a part of a valid segment need not pass a conservative or discrete
// check); a pass whose joins fail keeps the path it started from. The deadline is polled
// before every check; when it has passed, the pass is dropped and the function returns at
// once. Passes stop at kMaxSmoothedVertices.
template <int D, MotionValidator<D> Checker>
void smooth_corners(Path<D>& path, const Checker& checker, const SimplifierParams& p,
                    const Deadline& deadline, Path<D>& scratch) {
  for (int pass = 0; pass < p.smoothing_passes && path.size() > 2; ++pass) {
    if (2 * path.size() - 2 > kMaxSmoothedVertices) return;
    scratch.clear();
    scratch.reserve(2 * path.size() - 2);  // no allocation inside the pass
    scratch.push_back(path.front());
    bool cut = false;  // scratch.back() is a cut point, not a vertex of path
    // Every check polls the deadline first; past it, the pass is dropped.
    bool late = false;
    auto valid = [&](const Vec<D>& x, const Vec<D>& y) {
      late = late || deadline.expired();
      return !late && checker.motion_valid(x, y);
    };
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const Vec<D> a = lerp(path[i], path[i - 1], p.cut_fraction);
      const Vec<D> b = lerp(path[i], path[i + 1], p.cut_fraction);
      if (valid(a, b) && valid(scratch.back(), a)) {
        scratch.push_back(a);
        scratch.push_back(b);
        cut = true;
        continue;
      }
      // From a vertex, the old segment itself; from a cut point, a part of it: checked.
      if (late || (cut && !valid(scratch.back(), path[i]))) return;
      scratch.push_back(path[i]);
      cut = false;
    }
    if (cut && !valid(scratch.back(), path.back())) return;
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
