#include "replan/oracle/oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "exact_checker.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/free_space.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/oracle/obstacle_set.hpp"
#include "replan/oracle/piece_polygons.hpp"
#include "replan/planners/rrt_connect.hpp"

namespace replan {
namespace {

constexpr double kTol = 1e-4;

// A sensed problem with the raw boxes and discs kept for the independent checker.
struct Sensed {
  SensedView view;
  std::vector<Box2> boxes;
  std::vector<Disc> discs;
  Vec2 start, goal;
};

// Every property the oracle promises, for one query.
void expect_sound(const OracleResult& r, const Sensed& s) {
  ASSERT_EQ(r.status, OracleStatus::solved);
  ASSERT_TRUE(r.reachable());
  EXPECT_LE(r.lower, r.upper);
  EXPECT_LE(r.relative_gap(), kTol);
  EXPECT_EQ(r.path.front(), s.start);
  EXPECT_EQ(r.path.back(), s.goal);
  EXPECT_NEAR(path_length(r.path), r.upper, 1e-12);
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_TRUE(s.view.motion_valid(r.path[i - 1], r.path[i])) << "segment " << i;
  EXPECT_FALSE(exact::path_hits_sensed(r.path, s.boxes, s.discs));
  for (const Vec2& p : r.path) EXPECT_TRUE(s.view.bounds().contains(p));
}

Sensed whole_boxes(std::vector<Box2> boxes, Vec2 start, Vec2 goal) {
  Sensed s{SensedView(), std::move(boxes), {{{0.0, 0.0}, 10.0}}, start, goal};
  for (const auto& b : s.boxes) s.view.add(b, s.discs[0]);
  return s;
}

TEST(Oracle, OneSquareBetweenStartAndGoal) {
  // Around the square over two of its corners: 2 sqrt(0.4^2 + 0.1^2) + 0.2.
  const Sensed s = whole_boxes({{{-0.1, -0.1}, {0.1, 0.1}}}, {-0.5, 0.0}, {0.5, 0.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  const double exact = 2.0 * std::hypot(0.4, 0.1) + 0.2;
  EXPECT_LE(r.lower, exact + 1e-12);
  EXPECT_NEAR(r.upper, exact, 1e-7);
  EXPECT_EQ(r.path.size(), 4u);
}

TEST(Oracle, StraightLineWhenNothingBlocks) {
  const Sensed s = whole_boxes({{{0.5, 0.5}, {0.6, 0.6}}}, {-0.5, 0.0}, {0.5, 0.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  EXPECT_DOUBLE_EQ(r.upper, 1.0);
  EXPECT_DOUBLE_EQ(r.lower, 1.0);
}

TEST(Oracle, DiscClippedRectangleCorner) {
  // The rectangle [0, 1]^2 sensed by a disc of radius 0.2 at its corner: a quarter disc. The
  // path from S to G (mirror images in y = x) wraps the arc: two tangents and the arc between
  // the tangent points.
  const double rad = 0.2;
  Sensed s{SensedView(), {{{0.0, 0.0}, {1.0, 1.0}}}, {{{0.0, 0.0}, rad}}, {0.02, 0.25}, {0.25, 0.02}};
  s.view.add(s.boxes[0], s.discs[0]);
  ASSERT_FALSE(s.view.motion_valid(s.start, s.goal));
  const double d = norm(s.start);
  const double tangent = std::sqrt(d * d - rad * rad);
  const double touch_start = std::atan2(s.start[1], s.start[0]) - std::acos(rad / d);
  const double touch_goal = std::atan2(s.goal[1], s.goal[0]) + std::acos(rad / d);
  ASSERT_GT(touch_start, touch_goal);  // the tangent points lie on the arc inside the rectangle
  const double exact = 2.0 * tangent + rad * (touch_start - touch_goal);
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  EXPECT_LE(r.lower, exact);
  EXPECT_GE(r.upper, exact);
  EXPECT_LE(r.upper - exact, kTol * exact);
  EXPECT_GT(r.refinements, 0);  // the coarse first polygons are not within the tolerance
}

TEST(Oracle, FullDiscInsideARectangle) {
  // The disc lies wholly inside the rectangle: the obstacle is the disc itself, and the
  // path around it is two tangents and an arc (start and goal symmetric about the centre).
  const double rad = 0.2;
  Sensed s{SensedView(), {{{-0.5, -0.5}, {0.5, 0.5}}}, {{{0.0, 0.0}, rad}}, {-0.4, 0.0}, {0.4, 0.0}};
  s.view.add(s.boxes[0], s.discs[0]);
  const double d = 0.4, tangent = std::sqrt(d * d - rad * rad);
  const double exact = 2.0 * tangent + rad * (std::numbers::pi - 2.0 * std::acos(rad / d));
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  EXPECT_LE(r.lower, exact);
  EXPECT_GE(r.upper, exact);
}

TEST(Oracle, StartAndGoalOnTheBoundsBoundary) {
  // The bounds are closed: a path may start on their edge and run along it.
  const Sensed s = whole_boxes({{{-0.2, -0.9}, {0.2, 1.0}}}, {-1.0, 1.0}, {1.0, -1.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  // The box reaches the top edge: around its bottom-left corner (-0.2, -0.9).
  const double exact = std::hypot(0.8, 1.9) + std::hypot(1.2, 0.1);
  EXPECT_NEAR(r.upper, exact, 1e-7);
}

TEST(Oracle, BoxTouchingTheBoundsLeavesNoPassage) {
  // The box touches the bottom edge of the bounds: the path may not slide between them.
  const Sensed s = whole_boxes({{{-0.2, -1.0}, {0.2, 0.5}}}, {-0.5, -1.0}, {0.5, -1.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  const double exact = 2.0 * std::hypot(0.3, 1.5) + 0.4;
  EXPECT_GE(r.lower, exact - 1e-9);
  EXPECT_NEAR(r.upper, exact, 1e-7);
}

TEST(Oracle, TouchingRectanglesShareAnEdgeWithNoPassage) {
  // Two boxes stacked with a common edge on the start-goal line: no path along the seam.
  const Sensed s =
      whole_boxes({{{-0.3, 0.0}, {0.3, 0.1}}, {{-0.3, -0.1}, {0.3, 0.0}}}, {-0.5, 0.0}, {0.5, 0.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  const double exact = 2.0 * std::hypot(0.2, 0.1) + 0.6;
  EXPECT_GE(r.lower, exact - 1e-9);
  EXPECT_NEAR(r.upper, exact, 1e-7);
}

TEST(Oracle, RectanglesTouchingAtACornerLeaveNoPassage) {
  // The straight line passes through the single common corner (0, 0): blocked, because the
  // obstacles are closed.
  const Sensed s =
      whole_boxes({{{-0.2, 0.0}, {0.0, 0.2}}, {{0.0, -0.2}, {0.2, 0.0}}}, {-0.1, -0.1}, {0.1, 0.1});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  const double exact = 2.0 * std::hypot(0.1, 0.1) + 0.4;
  EXPECT_GE(r.lower, exact - 1e-9);
  EXPECT_NEAR(r.upper, exact, 1e-7);
}

TEST(Oracle, PiecesOfOneRectangleFromTwoDiscs) {
  // One long box seen by two overlapping discs: two overlapping pieces, one obstacle.
  Sensed s{SensedView(),
           {{{-0.5, -0.05}, {0.5, 0.05}}},
           {{{-0.1, 0.0}, 0.15}, {{0.1, 0.0}, 0.15}},
           {0.0, -0.3},
           {0.0, 0.3}};
  for (const auto& d : s.discs) s.view.add(s.boxes[0], d);
  ASSERT_EQ(s.view.piece_count(), 2u);
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  // The unsensed part of the box is free: the path passes just beyond the pieces' ends.
  EXPECT_LT(r.upper, 2.0 * std::hypot(0.5, 0.3));
}

TEST(Oracle, UnreachableGoalIsReportedNotThrown) {
  // The goal sealed by four boxes that share edges, and by four that touch only at corners.
  for (const bool corners_only : {false, true}) {
    std::vector<Box2> ring = corners_only ? std::vector<Box2>{{{-0.1, 0.1}, {0.1, 0.2}},
                                                              {{0.1, -0.1}, {0.2, 0.1}},
                                                              {{-0.1, -0.2}, {0.1, -0.1}},
                                                              {{-0.2, -0.1}, {-0.1, 0.1}}}
                                          : std::vector<Box2>{{{-0.2, 0.1}, {0.2, 0.2}},
                                                              {{0.1, -0.1}, {0.2, 0.1}},
                                                              {{-0.2, -0.2}, {0.2, -0.1}},
                                                              {{-0.2, -0.1}, {-0.1, 0.1}}};
    const Sensed s = whole_boxes(ring, {-0.6, 0.0}, {0.0, 0.0});
    const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
    EXPECT_EQ(r.status, OracleStatus::unreachable) << "corners only: " << corners_only;
    EXPECT_FALSE(r.reachable());
    EXPECT_TRUE(std::isinf(r.lower));
  }
}

TEST(Oracle, StartOnAnObstacleEdgeIsInvalid) {
  // Obstacles are closed: a start on an edge is in collision.
  const Sensed s = whole_boxes({{{0.0, -0.1}, {0.1, 0.1}}}, {0.0, 0.0}, {0.5, 0.0});
  EXPECT_EQ(optimal_query_cost(s.view, s.start, s.goal).status, OracleStatus::invalid_start);
  EXPECT_EQ(optimal_query_cost(s.view, s.goal, s.start).status, OracleStatus::invalid_goal);
  EXPECT_EQ(optimal_query_cost(s.view, {2.0, 0.0}, s.goal).status, OracleStatus::invalid_start);
}

TEST(Oracle, StartCloserToAnObstacleThanTheClearance) {
  // Free, but inside the grown obstacle the upper bound plans around: the first edge is
  // checked against the true obstacle instead.
  const Sensed s = whole_boxes({{{0.0, -0.1}, {0.1, 0.1}}}, {-1e-13, 0.0}, {-1e-13, 0.5});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  expect_sound(r, s);
  EXPECT_NEAR(r.upper, 0.5, 1e-8);
}

TEST(Oracle, StartWithinTheClearanceOfMergedPieces) {
  // From an incremental run on Random Rectangles world 10: the robot stopped 3.4e-9 below a
  // rectangle's edge, where two of its pieces and a neighbour's meet. The union must keep
  // that edge where it is (Boost's integer rescaling moved it by 1.6e-8, over the start).
  const Box2 a{{-0.090034060688564482, -0.02153727941709907}, {0.10609931217171767, 0.1353214178925746}};
  const Box2 b{{-0.13983984532186244, -0.086490063597022993}, {0.0053298469092397938, 0.062122403434856227}};
  Sensed s{SensedView(), {a, b}, {}, {0.075116987605053503, -0.021537282780930714}, {0.4, 0.4}};
  for (const Vec2 c : {Vec2{-0.1, -0.1}, Vec2{-0.00091679415900999817, -0.086490065867221674}, s.start})
    s.discs.push_back({c, 0.1});
  for (const auto& d : s.discs) s.view.sense(s.boxes, d);
  ASSERT_TRUE(s.view.state_valid(s.start));
  expect_sound(optimal_query_cost(s.view, s.start, s.goal), s);
}

TEST(Oracle, GridWorldsAgreeWithExactPathExistence) {
  // Boxes on a grid of exactly representable coordinates: many share edges or only corners.
  // The oracle finds a path exactly when cell decomposition says one exists.
  Oracle oracle;
  int cases = 0, reachable = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    std::vector<Box2> boxes;
    const double fill = rng.uniform(0.2, 0.6);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        if (rng.uniform01() < fill)
          boxes.push_back({{-1 + 0.25 * i, -1 + 0.25 * j}, {-0.75 + 0.25 * i, -0.75 + 0.25 * j}});
    const Sensed s = whole_boxes(boxes, {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                                 {rng.uniform(-1, 1), rng.uniform(-1, 1)});
    if (!s.view.state_valid(s.start) || !s.view.state_valid(s.goal)) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++cases;
    const bool exists = path_exists(s.view.bounds(), boxes, s.start, s.goal);
    reachable += exists;
    const OracleResult r = oracle.solve(s.view, s.start, s.goal);
    if (!exists) {
      EXPECT_EQ(r.status, OracleStatus::unreachable);
      continue;
    }
    expect_sound(r, s);
  }
  EXPECT_GE(cases, 60);
  EXPECT_GE(reachable, 15);
  EXPECT_LT(reachable, cases);
}

TEST(Oracle, StartEqualsGoal) {
  const Sensed s = whole_boxes({{{0.0, -0.1}, {0.1, 0.1}}}, {-0.5, 0.0}, {-0.5, 0.0});
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal);
  EXPECT_EQ(r.status, OracleStatus::solved);
  EXPECT_EQ(r.upper, 0.0);
  EXPECT_EQ(r.relative_gap(), 0.0);
}

// A Random Rectangles world sensed by `discs` discs at free points near the start-goal line.
Sensed random_sensed(std::uint64_t seed, int discs) {
  const World w = random_rectangles(seed);
  Sensed s{SensedView(w.bounds), w.boxes_at(0.0), {}, w.start, w.goal};
  Rng rng(seed * 7919 + 1);
  while (static_cast<int>(s.discs.size()) < discs) {
    const Vec2 c =
        lerp(w.start, w.goal, rng.uniform(-0.5, 1.5)) + Vec2{rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)};
    if (!w.bounds.contains(c)) continue;
    s.discs.push_back({c, rng.uniform(0.05, 0.25)});
    s.view.sense(s.boxes, s.discs.back());
  }
  return s;
}

// A dense PRM (every pair of samples within `radius` joined when the motion is valid), solved
// exactly with Dijkstra: an independent sampling-based estimate of the optimum from above.
double dense_prm_cost(const Sensed& s, int samples, double radius, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec2> v{s.start, s.goal};
  const Box2& b = s.view.bounds();
  while (static_cast<int>(v.size()) < samples + 2) {
    const Vec2 p{rng.uniform(b.lo[0], b.hi[0]), rng.uniform(b.lo[1], b.hi[1])};
    if (s.view.state_valid(p)) v.push_back(p);
  }
  const std::size_t n = v.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[0] = 0.0;
  q.push({0.0, 0});
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u == 1) return du;
    for (std::size_t w = 0; w < n; ++w) {
      if (done[w]) continue;
      const double len = distance(v[u], v[w]);
      if (len > radius || du + len >= dist[w] || !s.view.motion_valid(v[u], v[w])) continue;
      dist[w] = du + len;
      q.push({dist[w], w});
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(Oracle, RandomSensedViewsAreSoundAndBeatSampling) {
  Oracle oracle;
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Sensed s = random_sensed(seed, 40);
    if (!s.view.state_valid(s.start) || !s.view.state_valid(s.goal)) continue;
    ++checked;
    const OracleResult r = oracle.solve(s.view, s.start, s.goal);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_sound(r, s);
    const double prm = dense_prm_cost(s, 4000, 0.12, seed);
    ASSERT_TRUE(std::isfinite(prm));
    EXPECT_GE(prm, r.lower);         // no valid path is shorter than the lower bound
    EXPECT_LE(prm, r.upper * 1.08);  // and the dense graph comes close to the optimum
  }
  EXPECT_GE(checked, 4);
}

TEST(Oracle, LongRrtConnectSmoothedNeverBeatsTheLowerBound) {
  RrtConnectParams params;
  params.simplify = true;
  params.simplifier.smoothing_passes = 4;
  RrtConnect<2, SensedView> rrt(params);
  Oracle oracle;
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Sensed s = random_sensed(seed + 10, 100);
    if (!s.view.state_valid(s.start) || !s.view.state_valid(s.goal)) continue;
    ++checked;
    const OracleResult r = oracle.solve(s.view, s.start, s.goal);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_sound(r, s);
    Rng rng(seed);
    for (int k = 0; k < 20; ++k) {
      const auto plan =
          rrt.solve({EuclideanSpace<2>(s.view.bounds()), s.start, s.goal}, s.view, Deadline::never(), rng);
      ASSERT_TRUE(plan.solved());
      EXPECT_GE(plan.cost, r.lower);
    }
  }
  EXPECT_GE(checked, 3);
}

TEST(Oracle, FullKnowledgeWorlds) {
  for (const World& w : {wall_gap(), double_enclosure(), random_rectangles(1), random_rectangles(2)}) {
    SCOPED_TRACE(w.name);
    const OracleResult r = optimal_world_cost(w);
    const Sensed s{full_knowledge_view(w), w.boxes_at(0.0), {{w.bounds.center(), 10.0}}, w.start, w.goal};
    expect_sound(r, s);
    // Rectangles only: the two bounds differ by the clearance alone.
    EXPECT_LE(r.upper - r.lower, 1e-7);
  }
  // Wall Gap: through the gap's upper corners, (-0.025, 0.02) and (0.025, 0.02).
  const World w = wall_gap();
  const double exact = 2.0 * std::hypot(0.125, 0.08) + 0.05;
  EXPECT_NEAR(optimal_world_cost(w).upper, exact, 1e-7);
}

TEST(Oracle, IncrementalRunsNeverBeatTheFullKnowledgeOptimum) {
  // The oracle replanning from scratch at every query: each query solved, the goal reached,
  // and the global path (collision-free in the true world) no shorter than the world's
  // full-knowledge optimum. Each followed part is re-checked against the true rectangles.
  auto planner = make_planner("oracle", {});
  SimulationOptions options;
  for (const World& w :
       {wall_gap(), double_enclosure(), random_rectangles(1), random_rectangles(2), random_rectangles(3)}) {
    SCOPED_TRACE(w.name);
    const RunRecord run = simulate_run(w, *planner, options, 1);
    ASSERT_EQ(run.outcome, RunOutcome::reached_goal);
    for (const auto& q : run.query_records) EXPECT_EQ(q.status, PlanStatus::solved);
    EXPECT_FALSE(exact::path_hits_boxes(run.global_path, w.boxes_at(0.0)));
    const OracleResult best = optimal_world_cost(w);
    EXPECT_GE(run.path_length, best.lower);
  }
}

// The views of an incremental run: the robot senses, then either follows the oracle's path to
// the edge of its sensor disc or takes a random free step (so that runs wander and knowledge
// piles up, as with the sampling planners), and its view keeps every disc sensed so far.
struct Walk {
  std::vector<SensedView> views;
  std::vector<Vec2> starts;
};

Walk random_walk(const World& w, std::uint64_t seed, int queries) {
  Walk walk;
  const SensedView truth = full_knowledge_view(w);
  SensedView view(w.bounds);
  Oracle oracle;
  Rng rng(seed);
  Vec2 x = w.start;
  for (int i = 0; i < queries && x != w.goal; ++i) {
    const Disc disc{x, w.sensor_range};
    for (const auto& o : w.obstacles) view.add(o.at(0.0), disc);
    walk.views.push_back(view);
    walk.starts.push_back(x);
    if (rng.uniform01() < 0.25) {
      const OracleResult r = oracle.solve(view, x, w.goal);
      Path<2> followed;
      if (r.reachable()) {
        x = follow_until_exit(r.path, disc, followed) ? w.goal : followed.back();
        continue;
      }
    }
    for (int tries = 0; tries < 50; ++tries) {
      const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
      const Vec2 y = x + Vec2{std::cos(a), std::sin(a)} * (0.9 * w.sensor_range);
      if (truth.state_valid(y) && truth.motion_valid(x, y)) {
        x = y;
        break;
      }
    }
  }
  return walk;
}

TEST(Oracle, IncrementalOracleMatchesTheFromScratchOneOnEveryQuery) {
  // One incremental oracle across every run (its remembered unions and polygons carry over
  // from run to run, as in `experiment run`), against everything rebuilt at each query.
  OracleOptions scratch_options;
  scratch_options.incremental = false;
  Oracle incremental, scratch(scratch_options);
  std::size_t queries = 0, most_pieces = 0, refined = 0;
  std::vector<World> worlds = {wall_gap(), double_enclosure()};
  for (std::uint64_t seed : {1, 2, 3, 7}) worlds.push_back(random_rectangles(seed));
  for (const World& w : worlds)
    for (std::uint64_t seed : {1, 2}) {
      SCOPED_TRACE(w.name + " seed " + std::to_string(seed));
      const Walk walk = random_walk(w, seed, 60);
      for (std::size_t q = 0; q < walk.views.size(); ++q) {
        SCOPED_TRACE("query " + std::to_string(q));
        const OracleResult a = scratch.solve(walk.views[q], walk.starts[q], w.goal);
        const OracleResult b = incremental.solve(walk.views[q], walk.starts[q], w.goal);
        ASSERT_EQ(a.status, b.status);
        EXPECT_EQ(a.lower, b.lower);
        EXPECT_EQ(a.upper, b.upper);
        EXPECT_EQ(a.path, b.path);
        EXPECT_EQ(a.refinements, b.refinements);
        ++queries;
        most_pieces = std::max(most_pieces, walk.views[q].piece_count());
        refined += a.refinements > 0;
      }
    }
  // The walks are long and crowded enough to exercise the reuse, refinement rounds included.
  EXPECT_GE(queries, 400u);
  EXPECT_GE(most_pieces, 40u);
  EXPECT_GE(refined, 40u);
}

TEST(Oracle, ObstacleSetBuilderMatchesTheFromScratchUnionAndStaysBounded) {
  // Pieces of one rectangle from discs along it (all overlapping: one long group), of a box on
  // the bounds' edge (the frame's group) and two touching boxes, added a few at a time and
  // some re-made coarser or finer, as the oracle's rounds and queries do.
  const World w = random_rectangles(4);
  const Box2 bounds = w.bounds;
  std::vector<SensedView::Piece> pieces;
  for (int k = 0; k < 120; ++k) {
    const double t = -0.9 + 1.8 * k / 119.0;
    pieces.push_back({{{-0.95, -0.3}, {0.95, -0.2}}, {{t, -0.35}, 0.12}, false});
    if (k % 10 == 0) pieces.push_back({{{0.9, 0.2}, {1.0, 0.4}}, {{0.95, 0.15 + 0.003 * k}, 0.1}, false});
    if (k % 15 == 0) pieces.push_back({{{0.1, 0.5}, {0.3, 0.7}}, {{0.3, 0.6}, 0.05 + 0.001 * k}, false});
  }
  pieces.push_back({{{0.3, 0.5}, {0.4, 0.7}}, {{0.0, 0.0}, 1e9}, true});
  oracle::ObstacleSetBuilder builder;
  oracle::ObstacleSet a, b;
  std::vector<oracle::Polygon> polygons;
  std::size_t most_cached = 0;
  Rng rng(5);
  for (std::size_t n = 1; n <= pieces.size(); n += 1 + n % 3) {
    for (int round = 0; round < 3; ++round) {
      polygons.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double step = round == 0 || rng.uniform01() < 0.9 ? 0.35 : 0.35 / (1 << (round + 1));
        oracle::inner_polygon(pieces[i], step, polygons[i]);
      }
      oracle::build_obstacle_set(polygons, bounds, a);
      builder.build(polygons, bounds, b);
      ASSERT_EQ(a.pts, b.pts) << n << " pieces, round " << round;
      ASSERT_EQ(a.regions.size(), b.regions.size());
      for (std::size_t r = 0; r < a.regions.size(); ++r) {
        EXPECT_EQ(a.regions[r].ring_begin, b.regions[r].ring_begin);
        EXPECT_EQ(a.regions[r].ring_end, b.regions[r].ring_end);
      }
      ASSERT_EQ(a.rings.size(), b.rings.size());
      EXPECT_EQ(a.pinches, b.pinches);
      EXPECT_EQ(a.merged, b.merged);
      most_cached = std::max(most_cached, builder.cached());
    }
  }
  EXPECT_GT(most_cached, 0u);
  // Unions unused for a while are dropped: a few groups' worth per recent build, not one per build.
  EXPECT_LE(most_cached, 300u);
  builder.clear();
  EXPECT_EQ(builder.cached(), 0u);
}

TEST(Oracle, CatalogPlannerReturnsTheUpperBoundPath) {
  auto planner = make_planner("oracle", {{"tolerance", 1e-3}});
  const Sensed s = random_sensed(3, 60);
  ASSERT_TRUE(s.view.state_valid(s.start));
  Rng rng(1);
  const auto plan =
      planner->solve({EuclideanSpace<2>(s.view.bounds()), s.start, s.goal}, s.view, Deadline::in(1e-3), rng);
  ASSERT_TRUE(plan.solved());
  OracleOptions o;
  o.tolerance = 1e-3;
  const OracleResult r = optimal_query_cost(s.view, s.start, s.goal, o);
  EXPECT_EQ(plan.path, r.path);
  EXPECT_FALSE(exact::path_hits_sensed(plan.path, s.boxes, s.discs));

  const Sensed sealed = whole_boxes({{{-0.2, 0.1}, {0.2, 0.2}},
                                     {{0.1, -0.1}, {0.2, 0.1}},
                                     {{-0.2, -0.2}, {0.2, -0.1}},
                                     {{-0.2, -0.1}, {-0.1, 0.1}}},
                                    {-0.6, 0.0}, {0.0, 0.0});
  const auto none = planner->solve({EuclideanSpace<2>(sealed.view.bounds()), sealed.start, sealed.goal},
                                   sealed.view, Deadline::in(1e-3), rng);
  EXPECT_EQ(none.status, PlanStatus::unreachable);
}

}  // namespace
}  // namespace replan
