// The planner code is one template for every dimension: RRT-Connect in 7-D (the arm's
// configuration-space dimension) against a simple checker, re-checked independently.
#include <gtest/gtest.h>

#include "replan/planners/rrt_connect.hpp"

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

TEST(Dimension, RrtConnectPlansAroundABallIn7D) {
  Box<7> bounds;
  for (int i = 0; i < 7; ++i) {
    bounds.lo[i] = -1.0;
    bounds.hi[i] = 1.0;
  }
  Vec<7> start{}, goal{};
  start[0] = -0.9;
  goal[0] = 0.9;
  const Problem<7> problem{EuclideanSpace<7>(bounds), start, goal};
  const BallChecker checker;
  ASSERT_FALSE(checker.motion_valid(start, goal));  // the straight line is blocked
  for (bool simplify : {false, true}) {
    RrtConnectParams p;
    p.simplify = simplify;
    RrtConnect<7, BallChecker> planner(p);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Rng rng(seed);
      const PlanResult<7> r = planner.solve(problem, checker, Deadline::in(5.0), rng);
      ASSERT_TRUE(r.solved()) << "seed " << seed;
      EXPECT_EQ(r.path.front(), start);
      EXPECT_EQ(r.path.back(), goal);
      EXPECT_TRUE(path_clear(r.path, checker)) << "seed " << seed;
      // Around the ball: longer than the straight line, and within the space.
      EXPECT_GT(r.cost, distance(start, goal));
      for (const auto& q : r.path) EXPECT_TRUE(bounds.contains(q));
    }
  }
}

}  // namespace
}  // namespace replan
