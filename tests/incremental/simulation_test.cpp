// Tests of the incremental planning loop, RRT-Connect, the summary statistics and the CLI.
// Collision claims are verified with tests/support/exact_checker.hpp, which shares no code with the
// planner's checker.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "exact_checker.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/free_space.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/incremental/summary.hpp"
#include "replan/planners/rrt_connect.hpp"

namespace replan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Disc> discs_of(const RunRecord& run, int first, int last) {
  std::vector<Disc> d;
  for (int j = first; j <= last; ++j)
    d.push_back({run.query_records[static_cast<std::size_t>(j)].start, run.sensor_range});
  return d;
}

bool in_bounds(const Path<2>& path, const Box2& b) {
  for (const auto& p : path)
    if (!b.contains(p)) return false;
  return true;
}

// `followed` is planned[0..k-1] followed by a point on the segment planned[k-1]planned[k].
::testing::AssertionResult is_prefix_part(const Path<2>& followed, const Path<2>& planned) {
  if (followed.size() < 2 || followed.size() > planned.size())
    return ::testing::AssertionFailure()
           << "followed has " << followed.size() << " points, planned " << planned.size();
  const std::size_t k = followed.size() - 1;
  for (std::size_t i = 0; i < k; ++i)
    if (!(followed[i] == planned[i]))
      return ::testing::AssertionFailure() << "followed[" << i << "] differs from planned";
  const Vec2 a = planned[k - 1], d = planned[k] - a, e = followed[k] - a;
  const double cross = d[0] * e[1] - d[1] * e[0], along = dot(d, e);
  if (std::abs(cross) > 1e-12 * norm(d) || along < -1e-15 || along > squared_norm(d) * (1 + 1e-12))
    return ::testing::AssertionFailure() << "last followed point is off planned segment " << k;
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// The exact checker itself: if it were blind, every safety test below would pass vacuously.

TEST(ExactChecker, RectangleContacts) {
  const Box2 r{{0, 0}, {1, 1}};
  EXPECT_TRUE(exact::path_hits_boxes({{-1, 0.5}, {2, 0.5}}, {r}));         // crossing
  EXPECT_TRUE(exact::path_hits_boxes({{-1, -1}, {0, 0}}, {r}));            // ends at a corner
  EXPECT_TRUE(exact::path_hits_boxes({{-1, 1}, {2, 1}}, {r}));             // along the top edge
  EXPECT_TRUE(exact::path_hits_boxes({{-1, 2}, {1, 0}}, {r}));             // through the corner (0, 1)
  EXPECT_TRUE(exact::path_hits_boxes({{0.2, 0.2}, {0.3, 0.3}}, {r}));      // wholly inside
  EXPECT_TRUE(exact::path_hits_boxes({{0.5, 0.5}}, {r}));                  // a one-point path
  EXPECT_FALSE(exact::path_hits_boxes({{-1, 0.0001}, {1, 2.0001}}, {r}));  // passes the corner
  EXPECT_FALSE(exact::path_hits_boxes({{-1, 1.0000001}, {2, 1.0000001}}, {r}));
  EXPECT_FALSE(exact::path_hits_boxes({{-1, -1}, {-1, 2}, {2, 2}}, {r}));
}

TEST(ExactChecker, SensedPiecesAreRectanglesIntersectDiscs) {
  const Box2 r{{0, 0}, {1, 1}};
  const Disc d{{0, 0}, 0.5};
  // Meets the rectangle and the disc, but not their intersection.
  EXPECT_FALSE(exact::path_hits_sensed({{-0.4, -0.1}, {-0.4, 0.9}, {0.9, 0.9}}, {r}, {d}));
  EXPECT_TRUE(exact::path_hits_sensed({{0.1, -1}, {0.1, 2}}, {r}, {d}));
  EXPECT_TRUE(exact::path_hits_sensed({{-1, 0.5}, {1, 0.5}}, {r}, {d}));      // touches at (0, 0.5)
  EXPECT_FALSE(exact::path_hits_sensed({{0.5, 0.5}, {0.9, 0.9}}, {r}, {d}));  // unsensed part
  // Rectangle 0 with disc 1: any pair counts.
  EXPECT_TRUE(exact::path_hits_sensed({{0.9, 0.9}, {0.95, 0.95}}, {r, {{5, 5}, {6, 6}}},
                                      {{{5, 5}, 0.1}, {{1, 1}, 0.2}}));
}

// The planner's checker and the exact checker agree on random segments (ties on a boundary
// have probability zero).
TEST(ExactChecker, AgreesWithSensedViewOnRandomSegments) {
  const World w = random_rectangles(3);
  const auto boxes = w.boxes_at(0);
  Rng rng(7);
  std::vector<Disc> discs;
  SensedView view(w.bounds);
  for (int k = 0; k < 30; ++k) {
    discs.push_back({{rng.uniform(-1, 1), rng.uniform(-1, 1)}, rng.uniform(0.05, 0.3)});
    view.sense(boxes, discs.back());
  }
  int collisions = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 a{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const Vec2 b{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const bool hit = exact::path_hits_sensed({a, b}, boxes, discs);
    collisions += hit;
    ASSERT_EQ(view.motion_valid(a, b), !hit) << "segment " << k;
  }
  EXPECT_GT(collisions, 100);
  EXPECT_LT(collisions, 2900);
}

// ---------------------------------------------------------------------------------------------
// (a)-(c) Safety and bookkeeping of whole runs.

struct SafetyCase {
  std::string label;
  std::string planner;
};

// Readable test names in ctest instead of the parameter's raw bytes.
void PrintTo(const SafetyCase& c, std::ostream* os) { *os << c.label << "/" << c.planner; }

World world_for(const std::string& label) {
  if (label == "wall_gap") return wall_gap();
  if (label == "double_enclosure") return double_enclosure();
  return random_rectangles(std::stoull(label.substr(label.rfind('_') + 1)));
}

class Safety : public ::testing::TestWithParam<SafetyCase> {
 protected:
  void SetUp() override { world_ = world_for(GetParam().label); }

  // Ten runs with a 10 ms budget, computed once per case and process.
  const std::vector<RunRecord>& runs() {
    static std::map<std::string, std::vector<RunRecord>> cache;
    const std::string key = GetParam().label + "/" + GetParam().planner;
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    auto planner = make_planner(GetParam().planner, {});
    SimulationOptions o;
    o.budget = 0.01;
    std::vector<RunRecord> r;
    for (int k = 0; k < 10; ++k) r.push_back(simulate_run(world_, *planner, o, derive_seed(42, k)));
    return cache[key] = std::move(r);
  }

  World world_;
};

TEST_P(Safety, GlobalPathMeetsNoTrueObstacle) {
  const auto boxes = world_.boxes_at(0);
  for (const auto& run : runs()) {
    SCOPED_TRACE("seed " + std::to_string(run.seed));
    ASSERT_FALSE(run.global_path.empty());
    EXPECT_EQ(run.global_path.front(), world_.start);
    EXPECT_FALSE(exact::path_hits_boxes(run.global_path, boxes));
    EXPECT_NE(run.outcome, RunOutcome::collision);
    EXPECT_EQ(run.success, run.outcome == RunOutcome::reached_goal);
    if (run.success) {
      EXPECT_EQ(run.global_path.back(), world_.goal);
    }
  }
}

TEST_P(Safety, PlannedPathsValidInSensedView) {
  const auto boxes = world_.boxes_at(0);
  int solved = 0;
  for (const auto& run : runs()) {
    for (const auto& q : run.query_records) {
      SCOPED_TRACE("seed " + std::to_string(run.seed) + " query " + std::to_string(q.index));
      if (q.status != PlanStatus::solved) {
        EXPECT_TRUE(q.planned.empty());
        continue;
      }
      ++solved;
      ASSERT_GE(q.planned.size(), 2u);
      EXPECT_EQ(q.planned.front(), q.start);
      EXPECT_EQ(q.planned.back(), world_.goal);
      EXPECT_TRUE(in_bounds(q.planned, world_.bounds));
      ASSERT_LE(q.first_sensed_query, q.index);
      EXPECT_FALSE(exact::path_hits_sensed(q.planned, boxes, discs_of(run, q.first_sensed_query, q.index)));
      EXPECT_TRUE(is_prefix_part(q.followed, q.planned));
      for (const auto& p : q.followed) EXPECT_LE(distance(p, q.start), run.sensor_range + 1e-9);
      if (!(q.followed.back() == world_.goal)) {
        EXPECT_NEAR(distance(q.followed.back(), q.start), run.sensor_range, 1e-9);
      }
    }
  }
  EXPECT_GT(solved, 0);
}

TEST_P(Safety, LengthsAndQueryCountsAddUp) {
  for (const auto& run : runs()) {
    SCOPED_TRACE("seed " + std::to_string(run.seed));
    ASSERT_EQ(static_cast<std::size_t>(run.queries), run.query_records.size());
    double length = 0.0, time = 0.0, overrun = 0.0;
    Path<2> concatenated{world_.start};
    for (std::size_t i = 0; i < run.query_records.size(); ++i) {
      const QueryRecord& q = run.query_records[i];
      EXPECT_EQ(q.index, static_cast<int>(i));
      // Each query starts where the previous one's followed part ended.
      EXPECT_EQ(q.start, concatenated.back());
      length += q.followed_length;
      time += q.planning_time;
      overrun = std::max(overrun, q.overrun);
      EXPECT_NEAR(q.followed_length, path_length(q.followed), 1e-12);
      if (!q.followed.empty())
        concatenated.insert(concatenated.end(), q.followed.begin() + 1, q.followed.end());
    }
    EXPECT_DOUBLE_EQ(run.path_length, length);
    EXPECT_NEAR(path_length(run.global_path), run.path_length, 1e-9);
    EXPECT_EQ(run.global_path, concatenated);
    EXPECT_DOUBLE_EQ(run.solution_time, time);
    EXPECT_EQ(run.max_overrun, overrun);
  }
}

// A planner that ignores what was sensed: the negative control showing the checks above bite.
class StraightLinePlanner final : public QueryPlanner2D {
 public:
  PlanResult<2> solve(const Problem<2>& p, const SensedView&, const Deadline&, Rng&) override {
    PlanResult<2> r;
    r.status = PlanStatus::solved;
    r.path = {p.start, p.goal};
    r.cost = distance(p.start, p.goal);
    return r;
  }
};

TEST(Simulation, BlindPlannerCollidesAndIsCaught) {
  const World w = wall_gap();
  StraightLinePlanner planner;
  const RunRecord r = simulate_run(w, planner, SimulationOptions{}, 1);
  EXPECT_EQ(r.outcome, RunOutcome::collision);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(exact::path_hits_boxes(r.global_path, w.boxes_at(0)));
  // The first disc does not reach the wall; the second sees it, and the straight line crosses it.
  ASSERT_EQ(r.query_records.size(), 2u);
  EXPECT_FALSE(exact::path_hits_sensed(r.query_records[0].planned, w.boxes_at(0), discs_of(r, 0, 0)));
  EXPECT_TRUE(exact::path_hits_sensed(r.query_records[1].planned, w.boxes_at(0), discs_of(r, 0, 1)));
}

std::vector<SafetyCase> safety_cases() {
  std::vector<std::string> labels{"wall_gap", "double_enclosure"};
  for (int s = 1; s <= 20; ++s) labels.push_back("random_rectangles_" + std::to_string(s));
  std::vector<SafetyCase> cases;
  for (const auto& l : labels)
    for (const char* p : {"rrt-connect", "rrt-connect-smoothed"}) cases.push_back({l, p});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Worlds, Safety, ::testing::ValuesIn(safety_cases()), [](const auto& info) {
  std::string name = info.param.label + "_" + info.param.planner;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

// ---------------------------------------------------------------------------------------------
// (d) Determinism with an iteration cap, (e) the query cap, (f) a planning failure.

TEST(Simulation, SameSeedSameRunWithIterationCap) {
  const World w = double_enclosure();
  SimulationOptions o;
  o.budget = 1.0;  // generous: the iteration cap, not the clock, must end every query
  for (const char* name : {"rrt-connect", "rrt-connect-smoothed"}) {
    SCOPED_TRACE(name);
    auto planner = make_planner(name, {{"max_iterations", 100000}});
    const RunRecord a = simulate_run(w, *planner, o, 5);
    const RunRecord b = simulate_run(w, *planner, o, 5);  // same planner object, reused memory
    ASSERT_TRUE(a.success);
    EXPECT_EQ(a.global_path, b.global_path);
    ASSERT_EQ(a.query_records.size(), b.query_records.size());
    std::uint64_t sampled = 0;  // the runs must involve sampling, not only straight lines
    for (const auto& q : a.query_records) sampled += q.iterations;
    EXPECT_GT(sampled, 0u);
    for (std::size_t i = 0; i < a.query_records.size(); ++i) {
      EXPECT_EQ(a.query_records[i].planned, b.query_records[i].planned);
      EXPECT_EQ(a.query_records[i].followed, b.query_records[i].followed);
      EXPECT_EQ(a.query_records[i].iterations, b.query_records[i].iterations);
    }
  }
}

TEST(Simulation, DifferentSeedDifferentRun) {
  const World w = double_enclosure();
  SimulationOptions o;
  o.budget = 1.0;
  auto planner = make_planner("rrt-connect", {{"max_iterations", 100000}});
  const RunRecord a = simulate_run(w, *planner, o, 5);
  const RunRecord b = simulate_run(w, *planner, o, 6);
  EXPECT_NE(a.global_path, b.global_path);
}

TEST(Simulation, QueryCapEndsTheRun) {
  const World w = double_enclosure();
  SimulationOptions o;
  o.budget = 0.05;
  o.max_queries = 1;
  auto planner = make_planner("rrt-connect", {});
  const RunRecord r = simulate_run(w, *planner, o, 1);
  EXPECT_EQ(r.outcome, RunOutcome::query_cap);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.queries, 1);
}

// The goal sealed inside a ring of four rectangles, all sensed from the start. Built directly:
// validate_world would reject the unreachable goal.
World sealed_goal_world() {
  World w;
  w.name = "sealed-goal";
  w.start = {-0.5, 0.0};
  w.goal = {0.5, 0.0};
  w.sensor_range = 3.0;
  for (const Box2& b : {Box2{{0.3, -0.2}, {0.7, -0.15}}, Box2{{0.3, 0.15}, {0.7, 0.2}},
                        Box2{{0.3, -0.2}, {0.35, 0.2}}, Box2{{0.65, -0.2}, {0.7, 0.2}}})
    w.obstacles.push_back({b, {}});
  return w;
}

TEST(Simulation, UnsolvableQueryFailsTheRunAfterTheBudget) {
  const World w = sealed_goal_world();
  ASSERT_FALSE(path_exists(w.bounds, w.boxes_at(0), w.start, w.goal));
  SimulationOptions o;
  o.budget = 0.01;
  auto planner = make_planner("rrt-connect", {});
  const RunRecord r = simulate_run(w, *planner, o, 1);
  EXPECT_EQ(r.outcome, RunOutcome::planning_failed);
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.query_records.size(), 1u);
  EXPECT_EQ(r.query_records[0].status, PlanStatus::timeout);
  EXPECT_GE(r.query_records[0].planning_time, o.budget);
  EXPECT_GT(r.query_records[0].iterations, 0u);
  EXPECT_EQ(r.path_length, 0.0);
}

TEST(Simulation, RejectsBadOptions) {
  const World w = wall_gap();
  auto planner = make_planner("rrt-connect", {});
  for (auto bad :
       {+[](SimulationOptions& o) { o.budget = -1; }, +[](SimulationOptions& o) { o.budget = kInf; },
        +[](SimulationOptions& o) { o.max_queries = 0; }, +[](SimulationOptions& o) { o.tau = 0; },
        +[](SimulationOptions& o) { o.robot_speed = 0; },
        +[](SimulationOptions& o) { o.sensor_range = -0.1; }}) {
    SimulationOptions o;
    bad(o);
    EXPECT_THROW(simulate_run(w, *planner, o, 1), Error);
  }
}

// ---------------------------------------------------------------------------------------------
// (g) The retrospective horizon and moving obstacles.

World moving_world(Vec2 velocity, Box2 box) {
  World w;
  w.name = "moving";
  w.start = {-0.5, 0.0};
  w.goal = {0.5, 0.0};
  w.sensor_range = 0.1;
  w.obstacles.push_back({box, velocity});
  w.obstacles.push_back({{{-0.2, 0.05}, {-0.1, 0.3}}, {}});
  return w;
}

// Does the robot, following the run's queries at `speed`, touch a moving obstacle? Checked in
// each obstacle's frame, where the motion is a segment against its box at time 0.
bool run_touches_moving(const World& w, const RunRecord& run, double speed) {
  for (const auto& q : run.query_records) {
    double t = q.robot_time;
    for (std::size_t k = 1; k < q.followed.size(); ++k) {
      const double t1 = t + distance(q.followed[k - 1], q.followed[k]) / speed;
      for (const auto& o : w.obstacles)
        if (exact::path_hits_boxes({q.followed[k - 1] - o.velocity * t, q.followed[k] - o.velocity * t1},
                                   {o.box}))
          return true;
      t = t1;
    }
  }
  return false;
}

TEST(Simulation, MovingObstacleRunReportsConsistentOutcome) {
  const World w = moving_world({0.0, 0.05}, {{-0.05, -0.3}, {0.05, -0.1}});
  ASSERT_FALSE(w.is_static());
  auto planner = make_planner("rrt-connect", {});
  SimulationOptions o;
  o.budget = 0.02;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RunRecord r = simulate_run(w, *planner, o, seed);
    EXPECT_EQ(r.success, r.outcome == RunOutcome::reached_goal);
    EXPECT_EQ(static_cast<std::size_t>(r.queries), r.query_records.size());
    EXPECT_EQ(run_touches_moving(w, r, o.robot_speed), r.outcome == RunOutcome::collision);
    if (r.success) {
      EXPECT_EQ(r.global_path.back(), w.goal);
    }
  }
}

TEST(Simulation, FastObstacleHittingTheRobotIsACollision) {
  // Unseen at the first query (outside the first disc), it sweeps across the robot's line.
  const World w = moving_world({-5.0, 0.0}, {{0.0, -0.5}, {0.2, 0.5}});
  auto planner = make_planner("rrt-connect", {});
  SimulationOptions o;
  o.budget = 0.02;
  o.sensor_range = 0.1;
  const RunRecord r = simulate_run(w, *planner, o, 1);
  EXPECT_EQ(r.outcome, RunOutcome::collision);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(run_touches_moving(w, r, o.robot_speed));
}

TEST(Simulation, TinyHorizonKeepsOnlyTheCurrentDisc) {
  for (const World& w : {moving_world({0.0, 0.05}, {{-0.05, -0.3}, {0.05, -0.1}}), wall_gap()}) {
    SimulationOptions o;
    o.budget = 0.02;
    o.tau = 1e-9;
    auto planner = make_planner("rrt-connect", {});
    const RunRecord r = simulate_run(w, *planner, o, 3);
    ASSERT_GT(r.query_records.size(), 1u);
    for (const auto& q : r.query_records) EXPECT_EQ(q.first_sensed_query, q.index);
  }
}

TEST(Simulation, InfiniteHorizonKeepsEveryDisc) {
  for (const World& w : {moving_world({0.0, 0.05}, {{-0.05, -0.3}, {0.05, -0.1}}), wall_gap()}) {
    SimulationOptions o;
    o.budget = 0.02;
    ASSERT_TRUE(std::isinf(o.tau));
    auto planner = make_planner("rrt-connect", {});
    const RunRecord r = simulate_run(w, *planner, o, 3);
    ASSERT_GT(r.query_records.size(), 1u);
    for (const auto& q : r.query_records) EXPECT_EQ(q.first_sensed_query, 0);
  }
}

// ---------------------------------------------------------------------------------------------
// (h) follow_until_exit.

TEST(FollowUntilExit, PathInsideTheDiscIsFollowedWhole) {
  const Path<2> path{{0, 0}, {0.5, 0}, {0.5, 0.5}};
  Path<2> followed;
  EXPECT_TRUE(follow_until_exit(path, {{0, 0}, 1.0}, followed));
  EXPECT_EQ(followed, path);
}

TEST(FollowUntilExit, LeavingPathStopsOnTheCircle) {
  Path<2> followed;
  EXPECT_FALSE(follow_until_exit({{0, 0}, {2, 0}}, {{0, 0}, 1.0}, followed));
  ASSERT_EQ(followed.size(), 2u);
  EXPECT_NEAR(followed[1][0], 1.0, 1e-12);
  EXPECT_EQ(followed[1][1], 0.0);

  const Path<2> bent{{0.1, 0.2}, {0.5, 0.2}, {0.5, 3}, {0, 0}};
  const Disc d{{0.1, 0.2}, 0.7};
  EXPECT_FALSE(follow_until_exit(bent, d, followed));
  ASSERT_EQ(followed.size(), 3u);
  EXPECT_EQ(followed[1], bent[1]);
  EXPECT_NEAR(distance(followed[2], d.center), d.radius, 1e-12);
  EXPECT_NEAR(followed[2][0], 0.5, 1e-12);  // on the segment it left by
}

TEST(FollowUntilExit, TouchingTheCircleFromInsideContinues) {
  // (1, 0) and (0, -1) lie exactly on the closed disc's boundary.
  const Path<2> path{{0, 0}, {1, 0}, {0, 0.5}, {0, -1}};
  Path<2> followed;
  EXPECT_TRUE(follow_until_exit(path, {{0, 0}, 1.0}, followed));
  EXPECT_EQ(followed, path);
}

TEST(FollowUntilExit, EmptyPathFollowsNothing) {
  Path<2> followed{{1, 1}};
  EXPECT_FALSE(follow_until_exit({}, {{0, 0}, 1.0}, followed));
  EXPECT_TRUE(followed.empty());
}

// ---------------------------------------------------------------------------------------------
// (i) Summary statistics.

RunRecord fake_run(bool success, double length, double time, int queries,
                   std::vector<double> query_times = {}, double budget = 0.001) {
  RunRecord r;
  r.success = success;
  r.outcome = success ? RunOutcome::reached_goal : RunOutcome::planning_failed;
  r.path_length = length;
  r.solution_time = time;
  r.queries = queries;
  for (double t : query_times) {
    QueryRecord q;
    q.planning_time = t;
    q.overrun = std::max(0.0, t - budget);
    r.max_overrun = std::max(r.max_overrun, q.overrun);
    r.query_records.push_back(q);
  }
  return r;
}

TEST(Summary, FailedRunsCountAsInfinite) {
  const Summary s =
      summarize({fake_run(true, 2.0, 0.1, 4), fake_run(false, 0.5, 0.01, 1), fake_run(false, 0.7, 0.02, 2)});
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.successes, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0 / 3.0);
  EXPECT_EQ(s.median_path_length, kInf);  // a failed run's short length must not count
  EXPECT_EQ(s.median_solution_time, kInf);
  EXPECT_EQ(s.median_queries, kInf);
  EXPECT_EQ(s.total_queries, 7);
}

TEST(Summary, MedianOfSuccessesAndOneFailure) {
  const Summary odd =
      summarize({fake_run(true, 3.0, 0.3, 9), fake_run(false, 0.1, 0.1, 1), fake_run(true, 1.0, 0.2, 5)});
  EXPECT_EQ(odd.median_path_length, 3.0);  // sorted: 1, 3, inf
  EXPECT_EQ(odd.median_solution_time, 0.3);
  EXPECT_EQ(odd.median_queries, 9.0);
  const Summary even = summarize({fake_run(true, 3.0, 0.3, 9), fake_run(false, 0.1, 0.1, 1),
                                  fake_run(true, 1.0, 0.2, 5), fake_run(true, 2.0, 0.1, 6)});
  EXPECT_DOUBLE_EQ(even.median_path_length, 2.5);  // sorted: 1, 2, 3, inf
  EXPECT_DOUBLE_EQ(even.success_rate, 0.75);
  EXPECT_EQ(summarize({fake_run(true, 1.0, 0.1, 1), fake_run(false, 0, 0, 1)}).median_path_length, kInf);
}

TEST(Summary, QueryTimesAndOverruns) {
  const Summary s =
      summarize({fake_run(true, 1.0, 0.0, 2, {0.0005, 0.0012}), fake_run(false, 0.0, 0.0, 1, {0.0011})});
  EXPECT_DOUBLE_EQ(s.median_query_time, 0.0011);
  EXPECT_NEAR(s.max_overrun, 0.0002, 1e-15);
  // Overruns 0, 0.0001, 0.0002: the 0.99 quantile interpolates 98% of the way to the largest.
  EXPECT_NEAR(s.p99_overrun, 0.000198, 1e-15);
  const Summary none = summarize({});
  EXPECT_EQ(none.runs, 0);
  EXPECT_EQ(none.success_rate, 0.0);
  EXPECT_TRUE(std::isnan(none.median_path_length));
}

// ---------------------------------------------------------------------------------------------
// (j) RRT-Connect called directly.

using Planner = RrtConnect<2, SensedView>;

SensedView fully_sensed(const World& w, std::vector<Disc>& discs) {
  SensedView view(w.bounds);
  discs = {{{0, 0}, 3.0}};  // covers all of [-1, 1]^2
  view.sense(w.boxes_at(0), discs[0]);
  return view;
}

TEST(RrtConnect, EmptyViewGivesTheStraightLine) {
  const SensedView view;
  Planner planner;
  Rng rng(1);
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.9, -0.3}, {0.8, 0.7}};
  const PlanResult<2> r = planner.solve(problem, view, Deadline::never(), rng);
  EXPECT_EQ(r.status, PlanStatus::solved);
  EXPECT_EQ(r.path, (Path<2>{problem.start, problem.goal}));
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_DOUBLE_EQ(r.cost, distance(problem.start, problem.goal));
}

TEST(RrtConnect, InvalidEndpoints) {
  SensedView view;
  view.add({{0, 0}, {0.2, 0.2}}, {{0.1, 0.1}, 0.5});
  Planner planner;
  Rng rng(1);
  const EuclideanSpace<2> space(view.bounds());
  EXPECT_EQ(planner.solve({space, {0.1, 0.1}, {0.5, 0.5}}, view, Deadline::never(), rng).status,
            PlanStatus::invalid_start);
  EXPECT_EQ(planner.solve({space, {1.5, 0.0}, {0.5, 0.5}}, view, Deadline::never(), rng).status,
            PlanStatus::invalid_start);
  EXPECT_EQ(planner.solve({space, {0.5, 0.5}, {0.2, 0.2}}, view, Deadline::never(), rng).status,
            PlanStatus::invalid_goal);
}

TEST(RrtConnect, IterationCapOnAnUnsolvableProblem) {
  const World w = sealed_goal_world();
  std::vector<Disc> discs;
  const SensedView view = fully_sensed(w, discs);
  RrtConnectParams p;
  p.max_iterations = 500;
  Planner planner(p);
  Rng rng(1);
  const auto r = planner.solve({EuclideanSpace<2>(w.bounds), w.start, w.goal}, view, Deadline::never(), rng);
  EXPECT_EQ(r.status, PlanStatus::iteration_cap);
  EXPECT_EQ(r.iterations, 500u);
  EXPECT_TRUE(r.path.empty());
}

TEST(RrtConnect, SmoothingOnlyShortensAndStaysValid) {
  RrtConnectParams raw_params;
  raw_params.max_iterations = 1000000;
  RrtConnectParams smooth_params = raw_params;
  smooth_params.simplify = true;
  smooth_params.simplifier.smoothing_passes = 2;
  Planner raw(raw_params), smoothed(smooth_params);
  int strictly_shorter = 0;
  for (const World& w : {wall_gap(), double_enclosure(), random_rectangles(2)}) {
    std::vector<Disc> discs;
    const SensedView view = fully_sensed(w, discs);
    const auto boxes = w.boxes_at(0);
    const Problem<2> problem{EuclideanSpace<2>(w.bounds), w.start, w.goal};
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      SCOPED_TRACE(w.name + " seed " + std::to_string(seed));
      Rng r1(seed), r2(seed);
      const auto a = raw.solve(problem, view, Deadline::never(), r1);
      const auto b = smoothed.solve(problem, view, Deadline::never(), r2);
      ASSERT_TRUE(a.solved());
      ASSERT_TRUE(b.solved());
      EXPECT_EQ(a.iterations, b.iterations);  // same samples: the simplifier draws none
      // Shortcuts and corner cuts obey the triangle inequality; allow only rounding.
      EXPECT_LE(b.cost, a.cost + 1e-12);
      EXPECT_DOUBLE_EQ(b.cost, path_length(b.path));
      strictly_shorter += b.cost < a.cost - 1e-9;
      for (const auto* path : {&a.path, &b.path}) {
        EXPECT_EQ(path->front(), w.start);
        EXPECT_EQ(path->back(), w.goal);
        EXPECT_TRUE(in_bounds(*path, w.bounds));
        EXPECT_FALSE(exact::path_hits_sensed(*path, boxes, discs));
        EXPECT_FALSE(exact::path_hits_boxes(*path, boxes));
      }
    }
  }
  EXPECT_GT(strictly_shorter, 0);
}

// ---------------------------------------------------------------------------------------------
// The CLI binary: successful commands (the error cases are ctest scripts, cli_tests.cmake).

using testing_cli::CliResult;
using testing_cli::read_json;
using testing_cli::run_cli;
using testing_cli::scratch_dir;

TEST(Cli, RunWritesSummary) {
  const auto dir = scratch_dir();
  const auto summary = dir / "summary.json";
  const CliResult r =
      run_cli("run --world wall-gap --planner rrt-connect --budget 0.001 --runs 5 --seed 1 --summary '" +
              summary.string() + "'");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("wall-gap"), std::string::npos);
  const auto j = read_json(summary);
  for (const char* key :
       {"runs", "success_rate", "median_path_length", "median_solution_time", "median_queries"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("runs"), 5);
  const double rate = j.at("success_rate");
  EXPECT_GE(rate, 0.0);
  EXPECT_LE(rate, 1.0);
  // With 5 runs the median is the third: finite (a number) iff at least 3 runs succeeded.
  const bool finite = j.at("successes").get<int>() >= 3;
  for (const char* key : {"median_path_length", "median_solution_time", "median_queries"}) {
    EXPECT_EQ(j.at(key).is_number(), finite) << key;
    EXPECT_EQ(j.at(key).is_null(), !finite) << key;
  }
  if (finite) {
    EXPECT_GT(j.at("median_path_length").get<double>(), 0.3);  // > |goal - start|
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, HelpListsPlannersAndWorlds) {
  for (const char* args : {"--help", "run --help"}) {
    SCOPED_TRACE(args);
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0);
    for (const char* name :
         {"rrt-connect ", "rrt-connect-smoothed", "wall-gap", "double-enclosure", "random-rectangles"})
      EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
}

TEST(Cli, ExportedWorldRunsAndRoundTrips) {
  const auto dir = scratch_dir();
  const auto file = dir / "wall-gap.toml", summary = dir / "summary.json";
  ASSERT_EQ(run_cli("world export --world wall-gap --out '" + file.string() + "'").status, 0);
  const World loaded = load_world_file(file.string());
  const World original = wall_gap();
  ASSERT_EQ(loaded.obstacles.size(), original.obstacles.size());
  for (std::size_t i = 0; i < loaded.obstacles.size(); ++i)
    EXPECT_EQ(loaded.obstacles[i].box, original.obstacles[i].box);
  EXPECT_EQ(loaded.start, original.start);
  EXPECT_EQ(loaded.goal, original.goal);
  EXPECT_EQ(loaded.sensor_range, original.sensor_range);
  const CliResult r =
      run_cli("run --world '" + file.string() +
              "' --planner rrt-connect-smoothed --budget 0.01 --runs 2 --summary '" + summary.string() + "'");
  ASSERT_EQ(r.status, 0);
  const auto j = read_json(summary);
  EXPECT_EQ(j.at("runs"), 2);
  EXPECT_EQ(j.at("config").at("world_name"), "wall-gap");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan
