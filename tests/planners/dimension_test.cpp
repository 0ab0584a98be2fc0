// The planner code is one template for every dimension: every planner in 7-D (the arm's
// configuration-space dimension) against a simple checker, re-checked independently.
#include <gtest/gtest.h>

#include "replan/planners/aorrtc.hpp"
#include "replan/planners/eit_star.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/rrt_star.hpp"

namespace replan {
namespace {

// A ball obstacle in [-1, 1]^7; motions are checked exactly (segment-to-centre distance).
struct BallChecker {
  Vec<7> centre{};
  double radius = 0.5;

  bool state_valid(const Vec<7>& p) const { return squared_distance(p, centre) > radius * radius; }
  bool motion_valid(const Vec<7>& a, const Vec<7>& b) const {
    const Vec<7> d = b - a;
    const double dd = squared_norm(d);
    const double t = dd > 0 ? std::clamp(dot(centre - a, d) / dd, 0.0, 1.0) : 0.0;
    return squared_distance(a + d * t, centre) > radius * radius;
  }
};
static_assert(MotionValidator<BallChecker, 7>);

// Independent re-check by dense sampling.
bool path_clear(const Path<7>& path, const BallChecker& c) {
  for (std::size_t i = 1; i < path.size(); ++i)
    for (int k = 0; k <= 1000; ++k)
      if (!c.state_valid(lerp(path[i - 1], path[i], k / 1000.0))) return false;
  return true;
}

// From one side of the ball to the other: the straight line is blocked.
Problem<7> around_the_ball() {
  Box<7> bounds;
  for (int i = 0; i < 7; ++i) {
    bounds.lo[i] = -1.0;
    bounds.hi[i] = 1.0;
  }
  Vec<7> start{}, goal{};
  start[0] = -0.9;
  goal[0] = 0.9;
  return {EuclideanSpace<7>(bounds), start, goal};
}

template <class Planner>
void expect_plans_around_the_ball(Planner& planner, const std::string& name, int seeds, double seconds) {
  const Problem<7> problem = around_the_ball();
  const BallChecker checker;
  ASSERT_FALSE(checker.motion_valid(problem.start, problem.goal));
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
    Rng rng(seed);
    const PlanResult<7> r = planner.solve(problem, checker, Deadline::in(seconds), rng);
    ASSERT_TRUE(r.solved()) << name << " seed " << seed;
    EXPECT_EQ(r.path.front(), problem.start) << name;
    EXPECT_EQ(r.path.back(), problem.goal) << name;
    EXPECT_TRUE(path_clear(r.path, checker)) << name << " seed " << seed;
    // Around the ball: longer than the straight line, and within the space.
    EXPECT_GT(r.cost, distance(problem.start, problem.goal)) << name;
    for (const auto& q : r.path) EXPECT_TRUE(problem.space.contains(q)) << name;
  }
}

TEST(Dimension, RrtConnectPlansAroundABallIn7D) {
  for (bool simplify : {false, true}) {
    RrtConnectParams p;
    p.simplify = simplify;
    RrtConnect<7, BallChecker> planner(p);
    expect_plans_around_the_ball(planner, simplify ? "smoothed" : "plain", 10, 5.0);
  }
}

TEST(Dimension, AsaoPlannersPlanAroundABallIn7D) {
  RrtStar<7, BallChecker> rrt_star;
  EitStar<7, BallChecker> eit_star;
  Aorrtc<7, BallChecker> aorrtc;
  expect_plans_around_the_ball(rrt_star, "rrt-star", 3, 0.05);
  expect_plans_around_the_ball(eit_star, "eit-star", 3, 0.05);
  expect_plans_around_the_ball(aorrtc, "aorrtc", 3, 0.05);
}

}  // namespace
}  // namespace replan
