// RRT*, EIT* and AORRTC: every returned path re-checked by the independent exact checker,
// convergence to closed-form optima, and the behaviours the papers promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "exact_checker.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/error.hpp"
#include "replan/core/statistics.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/oracle/oracle.hpp"
#include "replan/planners/aorrtc.hpp"
#include "replan/planners/eit_star.hpp"
#include "replan/planners/kd_tree.hpp"
#include "replan/planners/rrt_star.hpp"

namespace replan {
namespace {

constexpr double kHuge = 100.0;  // a sensor disc that covers the whole world: full knowledge

SensedView full_view(const std::vector<Box2>& rects, const Box2& bounds) {
  SensedView view(bounds);
  view.sense(rects, Disc{{0.0, 0.0}, kHuge});
  return view;
}

Vec2 free_point(const std::vector<Box2>& rects, Rng& rng) {
  for (;;) {
    const Vec2 p{rng.uniform(-0.98, 0.98), rng.uniform(-0.98, 0.98)};
    if (!exact::path_hits_boxes({p}, rects)) return p;
  }
}

// Every planner of this file behind one call, with an iteration cap (deterministic) or a
// deadline.
PlanResult<2> plan(const std::string& name, const Problem<2>& problem, const SensedView& view,
                   std::uint64_t seed, std::uint64_t iterations, double seconds = 60.0) {
  auto planner = make_planner(name, {{"max_iterations", double(iterations)}});
  Rng rng(seed);
  return planner->solve(problem, view, Deadline::in(seconds), rng);
}

void expect_well_formed(const PlanResult<2>& r, const Problem<2>& problem, const std::string& what) {
  ASSERT_TRUE(r.solved()) << what;
  ASSERT_GE(r.path.size(), 2u) << what;
  EXPECT_EQ(r.path.front(), problem.start) << what;
  EXPECT_EQ(r.path.back(), problem.goal) << what;
  EXPECT_NEAR(r.cost, path_length(r.path), 1e-9) << what;
  ASSERT_FALSE(r.improvements.empty()) << what;
  for (std::size_t i = 1; i < r.improvements.size(); ++i)
    EXPECT_LT(r.improvements[i].cost, r.improvements[i - 1].cost) << what;
  EXPECT_LE(r.cost, r.improvements.back().cost + 1e-9) << what;
  EXPECT_GE(r.cost, distance(problem.start, problem.goal) - 1e-12) << what;
}

const std::vector<std::string> kPlanners{"rrt-star", "eit-star", "aorrtc"};

// Thousands of random queries in random worlds, fully known and sensed: zero invalid paths.
TEST(AsaoPlanners, EveryPathPassesTheExactChecker) {
  int checked = 0;
  for (std::uint64_t world_seed = 1; world_seed <= 10; ++world_seed) {
    const World world = random_rectangles(world_seed);
    const std::vector<Box2> rects = world.boxes_at(0.0);
    Rng rng(world_seed * 7919);
    for (int q = 0; q < 20; ++q) {
      const Vec2 start = free_point(rects, rng);
      const Vec2 goal = free_point(rects, rng);
      const Problem<2> problem{EuclideanSpace<2>(world.bounds), start, goal};
      // Sensed: a disc at the start and two elsewhere.
      std::vector<Disc> discs{{start, rng.uniform(0.1, 0.4)},
                              {free_point(rects, rng), rng.uniform(0.1, 0.4)},
                              {free_point(rects, rng), rng.uniform(0.1, 0.4)}};
      SensedView sensed(world.bounds);
      for (const auto& d : discs) sensed.sense(rects, d);
      const SensedView full = full_view(rects, world.bounds);
      // No valid path is shorter than the exact optimum: a second, independent check.
      const bool with_oracle = q < 4;
      const double optimal_full = with_oracle ? optimal_query_cost(full, start, goal).lower : 0.0;
      const double optimal_sensed = with_oracle ? optimal_query_cost(sensed, start, goal).lower : 0.0;
      for (const auto& name : kPlanners) {
        const std::uint64_t seed = world_seed * 1000 + static_cast<std::uint64_t>(q);
        const std::string what =
            name + " world " + std::to_string(world_seed) + " query " + std::to_string(q);
        const PlanResult<2> rf = plan(name, problem, full, seed, 400);
        if (rf.solved()) {
          expect_well_formed(rf, problem, what + " full");
          EXPECT_FALSE(exact::path_hits_boxes(rf.path, rects)) << what << " full";
          EXPECT_GE(rf.cost, optimal_full * (1 - 1e-9)) << what << " full";
          ++checked;
        }
        const PlanResult<2> rs = plan(name, problem, sensed, seed, 400);
        ASSERT_TRUE(rs.solved()) << what << " sensed";  // three discs never enclose anything
        expect_well_formed(rs, problem, what + " sensed");
        EXPECT_FALSE(exact::path_hits_sensed(rs.path, rects, discs)) << what << " sensed";
        EXPECT_GE(rs.cost, optimal_sensed * (1 - 1e-9)) << what << " sensed";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// The same under wall-clock deadlines, on the paper's hard worlds fully known.
TEST(AsaoPlanners, PathsUnderDeadlinesAreValidOnWallGapAndDoubleEnclosure) {
  for (const World& world : {wall_gap(), double_enclosure()}) {
    const std::vector<Box2> rects = world.boxes_at(0.0);
    const SensedView full = full_view(rects, world.bounds);
    const Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};
    for (const auto& name : kPlanners)
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const PlanResult<2> r = plan(name, problem, full, seed, 0, 0.002);
        if (!r.solved()) continue;  // RRT* may need more than 2 ms in the double enclosure
        expect_well_formed(r, problem, name + " " + world.name);
        EXPECT_FALSE(exact::path_hits_boxes(r.path, rects)) << name << " " << world.name;
      }
  }
}

struct Closed {
  std::string name;
  std::vector<Box2> rects;
  Vec2 start, goal;
  double optimum;
};

// One square between start and goal: around one pair of corners, 2 sqrt(0.4^2 + 0.2^2) + 0.4.
Closed one_square() {
  return {
      "one square", {{{-0.2, -0.2}, {0.2, 0.2}}}, {-0.6, 0.0}, {0.6, 0.0}, 2.0 * std::hypot(0.4, 0.2) + 0.4};
}
// A wall |x| <= 0.025 across the space with one gap |y| <= 0.1; start and goal off the gap
// line: around the near corners of the gap.
Closed wall_with_gap() {
  return {"wall with gap",
          {{{-0.025, -1.0}, {0.025, -0.1}}, {{-0.025, 0.1}, {0.025, 1.0}}},
          {-0.5, 0.3},
          {0.5, 0.3},
          2.0 * std::hypot(0.475, 0.2) + 0.05};
}

// Median cost over 7 seeds within 1% of the closed-form optimum after the stated number of
// iterations (samples), so the test does not depend on the machine's speed.
TEST(AsaoPlanners, ConvergeToWithinOnePercentOfClosedFormOptima) {
  struct Budget {
    std::string planner;
    ParamValues params;
  };
  const std::vector<Budget> budgets{
      {"rrt-star", {{"max_iterations", 1500}, {"informed", 1}}},
      {"eit-star", {{"max_iterations", 1500}}},
      {"aorrtc", {{"max_iterations", 1500}}},
  };
  for (const Closed& c : {one_square(), wall_with_gap()}) {
    const Box2 bounds{{-1, -1}, {1, 1}};
    const SensedView view = full_view(c.rects, bounds);
    const Problem<2> problem{EuclideanSpace<2>(bounds), c.start, c.goal};
    const OracleResult exact_optimum = optimal_query_cost(view, c.start, c.goal);
    EXPECT_NEAR(exact_optimum.lower, c.optimum, 1e-4 * c.optimum) << c.name;  // the yardstick agrees
    for (const Budget& b : budgets) {
      std::vector<double> costs;
      for (std::uint64_t seed = 1; seed <= 7; ++seed) {
        auto planner = make_planner(b.planner, b.params);
        Rng rng(seed);
        const PlanResult<2> r = planner->solve(problem, view, Deadline::never(), rng);
        ASSERT_TRUE(r.solved()) << b.planner << " " << c.name << " seed " << seed;
        EXPECT_FALSE(exact::path_hits_boxes(r.path, c.rects)) << b.planner << " " << c.name;
        EXPECT_GE(r.cost, c.optimum - 1e-9) << b.planner << " " << c.name;  // never below optimal
        costs.push_back(r.cost);
      }
      EXPECT_LE(median(costs), 1.01 * c.optimum) << b.planner << " on " << c.name;
    }
  }
}

TEST(AsaoPlanners, SameSeedSamePath) {
  const World world = random_rectangles(3);
  const SensedView view = full_view(world.boxes_at(0.0), world.bounds);
  const Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};
  for (const auto& name : kPlanners) {
    const PlanResult<2> a = plan(name, problem, view, 42, 500);
    const PlanResult<2> b = plan(name, problem, view, 42, 500);
    ASSERT_TRUE(a.solved()) << name;
    EXPECT_EQ(a.path, b.path) << name;
    EXPECT_EQ(a.iterations, b.iterations) << name;
  }
}

TEST(AsaoPlanners, ReturnAtOnceWhenTheStraightLineIsFree) {
  const Box2 bounds{{-1, -1}, {1, 1}};
  const SensedView empty(bounds);
  const Problem<2> problem{EuclideanSpace<2>(bounds), {-0.9, -0.9}, {0.9, 0.8}};
  for (const auto& name : kPlanners) {
    auto planner = make_planner(name, {});
    Rng rng(1);
    // An hour of budget: only the early exit at the straight-line cost lets this return.
    const PlanResult<2> r = planner->solve(problem, empty, Deadline::in(3600.0), rng);
    ASSERT_TRUE(r.solved()) << name;
    EXPECT_EQ(r.path.size(), 2u) << name;
    EXPECT_DOUBLE_EQ(r.cost, distance(problem.start, problem.goal)) << name;
  }
}

// Where the straight line is blocked the lower bound cannot be reached, so EIT* keeps
// improving until its cap: it does not stop at its first solution.
TEST(AsaoPlanners, EitStarRunsToItsCapWhenTheLowerBoundIsUnreachable) {
  const Closed c = one_square();
  const Box2 bounds{{-1, -1}, {1, 1}};
  const SensedView view = full_view(c.rects, bounds);
  const Problem<2> problem{EuclideanSpace<2>(bounds), c.start, c.goal};
  const PlanResult<2> r = plan("eit-star", problem, view, 5, 700);
  ASSERT_TRUE(r.solved());
  EXPECT_GE(r.iterations, 700u);
}

TEST(AsaoPlanners, AorrtcStopsAtItsDeadlineWithoutASolution) {
  // The goal is sealed in a closed ring of rectangles.
  const std::vector<Box2> ring{{{0.3, 0.3}, {0.7, 0.35}},
                               {{0.3, 0.65}, {0.7, 0.7}},
                               {{0.3, 0.3}, {0.35, 0.7}},
                               {{0.65, 0.3}, {0.7, 0.7}}};
  const Box2 bounds{{-1, -1}, {1, 1}};
  const SensedView view = full_view(ring, bounds);
  const Problem<2> problem{EuclideanSpace<2>(bounds), {-0.5, -0.5}, {0.5, 0.5}};
  for (const auto& name : kPlanners) {
    auto planner = make_planner(name, {});
    Rng rng(3);
    const Stopwatch watch;
    const PlanResult<2> r = planner->solve(problem, view, Deadline::in(0.02), rng);
    EXPECT_EQ(r.status, PlanStatus::timeout) << name;
    EXPECT_TRUE(r.path.empty()) << name;
    EXPECT_LT(watch.seconds(), 1.0) << name;  // returns (a hang would never get here)
  }
}

TEST(AsaoPlanners, RrtStarNeedsItsGoalBiasToReachTheGoal) {
  const World world = random_rectangles(2);
  const SensedView view = full_view(world.boxes_at(0.0), world.bounds);
  const Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};
  ASSERT_FALSE(view.motion_valid(problem.start, problem.goal));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto biased = make_planner("rrt-star", {{"max_iterations", 2000}});
    auto unbiased = make_planner("rrt-star", {{"max_iterations", 1000}, {"goal_bias", 0}});
    Rng a(seed), b(seed);
    const PlanResult<2> with = biased->solve(problem, view, Deadline::never(), a);
    const PlanResult<2> without = unbiased->solve(problem, view, Deadline::never(), b);
    ASSERT_TRUE(with.solved()) << seed;
    EXPECT_EQ(with.path.back(), problem.goal);
    EXPECT_FALSE(without.solved()) << seed;  // a continuous sample never hits the goal exactly
    EXPECT_EQ(without.status, PlanStatus::iteration_cap);
  }
}

TEST(AsaoPlanners, InvalidEndpointsAreReported) {
  const std::vector<Box2> rects{{{-0.1, -0.1}, {0.1, 0.1}}};
  const Box2 bounds{{-1, -1}, {1, 1}};
  const SensedView view = full_view(rects, bounds);
  for (const auto& name : kPlanners) {
    EXPECT_EQ(plan(name, {EuclideanSpace<2>(bounds), {0, 0}, {0.5, 0.5}}, view, 1, 10).status,
              PlanStatus::invalid_start);
    EXPECT_EQ(plan(name, {EuclideanSpace<2>(bounds), {0.5, 0.5}, {0.1, 0.0}}, view, 1, 10).status,
              PlanStatus::invalid_goal);
  }
}

TEST(AsaoPlanners, ParametersAreCheckedAndNamed) {
  for (const auto& name : kPlanners) {
    EXPECT_THROW(make_planner(name, {{"no_such_parameter", 1}}), Error);
    EXPECT_THROW(make_planner(name, {{"max_iterations", -1}}), Error);
    const PlannerSpec& spec = find_planner(name);
    for (const auto& p : spec.params) EXPECT_FALSE(p.doc.empty()) << name << " " << p.name;
  }
  EXPECT_THROW(make_planner("eit-star", {{"repair_factor", 0.5}}), Error);
  EXPECT_EQ(find_planner("rrt-star").display_name, "RRT*");
  EXPECT_EQ(find_planner("eit-star").display_name, "EIT*");
  EXPECT_EQ(find_planner("aorrtc").display_name, "AORRTC");
}

// A buffer-reusing planner object solves query after query with the same answers as a fresh one.
TEST(AsaoPlanners, ReusedPlannerMatchesAFreshOne) {
  const World world = random_rectangles(4);
  const SensedView view = full_view(world.boxes_at(0.0), world.bounds);
  for (const auto& name : kPlanners) {
    auto reused = make_planner(name, {{"max_iterations", 300}});
    Rng rng(9);
    for (int q = 0; q < 5; ++q) {
      const Problem<2> problem{EuclideanSpace<2>(world.bounds), free_point(world.boxes_at(0), rng),
                               world.goal};
      Rng a(100 + q), b(100 + q);
      const PlanResult<2> r1 = reused->solve(problem, view, Deadline::never(), a);
      const PlanResult<2> r2 =
          make_planner(name, {{"max_iterations", 300}})->solve(problem, view, Deadline::never(), b);
      EXPECT_EQ(r1.path, r2.path) << name << " query " << q;
    }
  }
}

// (One implementation in any dimension: tests/planners/dimension_test.cpp plans in 7-D with each.)

// --- the k-d tree against brute force --------------------------------------------------------

TEST(KdTree, MatchesBruteForce) {
  Rng rng(5);
  KdTree<3> tree;
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 2000; ++i) {
    Vec<3> p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (i % 10 == 0 && !pts.empty()) p = pts[static_cast<std::size_t>(i / 2)];  // duplicates
    pts.push_back(p);
    tree.insert(p, static_cast<std::uint32_t>(i));
  }
  std::vector<KdTree<3>::Neighbour> out;
  for (int q = 0; q < 200; ++q) {
    const Vec<3> x{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)};
    std::vector<double> d;
    for (const auto& p : pts) d.push_back(squared_distance(p, x));
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(d[tree.nearest(x)], sorted[0]);
    tree.k_nearest(x, 17, out);
    ASSERT_EQ(out.size(), 17u);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].squared_distance, sorted[i]);
    const double r = 0.3;
    tree.within(x, r, out);
    const auto expected = std::count_if(d.begin(), d.end(), [&](double v) { return v <= r * r; });
    EXPECT_EQ(static_cast<long>(out.size()), expected);
    // Predicate: nearest with an even id.
    const std::uint32_t even =
        tree.nearest_if(x, [](std::uint32_t id, const Vec<3>&) { return id % 2 == 0; });
    double best = 1e300;
    for (std::size_t i = 0; i < pts.size(); i += 2) best = std::min(best, d[i]);
    EXPECT_EQ(d[even], best);
  }
}

// The (state, cost) cone query of AORRTC against brute force: the nearest point whose last
// coordinate plus its distance over the others is within the query's last coordinate.
TEST(KdTree, ConeQueryMatchesBruteForce) {
  Rng rng(11);
  KdTree<3> tree;
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 3000; ++i) {
    const Vec<3> p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 3)};
    pts.push_back(p);
    tree.insert(p, static_cast<std::uint32_t>(i));
  }
  int found = 0;
  for (int q = 0; q < 500; ++q) {
    const Vec<3> x{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 3)};
    double best = 1e300;
    std::uint32_t expect = KdTree<3>::none;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double space = std::hypot(pts[i][0] - x[0], pts[i][1] - x[1]);
      const double d = squared_distance(pts[i], x);
      if (pts[i][2] + space <= x[2] && d < best) {
        best = d;
        expect = static_cast<std::uint32_t>(i);
      }
    }
    const std::uint32_t got = tree.nearest_in_cone(x);
    ASSERT_EQ(got == KdTree<3>::none, expect == KdTree<3>::none) << q;
    if (got != KdTree<3>::none) {
      EXPECT_EQ(squared_distance(pts[got], x), best) << q;
      ++found;
    }
  }
  EXPECT_GT(found, 100);  // the queries exercise both outcomes
  EXPECT_LT(found, 500);
}

}  // namespace
}  // namespace replan
