// Planning with your own collision checker: any type with state_valid and motion_valid (the
// MotionValidator concept) plugs into every planner template, here AORRTC in 3-D around a ball.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <replan/planners/aorrtc.hpp>

struct BallChecker {  // free space: the unit cube minus a ball of radius 0.3 at its centre
  replan::Vec<3> centre{{0.5, 0.5, 0.5}};
  double radius = 0.3;
  bool state_valid(const replan::Vec<3>& p) const { return replan::distance(p, centre) > radius; }
  bool motion_valid(const replan::Vec<3>& a, const replan::Vec<3>& b) const {  // closest point of ab
    const replan::Vec<3> d = b - a;
    const double t = std::clamp(replan::dot(centre - a, d) / std::max(replan::dot(d, d), 1e-300), 0.0, 1.0);
    return replan::distance(a + d * t, centre) > radius;
  }
};

int main() {
  using namespace replan;
  const Problem<3> problem{
      EuclideanSpace<3>(Box<3>{{{0, 0, 0}}, {{1, 1, 1}}}), {{0.1, 0.5, 0.5}}, {{0.9, 0.5, 0.5}}};
  AorrtcParams params;
  params.max_iterations = 20000;  // an iteration cap: the same path on every machine
  Aorrtc<3, BallChecker> planner(params);
  Rng rng(1);
  const PlanResult<3> r = planner.solve(problem, BallChecker{}, Deadline::in(10.0), rng);
  // The shortest path: a tangent, an arc of the ball's great circle, a tangent.
  const double d = 0.4, rad = 0.3,
               optimum = 2 * std::sqrt(d * d - rad * rad) + rad * (std::numbers::pi - 2 * std::acos(rad / d));
  std::printf("%s: %zu waypoints, cost %.4f, optimum %.4f\n", std::string(to_string(r.status)).c_str(),
              r.path.size(), r.cost, optimum);
  return r.solved() && r.cost < 1.05 * optimum ? 0 : 1;
}
