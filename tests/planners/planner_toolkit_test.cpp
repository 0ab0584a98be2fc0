// The planners' shared toolkit: the termination object, the steer/extend steps, and the two
// nearest-neighbour index policies answering alike (so a planner's results do not depend on
// the policy beyond ties).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "replan/core/random.hpp"
#include "replan/planners/extend.hpp"
#include "replan/planners/nearest_index.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/rrt_star.hpp"
#include "replan/planners/termination.hpp"

namespace replan {
namespace {

TEST(Termination, CapTargetAndDeadline) {
  const Problem<2> problem{EuclideanSpace<2>(Box2{{-1, -1}, {1, 1}}), {0, 0}, {3, 4}};
  const Termination t = Termination::for_problem(problem, Deadline::never(), 10);
  EXPECT_FALSE(t.capped(9));
  EXPECT_TRUE(t.capped(10));
  EXPECT_EQ(t.stop(3), Termination::Stop::none);
  EXPECT_EQ(t.stop(10), Termination::Stop::iteration_cap);
  EXPECT_TRUE(t.reached(5.0));
  EXPECT_TRUE(t.reached(5.0 * (1 + 1e-13)));  // rounding of a path along the straight line
  EXPECT_FALSE(t.reached(5.0 * (1 + 1e-9)));
  const Termination uncapped(Deadline::never());
  EXPECT_FALSE(uncapped.capped(~std::uint64_t{0}));
  EXPECT_FALSE(uncapped.reached(0.0));
  const Termination late(Deadline::in(-1.0), 10);
  EXPECT_EQ(late.stop(10), Termination::Stop::deadline);  // the deadline is checked first
  EXPECT_FALSE(late.expired_every(7, 8));                 // polled on multiples of 8 only
  EXPECT_TRUE(late.expired_every(16, 8));
  EXPECT_EQ(unsolved_status(Termination::Stop::deadline), PlanStatus::timeout);
  EXPECT_EQ(unsolved_status(Termination::Stop::iteration_cap), PlanStatus::iteration_cap);
}

TEST(Extend, SteerStopsAtRange) {
  const Steer<2> near = steer(Vec2{0, 0}, Vec2{0.1, 0}, 0.3);
  EXPECT_TRUE(near.reaches);
  EXPECT_EQ(near.to, (Vec2{0.1, 0}));
  const Steer<2> far = steer(Vec2{0, 0}, Vec2{3, 4}, 1.0);
  EXPECT_FALSE(far.reaches);
  EXPECT_NEAR(distance(far.to, Vec2{0, 0}), 1.0, 1e-15);
  EXPECT_EQ(far.distance, 5.0);
  EXPECT_EQ(next_tree(10, 2, 2.0, 0), 1);  // tree 0 too large: grow tree 1
  EXPECT_EQ(next_tree(2, 10, 2.0, 0), 0);
  EXPECT_EQ(next_tree(5, 6, 2.0, 0), 1);  // balanced: alternate
}

template <int K>
Vec<K> random_point(Rng& rng) {
  Vec<K> p;
  for (int i = 0; i < K; ++i) p[i] = rng.uniform(-1, 1);
  return p;
}

template <int K>
void indices_agree() {
  static_assert(NearestIndex<LinearIndex<K>, K> && NearestIndex<KdTree<K>, K>);
  Rng rng(K);
  LinearIndex<K> lin;
  KdTree<K> kd;
  std::vector<IndexNeighbour> a, b;
  for (std::uint32_t i = 0; i < 2000; ++i) {
    const Vec<K> p = random_point<K>(rng);
    lin.insert(p, 3 * i);  // ids need not be positions
    kd.insert(p, 3 * i);
    if (i % 97 != 0) continue;
    const Vec<K> q = random_point<K>(rng);
    ASSERT_EQ(lin.nearest(q), kd.nearest(q));
    const auto odd = [](std::uint32_t id, const Vec<K>&) { return id % 2 == 1; };
    ASSERT_EQ(lin.nearest_if(q, odd), kd.nearest_if(q, odd));
    lin.k_nearest(q, 12, a);
    kd.k_nearest(q, 12, b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t j = 0; j < a.size(); ++j) ASSERT_EQ(a[j].id, b[j].id);
    lin.within(q, 0.5, a);
    kd.within(q, 0.5, b);
    const auto by_id = [](const IndexNeighbour& x, const IndexNeighbour& y) { return x.id < y.id; };
    std::sort(a.begin(), a.end(), by_id);
    std::sort(b.begin(), b.end(), by_id);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t j = 0; j < a.size(); ++j) ASSERT_EQ(a[j].id, b[j].id);
    Vec<K> cone = q;
    cone[K - 1] = 1.5;
    ASSERT_EQ(lin.nearest_in_cone(cone), kd.nearest_in_cone(cone));
  }
}

TEST(NearestIndex, LinearScanAndKdTreeAgree) {
  indices_agree<2>();
  indices_agree<3>();
  indices_agree<7>();
}

// A ball in the middle of the box: the planners must go around it.
template <int D>
struct Ball {
  bool state_valid(const Vec<D>& p) const { return squared_distance(p, Vec<D>{}) > 0.25; }
  bool motion_valid(const Vec<D>& a, const Vec<D>& b) const {
    for (int i = 0; i <= 64; ++i)
      if (!state_valid(lerp(a, b, i / 64.0))) return false;
    return true;
  }
};

template <int D>
Problem<D> across_the_ball() {
  Box<D> box;
  Vec<D> s, g;
  for (int i = 0; i < D; ++i) {
    box.lo[i] = -1;
    box.hi[i] = 1;
    s[i] = i == 0 ? -0.9 : 0.0;
    g[i] = i == 0 ? 0.9 : 0.0;
  }
  return {EuclideanSpace<D>(box), s, g};
}

// Same seed, either index: the same path (exact nearest neighbours, no ties in random states).
template <int D>
void same_path_with_either_index() {
  const Problem<D> problem = across_the_ball<D>();
  const Ball<D> ball;
  RrtConnect<D, Ball<D>, LinearIndex> lin;
  RrtConnect<D, Ball<D>, KdTree> kd;
  RrtStar<D, Ball<D>, LinearIndex> star_lin(RrtStarParams{.max_iterations = 600});
  RrtStar<D, Ball<D>, KdTree> star_kd(RrtStarParams{.max_iterations = 600});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng r1(seed), r2(seed);
    const PlanResult<D> a = lin.solve(problem, ball, Deadline::never(), r1);
    const PlanResult<D> b = kd.solve(problem, ball, Deadline::never(), r2);
    ASSERT_TRUE(a.solved());
    EXPECT_EQ(a.path, b.path) << "D " << D << " seed " << seed;
    EXPECT_EQ(a.iterations, b.iterations);
    Rng r3(seed), r4(seed);
    const PlanResult<D> c = star_lin.solve(problem, ball, Deadline::never(), r3);
    const PlanResult<D> d = star_kd.solve(problem, ball, Deadline::never(), r4);
    EXPECT_EQ(c.cost, d.cost) << "D " << D << " seed " << seed;
  }
}

TEST(NearestIndex, PlannersGiveTheSamePathWithEitherIndex) {
  same_path_with_either_index<2>();
  same_path_with_either_index<7>();
}

}  // namespace
}  // namespace replan
