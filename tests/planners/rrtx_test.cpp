// RRT^X: the graph stays consistent after every obstacle update (costs, parents, edge
// validity), every path passes the independent exact checker in full incremental runs, and on
// a static world it converges to a closed-form optimum like RRT*.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "exact_checker.hpp"
#include "overrun_probe.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/planners/rrt_star.hpp"
#include "replan/planners/rrtx.hpp"

namespace replan {
namespace {

using Planner = RrtX<2, SensedView>;
constexpr double kTol = 1e-9;

bool segment_hits_view(const Vec2& a, const Vec2& b, const SensedView& view) {
  for (std::size_t i = 0; i < view.piece_count(); ++i) {
    const auto p = view.piece(i);
    const Box2 box = p.whole ? p.rect : intersection(p.rect, p.disc.bounds());
    if (std::min(a[0], b[0]) > box.hi[0] + 1e-6 || std::max(a[0], b[0]) < box.lo[0] - 1e-6 ||
        std::min(a[1], b[1]) > box.hi[1] + 1e-6 || std::max(a[1], b[1]) < box.lo[1] - 1e-6)
      continue;  // far from the piece: the exact tests below cannot hit it
    if (p.whole ? exact::segment_hits_rect(a, b, p.rect)
                : exact::segment_hits_rect_and_disc(a, b, p.rect, p.disc))
      return true;
  }
  return false;
}

bool path_hits_view(const Path<2>& path, const SensedView& view) {
  for (std::size_t k = 1; k < path.size(); ++k)
    if (segment_hits_view(path[k - 1], path[k], view)) return true;
  return false;
}

// Every invariant of the graph after a query, against the view that query planned in.
void expect_consistent(const Planner& rrtx, const SensedView& view, const Problem<2>& problem,
                       const PlanResult<2>& result, double epsilon) {
  const auto n = static_cast<std::uint32_t>(rrtx.size());
  // Change detection found every edge whose validity changed: the flags agree with the view.
  std::size_t wrong_flags = 0;
  for (std::uint32_t e = 0; e < rrtx.edge_count(); ++e)
    if (rrtx.edge_blocked(e) == view.motion_valid(rrtx.state(rrtx.edge_a(e)), rrtx.state(rrtx.edge_b(e))))
      ++wrong_flags;
  EXPECT_EQ(wrong_flags, 0u) << "edges whose blocked flag disagrees with the view";

  std::size_t cost_errors = 0, colliding = 0, cycles = 0, stranded = 0;
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t p = rrtx.parent(v);
    if (p == Planner::none) {
      if (v != Planner::goal_vertex() && rrtx.lmc(v) != Planner::inf) ++stranded;
      continue;
    }
    const double d = distance(rrtx.state(v), rrtx.state(p));
    // lmc(v) never falls below its parent's cost plus the edge; it equals it (within epsilon)
    // once the parent is consistent (out of the queue).
    if (rrtx.lmc(v) < d + rrtx.lmc(p) - kTol) ++cost_errors;
    if (!rrtx.queued(p) && rrtx.lmc(v) > d + rrtx.lmc(p) + epsilon + kTol) ++cost_errors;
    if (segment_hits_view(rrtx.state(v), rrtx.state(p), view)) ++colliding;
    std::uint32_t u = v;
    for (std::uint32_t steps = 0; u != Planner::none && steps <= n; ++steps) u = rrtx.parent(u);
    if (u != Planner::none) ++cycles;
  }
  EXPECT_EQ(cost_errors, 0u) << "vertices whose cost is not parent cost + edge";
  EXPECT_EQ(colliding, 0u) << "tree edges that cross a known obstacle (exact checker)";
  EXPECT_EQ(cycles, 0u) << "parent chains that loop";
  EXPECT_EQ(stranded, 0u) << "vertices with a finite cost and no parent";

  const std::uint32_t robot = rrtx.robot_vertex();
  EXPECT_EQ(rrtx.state(robot), problem.start);
  if (!result.solved()) {
    EXPECT_TRUE(result.path.empty());
    return;
  }
  // The path follows parents from the robot vertex to the goal.
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), problem.start);
  EXPECT_EQ(result.path.back(), problem.goal);
  std::uint32_t v = robot;
  for (std::size_t i = 0; i < result.path.size() && v != Planner::goal_vertex(); ++i) {
    EXPECT_EQ(result.path[i], rrtx.state(v)) << "path point " << i;
    v = rrtx.parent(v);
  }
  EXPECT_LE(result.cost, rrtx.lmc(robot) + kTol);
  EXPECT_FALSE(path_hits_view(result.path, view)) << "returned path crosses a known obstacle";
}

// RRT^X behind the catalog interface, checking the graph after every query of a run.
class CheckedRrtX final : public QueryPlanner2D {
 public:
  explicit CheckedRrtX(RrtXParams p) : rrtx_(p) {}
  void begin_run() override { rrtx_.begin_run(); }
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                      Rng& rng) override {
    PlanResult<2> r = rrtx_.solve(problem, view, deadline, rng);
    expect_consistent(rrtx_, view, problem, r, rrtx_.params().epsilon);
    ++queries_;
    rechecked_ += rrtx_.last_rechecked_edges();
    return r;
  }
  int queries() const { return queries_; }
  std::size_t rechecked() const { return rechecked_; }
  const Planner& planner() const { return rrtx_; }

 private:
  Planner rrtx_;
  int queries_ = 0;
  std::size_t rechecked_ = 0;
};

RrtXParams capped(std::uint64_t iterations, bool initial = false, double epsilon = 0.0) {
  RrtXParams p;
  p.max_iterations = iterations;
  p.stop_at_first_solution = initial;
  p.epsilon = epsilon;
  return p;
}

SimulationOptions generous() {
  SimulationOptions o;
  o.budget = 30.0;  // never reached: the iteration cap ends each query, so runs repeat exactly
  o.max_queries = 300;
  return o;
}

std::vector<Disc> discs_of(const RunRecord& run, int first, int last) {
  std::vector<Disc> d;
  for (int j = first; j <= last; ++j)
    d.push_back({run.query_records[static_cast<std::size_t>(j)].start, run.sensor_range});
  return d;
}

// Every planned path of the run avoids the obstacles sensed by its query (static worlds).
void expect_paths_valid(const World& world, const RunRecord& run) {
  const auto boxes = world.boxes_at(0.0);
  for (const auto& q : run.query_records) {
    SCOPED_TRACE("query " + std::to_string(q.index));
    if (q.status != PlanStatus::solved) continue;
    ASSERT_GE(q.planned.size(), 2u);
    EXPECT_EQ(q.planned.front(), q.start);
    EXPECT_EQ(q.planned.back(), world.goal);
    EXPECT_FALSE(exact::path_hits_sensed(q.planned, boxes, discs_of(run, q.first_sensed_query, q.index)));
  }
  EXPECT_FALSE(exact::path_hits_boxes(run.global_path, boxes));
}

struct RunCase {
  std::string name;
  World world;
  int runs;
  std::uint64_t iterations;
};

std::vector<RunCase> run_cases() {
  return {{"wall_gap", wall_gap(), 3, 150},
          {"double_enclosure", double_enclosure(), 2, 100},
          {"random_rectangles_1", random_rectangles(1), 1, 150},
          {"random_rectangles_2", random_rectangles(2), 1, 150},
          {"random_rectangles_3", random_rectangles(3), 1, 150}};
}

void PrintTo(const RunCase& c, std::ostream* os) { *os << c.name; }

class IncrementalRuns : public ::testing::TestWithParam<RunCase> {};

TEST_P(IncrementalRuns, ConsistentAfterEveryUpdateAndPathsValid) {
  const RunCase& c = GetParam();
  for (const bool initial : {false, true}) {
    SCOPED_TRACE(initial ? "rrtx-initial" : "rrtx");
    CheckedRrtX planner(capped(c.iterations, initial));
    int successes = 0;
    for (int k = 0; k < c.runs; ++k) {
      const RunRecord run = simulate_run(c.world, planner, generous(), derive_seed(7, k));
      SCOPED_TRACE("run " + std::to_string(k));
      expect_paths_valid(c.world, run);
      successes += run.success ? 1 : 0;
      for (const auto& q : run.query_records) EXPECT_GE(q.uncounted_time, 0.0);
    }
    EXPECT_GT(successes, 0);
    EXPECT_GT(planner.rechecked(), 0u) << "no edge was ever rechecked: change detection idle";
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, IncrementalRuns, ::testing::ValuesIn(run_cases()),
                         [](const auto& info) { return info.param.name; });

// epsilon > 0: costs are consistent within epsilon.
TEST(RrtX, EpsilonConsistencyHolds) {
  CheckedRrtX planner(capped(150, false, 0.05));
  const World w = wall_gap();
  for (int k = 0; k < 2; ++k) {
    const RunRecord run = simulate_run(w, planner, generous(), derive_seed(11, k));
    expect_paths_valid(w, run);
  }
}

// A finite horizon rebuilds the view and drops old discs (pieces disappear); a moving obstacle
// changes pieces at every query. Both exercise the freed-edge path of the update.
TEST(RrtX, ConsistentWhenPiecesDisappearAndMove) {
  SimulationOptions o = generous();
  o.tau = 0.15;
  o.max_queries = 25;  // forgetting, the robot may wander: a few updates suffice here
  CheckedRrtX planner(capped(60));
  for (const World& w : {wall_gap(), double_enclosure()}) {
    const RunRecord run = simulate_run(w, planner, o, derive_seed(3, 0));
    EXPECT_GT(run.queries, 1);
  }
  World moving;
  moving.name = "moving";
  moving.start = {-0.5, 0.0};
  moving.goal = {0.5, 0.0};
  moving.sensor_range = 0.15;
  moving.obstacles.push_back({{{-0.05, -0.3}, {0.05, -0.1}}, {0.0, 0.3}});
  moving.obstacles.push_back({{{-0.3, 0.05}, {-0.2, 0.3}}, {}});
  o.tau = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const RunRecord run = simulate_run(moving, planner, o, derive_seed(5, k));
    EXPECT_GT(run.queries, 0);
  }
}

// Sabbadini et al.'s set-up: change detection is measured, recorded and not counted; with
// count_change_detection it is counted (and nothing is left uncounted).
TEST(RrtX, ChangeDetectionTimeIsRecordedAndOptionallyCounted) {
  const World w = double_enclosure();
  SimulationOptions o = generous();
  auto uncounted = make_planner("rrtx", {{"max_iterations", 100}});
  const RunRecord a = simulate_run(w, *uncounted, o, 1);
  double total = 0.0;
  for (const auto& q : a.query_records) {
    EXPECT_GE(q.uncounted_time, 0.0);
    EXPECT_GE(q.planning_time, 0.0);
    total += q.uncounted_time;
  }
  EXPECT_GT(total, 0.0);
  auto counted = make_planner("rrtx", {{"max_iterations", 100}, {"count_change_detection", 1}});
  const RunRecord b = simulate_run(w, *counted, o, 1);
  ASSERT_EQ(a.queries, b.queries);  // same seed, same iteration caps: the same run
  for (std::size_t i = 0; i < b.query_records.size(); ++i) {
    EXPECT_EQ(b.query_records[i].uncounted_time, 0.0);
    EXPECT_EQ(b.query_records[i].planned, a.query_records[i].planned);
  }
}

// begin_run forgets the previous run: the same seed gives the same run on a reused planner.
TEST(RrtX, BeginRunResetsTheGraph) {
  auto planner = make_planner("rrtx", {{"max_iterations", 80}});
  const World w = wall_gap();
  const RunRecord a = simulate_run(w, *planner, generous(), 42);
  const RunRecord b = simulate_run(w, *planner, generous(), 42);
  ASSERT_EQ(a.queries, b.queries);
  for (std::size_t i = 0; i < a.query_records.size(); ++i)
    EXPECT_EQ(a.query_records[i].planned, b.query_records[i].planned) << "query " << i;
  EXPECT_EQ(a.global_path, b.global_path);
}

// The graph persists across queries: RRT^X (initial), asked again from a point on its first
// path, has a path before drawing a single sample, no longer than the rest of the first one.
TEST(RrtX, ReusesItsGraphAcrossQueries) {
  const std::vector<Box2> rects{{{-0.2, -0.2}, {0.2, 0.2}}};
  SensedView view;
  view.sense(rects, Disc{{0.0, 0.0}, 100.0});
  Planner rrtx(capped(5000, true));
  Rng rng(3);
  Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.6, 0.0}, {0.6, 0.0}};
  const PlanResult<2> first = rrtx.solve(problem, view, Deadline::never(), rng);
  ASSERT_TRUE(first.solved());
  EXPECT_GT(first.iterations, 0u);
  expect_consistent(rrtx, view, problem, first, 0.0);
  const std::size_t size_after_first = rrtx.size();
  problem.start = lerp(first.path[0], first.path[1], 0.5);
  const PlanResult<2> second = rrtx.solve(problem, view, Deadline::never(), rng);
  ASSERT_TRUE(second.solved());
  expect_consistent(rrtx, view, problem, second, 0.0);
  EXPECT_EQ(second.iterations, 0u);
  EXPECT_EQ(rrtx.size(), size_after_first + 1);  // only the new robot vertex
  const double rest = first.cost - distance(first.path[0], problem.start);
  EXPECT_LE(second.cost, rest + 1e-9);
}

// On a static, fully known world RRT^X converges toward the optimum like RRT*: one square
// between start and goal, optimum 2 hypot(0.4, 0.2) + 0.4.
TEST(RrtX, ConvergesTowardTheOptimumLikeRrtStar) {
  const std::vector<Box2> rects{{{-0.2, -0.2}, {0.2, 0.2}}};
  SensedView view;
  view.sense(rects, Disc{{0.0, 0.0}, 100.0});
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.6, 0.0}, {0.6, 0.0}};
  const double optimum = 2.0 * std::hypot(0.4, 0.2) + 0.4;
  double rrtx_sum = 0.0, rrt_star_sum = 0.0;
  const int seeds = 4;
  for (int s = 0; s < seeds; ++s) {
    Planner rrtx(capped(2500));
    Rng rng(100 + s);
    const PlanResult<2> r = rrtx.solve(problem, view, Deadline::never(), rng);
    ASSERT_TRUE(r.solved());
    expect_consistent(rrtx, view, problem, r, 0.0);
    EXPECT_GE(r.cost, optimum - 1e-9);
    EXPECT_LT(r.cost, optimum * 1.06) << "seed " << s;
    ASSERT_FALSE(r.improvements.empty());
    EXPECT_LT(r.cost, r.improvements.front().cost + 1e-12);
    rrtx_sum += r.cost;

    RrtStarParams sp;
    sp.max_iterations = 2500;
    RrtStar<2, SensedView> rrt_star(sp);
    Rng rng2(100 + s);
    const PlanResult<2> q = rrt_star.solve(problem, view, Deadline::never(), rng2);
    ASSERT_TRUE(q.solved());
    rrt_star_sum += q.cost;
  }
  // Both close to the optimum, RRT^X no farther from it than RRT* plus a margin.
  EXPECT_LT(rrtx_sum / seeds - optimum, 0.5 * (rrt_star_sum / seeds - optimum) + 0.03);
}

// RRT^X (initial) stops at its first solution; full RRT^X keeps improving.
TEST(RrtX, InitialStopsAtTheFirstSolution) {
  const std::vector<Box2> rects{{{-0.2, -0.2}, {0.2, 0.2}}};
  SensedView view;
  view.sense(rects, Disc{{0.0, 0.0}, 100.0});
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.6, 0.0}, {0.6, 0.0}};
  Planner initial(capped(3000, true)), full(capped(3000));
  Rng a(9), b(9);
  const PlanResult<2> ri = initial.solve(problem, view, Deadline::never(), a);
  const PlanResult<2> rf = full.solve(problem, view, Deadline::never(), b);
  ASSERT_TRUE(ri.solved());
  ASSERT_TRUE(rf.solved());
  EXPECT_EQ(ri.improvements.size(), 1u);
  EXPECT_LT(ri.iterations, 3000u);
  EXPECT_EQ(rf.iterations, 3000u);
  EXPECT_LE(rf.cost, ri.cost + 1e-12);
  expect_consistent(initial, view, problem, ri, 0.0);
}

// Invalid endpoints are reported, not planned around.
TEST(RrtX, ReportsInvalidEndpoints) {
  const std::vector<Box2> rects{{{-0.2, -0.2}, {0.2, 0.2}}};
  SensedView view;
  view.sense(rects, Disc{{0.0, 0.0}, 100.0});
  Planner rrtx(capped(100));
  Rng rng(1);
  EXPECT_EQ(
      rrtx.solve({EuclideanSpace<2>(view.bounds()), {0.0, 0.0}, {0.6, 0.0}}, view, Deadline::never(), rng)
          .status,
      PlanStatus::invalid_start);
  EXPECT_EQ(
      rrtx.solve({EuclideanSpace<2>(view.bounds()), {-0.6, 0.0}, {0.1, 0.1}}, view, Deadline::never(), rng)
          .status,
      PlanStatus::invalid_goal);
}

// A checker that lists no pieces (here 3-D balls that appear and vanish between queries):
// RRT^X rechecks every edge at each query. Motions are checked exactly (closest point).
struct Balls3 {
  struct Ball {
    Vec<3> centre;
    double radius;
  };
  std::vector<Ball> balls;
  bool state_valid(const Vec<3>& p) const {
    for (const auto& b : balls)
      if (squared_distance(p, b.centre) <= b.radius * b.radius) return false;
    return true;
  }
  bool motion_valid(const Vec<3>& a, const Vec<3>& b) const {
    const Vec<3> d = b - a;
    const double dd = squared_norm(d);
    for (const auto& o : balls) {
      const double t = dd > 0 ? std::clamp(dot(o.centre - a, d) / dd, 0.0, 1.0) : 0.0;
      if (squared_distance(a + d * t, o.centre) <= o.radius * o.radius) return false;
    }
    return true;
  }
};

TEST(RrtX, AnyCheckerAnyDimensionObstaclesAppearAndVanish) {
  Box<3> bounds{{-1, -1, -1}, {1, 1, 1}};
  const Problem<3> problem{EuclideanSpace<3>(bounds), {-0.8, 0, 0}, {0.8, 0, 0}};
  Balls3 world{{{{0, 0, 0}, 0.3}}};
  RrtX<3, Balls3> rrtx(capped(600));
  Rng rng(5);
  const auto check = [&](const PlanResult<3>& r) {
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(r.path.front(), problem.start);
    EXPECT_EQ(r.path.back(), problem.goal);
    for (std::size_t i = 1; i < r.path.size(); ++i)  // independent: dense points
      for (int k = 0; k <= 200; ++k)
        EXPECT_TRUE(world.state_valid(lerp(r.path[i - 1], r.path[i], k / 200.0)));
    std::size_t wrong = 0, cost_errors = 0;
    for (std::uint32_t e = 0; e < rrtx.edge_count(); ++e)
      if (rrtx.edge_blocked(e) == world.motion_valid(rrtx.state(rrtx.edge_a(e)), rrtx.state(rrtx.edge_b(e))))
        ++wrong;
    for (std::uint32_t v = 0; v < rrtx.size(); ++v) {
      const std::uint32_t p = rrtx.parent(v);
      if (p == RrtX<3, Balls3>::none) continue;
      const double d = distance(rrtx.state(v), rrtx.state(p));
      if (rrtx.lmc(v) < d + rrtx.lmc(p) - kTol) ++cost_errors;
      if (!rrtx.queued(p) && rrtx.lmc(v) > d + rrtx.lmc(p) + kTol) ++cost_errors;
      if (!world.motion_valid(rrtx.state(v), rrtx.state(p))) ++cost_errors;
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_EQ(cost_errors, 0u);
  };
  const PlanResult<3> first = rrtx.solve(problem, world, Deadline::never(), rng);
  check(first);
  ASSERT_GE(first.path.size(), 3u);
  // A ball appears on the first path (away from start and goal): the path must change.
  world.balls.push_back({first.path[first.path.size() / 2], 0.12});
  ASSERT_TRUE(world.state_valid(problem.start) && world.state_valid(problem.goal));
  const PlanResult<3> second = rrtx.solve(problem, world, Deadline::never(), rng);
  check(second);
  EXPECT_GT(rrtx.last_rechecked_edges(), 0u);
  // It vanishes again: freed edges come back.
  world.balls.pop_back();
  const PlanResult<3> third = rrtx.solve(problem, world, Deadline::never(), rng);
  check(third);
  EXPECT_LE(third.cost, second.cost + 1e-9);
}

// --- The repair is interruptible ---------------------------------------------------------------
// RRT^X's overruns used to grow with the budget (16 / 49 / 240 ms at 1 / 10 / 100 ms on
// double-enclosure), in queries that drew no sample: orphaning a large subtree ran to the end
// whatever the deadline. A graph of 6000 samples between two corners, then a wall across the
// world (open at its right end) that cuts most of the tree: the repair orphans most of it.
const std::vector<Box2> kBeforeTheWall{{{-0.5, 0.3}, {-0.3, 0.5}}, {{0.2, -0.6}, {0.4, -0.4}}};
std::vector<Box2> with_the_wall() {
  std::vector<Box2> b = kBeforeTheWall;
  b.push_back({{-1.0, -0.02}, {0.6, 0.02}});
  return b;
}
SensedView known(const std::vector<Box2>& boxes) {
  SensedView v;
  v.sense(boxes, Disc{{0.0, 0.0}, 100.0});
  return v;
}
const Problem<2> kAcrossTheWall{EuclideanSpace<2>(Box2{{-1.0, -1.0}, {1.0, 1.0}}), {-0.8, -0.8}, {0.8, 0.8}};

struct Grown {
  Planner planner;
  Rng rng;
};
Grown grown_before_the_wall() {
  Grown g{Planner(capped(6000)), Rng(21)};
  const SensedView view = known(kBeforeTheWall);
  EXPECT_TRUE(g.planner.solve(kAcrossTheWall, view, Deadline::never(), g.rng).solved());
  g.planner.set_params(capped(300));  // the query after the wall: the repair, then 300 samples
  return g;
}

// A query whose deadline comes in the middle of the repair returns without a path; the repair
// resumes where it stopped (here in slices, between queries) and the next query ends exactly as
// one that repaired without interruption: the same graph, the same path.
TEST(RrtX, AnInterruptedRepairResumesAndEndsAsAnUninterruptedOne) {
  Grown a = grown_before_the_wall();
  Grown b = grown_before_the_wall();
  const SensedView walled = known(with_the_wall());
  const PlanResult<2> ra = a.planner.solve(kAcrossTheWall, walled, Deadline::never(), a.rng);
  EXPECT_TRUE(ra.solved());
  EXPECT_FALSE(a.planner.repair_pending());

  const PlanResult<2> cut = b.planner.solve(kAcrossTheWall, walled, Deadline::in(0.0), b.rng);
  EXPECT_EQ(cut.status, PlanStatus::timeout);
  EXPECT_EQ(cut.iterations, 0u);
  EXPECT_TRUE(cut.path.empty());
  ASSERT_TRUE(b.planner.repair_pending());
  int slices = 0;  // each call does a slice of the work before it looks at the (passed) deadline
  while (!b.planner.continue_repair(walled, Deadline::in(0.0))) ASSERT_LT(++slices, 1000000);
  EXPECT_GT(slices, 10) << "the repair was short: nothing was interrupted";
  EXPECT_FALSE(b.planner.repair_pending());

  const PlanResult<2> rb = b.planner.solve(kAcrossTheWall, walled, Deadline::never(), b.rng);
  EXPECT_EQ(rb.status, ra.status);
  EXPECT_EQ(rb.iterations, ra.iterations);
  EXPECT_EQ(rb.path, ra.path);
  ASSERT_EQ(b.planner.size(), a.planner.size());
  std::size_t differ = 0;
  for (std::uint32_t v = 0; v < a.planner.size(); ++v)
    differ += a.planner.g(v) != b.planner.g(v) || a.planner.lmc(v) != b.planner.lmc(v) ||
              a.planner.parent(v) != b.planner.parent(v);
  EXPECT_EQ(differ, 0u) << "vertices whose cost or parent differ";
  expect_consistent(b.planner, walled, kAcrossTheWall, rb, 0.0);
}

// Queries of 0.1 ms during that repair return at their deadline (the bound of every replan
// planner, deadline_property_test.cpp), without a path, until the repair is done; then they
// plan on a consistent graph. The overrun is measured on copies of the same state, best of 3,
// without the change detection (not counted by default, as the simulator does not count it).
TEST(RrtX, QueriesDuringALongRepairReturnAtTheirDeadline) {
  constexpr double kBudget = 1e-4, kBound = 0.2e-3;
  const Grown grown = grown_before_the_wall();
  const SensedView walled = known(with_the_wall());
  Planner planner = grown.planner;
  Rng rng = grown.rng;
  int interrupted = 0;
  double worst = 0.0;
  for (int q = 0; q < 20000; ++q) {
    if (q == 0 || q == 3) {  // the first query holds the whole repair; the fourth resumes it
      Planner copy = planner;
      Rng copy_rng = rng;
      const auto best = testing_overrun::best_overrun(
          kBudget, kBound,
          [&] {
            copy = planner;
            copy_rng = rng;
          },
          [&](const Deadline& d) {
            return copy.solve(kAcrossTheWall, walled, d, copy_rng).uncounted_seconds;
          });
      worst = std::max(worst, best.best());
      EXPECT_LT(best.best(), kBound) << "query " << q << ": wall " << best.wall * 1e3 << " ms, cpu bound "
                                     << best.cpu * 1e3 << " ms";
    }
    const PlanResult<2> r = planner.solve(kAcrossTheWall, walled, Deadline::in(kBudget), rng);
    if (!planner.repair_pending()) {  // done in this query: the robot moved, the queue shrank
      expect_consistent(planner, walled, kAcrossTheWall, r, 0.0);
      break;
    }
    ++interrupted;
    EXPECT_EQ(r.status, PlanStatus::timeout) << "query " << q;
    EXPECT_TRUE(r.path.empty()) << "query " << q;
    EXPECT_EQ(r.iterations, 0u) << "query " << q;
  }
  EXPECT_GT(interrupted, 3) << "the repair fit in a few budgets: nothing was interrupted";
  EXPECT_FALSE(planner.repair_pending());
  std::printf("  repair spread over %d queries of %g ms; worst overrun measured %.3f ms\n", interrupted,
              kBudget * 1e3, worst * 1e3);
  // Planning on: a path through the opening, valid in the view.
  planner.set_params(capped(2000));
  const PlanResult<2> r = planner.solve(kAcrossTheWall, walled, Deadline::never(), rng);
  ASSERT_TRUE(r.solved());
  expect_consistent(planner, walled, kAcrossTheWall, r, 0.0);
  EXPECT_FALSE(exact::path_hits_boxes(r.path, with_the_wall()));
}

// With count_change_detection the rechecks count against the budget and are interrupted too.
TEST(RrtX, CountedChangeDetectionIsInterruptedAndResumed) {
  Grown a = grown_before_the_wall();
  Grown b = grown_before_the_wall();
  RrtXParams counted = capped(300);
  counted.count_change_detection = true;
  b.planner.set_params(counted);
  const SensedView walled = known(with_the_wall());
  const PlanResult<2> ra = a.planner.solve(kAcrossTheWall, walled, Deadline::never(), a.rng);
  EXPECT_EQ(b.planner.solve(kAcrossTheWall, walled, Deadline::in(0.0), b.rng).status, PlanStatus::timeout);
  ASSERT_TRUE(b.planner.repair_pending());
  const std::size_t first_slice = b.planner.last_rechecked_edges();
  while (!b.planner.continue_repair(walled, Deadline::in(0.0))) {
  }
  EXPECT_LT(first_slice, b.planner.last_rechecked_edges()) << "the rechecks were not interrupted";
  const PlanResult<2> rb = b.planner.solve(kAcrossTheWall, walled, Deadline::never(), b.rng);
  EXPECT_EQ(rb.path, ra.path);
  EXPECT_EQ(rb.uncounted_seconds, 0.0);
  expect_consistent(b.planner, walled, kAcrossTheWall, rb, 0.0);
}

TEST(RrtX, CatalogEntries) {
  EXPECT_EQ(find_planner("rrtx").display_name, "RRT^X");
  EXPECT_EQ(find_planner("rrtx-initial").display_name, "RRT^X (initial)");
  const ParamValues v = resolve_params(find_planner("rrtx"), {});
  EXPECT_EQ(v.at("range"), 0.3);
  EXPECT_EQ(v.at("epsilon"), 0.0);
  EXPECT_EQ(v.at("count_change_detection"), 0.0);
}

}  // namespace
}  // namespace replan
