#pragma once
// A 2D problem without a solution, for deadline tests and benchmarks: the goal inside a closed
// ring of four boxes (touching boxes block), with clutter elsewhere so that motion checks have
// work to do and trees branch. Every query runs to its deadline.
#include <vector>

#include "replan/environments/sensed_view.hpp"
#include "replan/planners/problem.hpp"

namespace replan::testing_support {

struct Unsolvable {
  SensedView view;
  Problem<2> problem;
};

inline const Unsolvable& unsolvable() {
  static const Unsolvable u = [] {
    const Box2 bounds{{-1.0, -1.0}, {1.0, 1.0}};
    const std::vector<Box2> boxes{
        {{0.40, 0.40}, {0.80, 0.45}},    {{0.40, 0.75}, {0.80, 0.80}},  // the ring: bottom, top,
        {{0.40, 0.45}, {0.45, 0.75}},    {{0.75, 0.45}, {0.80, 0.75}},  // left, right
        {{-0.30, -0.80}, {-0.20, 0.30}}, {{0.00, -0.20}, {0.30, -0.10}},  {{-0.70, 0.20}, {-0.40, 0.30}},
        {{0.10, 0.50}, {0.20, 0.90}},    {{-0.90, -0.30}, {-0.60, -0.25}}};
    Unsolvable v{SensedView(bounds), {EuclideanSpace<2>(bounds), {-0.6, -0.6}, {0.6, 0.6}}};
    v.view.sense(boxes, Disc{{0.0, 0.0}, 100.0});
    return v;
  }();
  return u;
}

}  // namespace replan::testing_support
