// The arm replanning loop (arm/replanning.hpp): runs re-checked by the Eigen reference robot
// of tests/support/arm_reference.hpp against the true obstacles, the velocity limits, determinism,
// holding and evasion. Plans stop after a number of iterations, so runs repeat exactly. Then
// the stages on their own: summarize against hand-computed records, the cloud filter, the
// executor and its timed paths, the map's clearance levels, the joint-count dispatch.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "arm_reference.hpp"
#include "replan/arm/replanning.hpp"
#include "replan/arm/replanning_cloud_filter.hpp"
#include "replan/arm/replanning_executor.hpp"
#include "replan/arm/replanning_map.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/fr3_model.hpp"

namespace {

using namespace replan;

std::map<std::string, double> by_name(const RobotModel& m, const std::vector<double>& q) {
  return test::joint_map(m, q);
}

ArmReplanningParams repeatable(const std::string& planner = "aorrtc") {
  ArmReplanningParams p;
  p.planner = planner;
  p.planning_iterations = 300;
  return p;
}

// Smallest reference clearance of the executed motion against the true obstacles, sampled
// every 1 ms of robot time; also checks the velocity limits between knots.
double reference_clearance(const RobotModel& m, const ArmScenario& s, const ArmRunResult& r) {
  static const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  double best = 1e300;
  for (std::size_t i = 1; i < r.executed.size(); ++i) {
    const TimedConfig &a = r.executed[i - 1], &b = r.executed[i];
    EXPECT_GE(b.t, a.t);
    for (std::size_t j = 0; j < 7; ++j)
      EXPECT_LE(std::abs(b.q[j] - a.q[j]), m.joints[j].velocity * (b.t - a.t) * (1 + 1e-9) + 1e-12)
          << "joint " << j << " faster than its limit at t = " << a.t;
    const int n = std::max(1, static_cast<int>(std::ceil((b.t - a.t) / 0.001)));
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      std::vector<double> q(7);
      for (std::size_t j = 0; j < 7; ++j) q[j] = a.q[j] + u * (b.q[j] - a.q[j]);
      best = std::min(best, ref.clearance(by_name(m, q), s.scene_at(a.t + u * (b.t - a.t)), false));
    }
  }
  return best;
}

TEST(ArmReplanning, ReachesTheGoalWithoutTouchingTheTrueObstacles) {
  const RobotModel m = builtin_fr3();
  for (const std::string& name : builtin_scenario_names())
    for (const char* planner : {"aorrtc", "rrt-connect-smoothed", "eit-star"}) {
      const ArmScenario s = vary_scenario(builtin_scenario(name), 3);
      const ArmRunResult r = run_arm_replanning(m, s, repeatable(planner), 3);
      EXPECT_TRUE(r.reached_goal) << name << " " << planner;
      EXPECT_EQ(r.audit.collisions, 0) << name << " " << planner << ": " << r.audit.first_collision;
      // The map pads the cloud by ~10 cm: the arm keeps well clear, not just out of contact.
      EXPECT_GT(reference_clearance(m, s, r), 0.04) << name << " " << planner;
      ASSERT_FALSE(r.executed.empty());
      EXPECT_EQ(r.executed.front().q, s.start);
      for (std::size_t j = 0; j < 7; ++j) EXPECT_NEAR(r.executed.back().q[j], s.goal[j], 1e-9);
      EXPECT_NEAR(r.executed.back().t, r.time_to_goal, 1e-12);
      EXPECT_GT(r.path_length, 0.0);
      EXPECT_GT(r.cycle_p50, 0.0);
      EXPECT_GE(r.cycle_p99, r.cycle_p50);
      EXPECT_GE(r.cycle_max, r.cycle_p99);
      EXPECT_GT(r.capt_p50, 0.0);
      ASSERT_FALSE(r.frames.empty());
      EXPECT_EQ(r.frames.back().status, ArmStatus::reached);
    }
}

TEST(ArmReplanning, TheSameSeedGivesTheSameRun) {
  const RobotModel m = builtin_fr3();
  const ArmScenario s = vary_scenario(builtin_scenario("swinging-sphere"), 5);
  const ArmRunResult a = run_arm_replanning(m, s, repeatable(), 5),
                     b = run_arm_replanning(m, s, repeatable(), 5);
  ASSERT_EQ(a.executed.size(), b.executed.size());
  for (std::size_t i = 0; i < a.executed.size(); ++i) {
    EXPECT_EQ(a.executed[i].t, b.executed[i].t);
    EXPECT_EQ(a.executed[i].q, b.executed[i].q);
  }
  EXPECT_EQ(a.time_to_goal, b.time_to_goal);
  // The run's statistics are those of its records.
  const ArmRunSummary s_a = summarize(a);
  EXPECT_EQ(s_a.path_length, a.path_length);
  EXPECT_EQ(s_a.stopped_time, a.stopped_time);
  EXPECT_EQ(s_a.cycles, a.cycle_log.size());
  EXPECT_EQ(s_a.planning_p99, a.planning_p99);
  EXPECT_TRUE(a.cycle_log.back().reached);
  EXPECT_TRUE(a.cycle_log.front().holding) << "the first period is spent planning";
  const ArmRunResult c = run_arm_replanning(m, s, repeatable(), 6);
  bool differs = c.executed.size() != a.executed.size();
  for (std::size_t i = 0; !differs && i < a.executed.size(); ++i)
    differs = a.executed[i].q != c.executed[i].q;
  EXPECT_TRUE(differs) << "another seed should plan other paths";
}

// A scenario whose goal is occupied for the whole run by a box the planner can see, and
// optionally a ball that drives into where the arm waits.
ArmScenario blocked_goal(bool with_ball) {
  ArmScenario s = vary_scenario(builtin_scenario("blocking-box"), 0);
  s.name = with_ball ? "blocked goal, ball" : "blocked goal";
  s.duration = 3.0;
  s.obstacles.clear();
  const RobotModel m = builtin_fr3();
  std::vector<Vec3> c(m.spheres.size());
  m.sphere_centres(s.goal.data(), c.data());
  MovingObstacle block;
  block.name = "block on the goal";
  block.half_extents = Vec3{{0.06, 0.06, 0.06}};
  block.waypoints.times = {0.0};
  block.waypoints.centres = {c.back()};
  s.obstacles.push_back(block);
  if (with_ball) {
    m.sphere_centres(s.start.data(), c.data());
    MovingObstacle ball;
    ball.name = "ball";
    ball.shape = ObstacleShape::sphere;
    ball.radius = 0.07;
    ball.waypoints.times = {0.2, 2.2};
    ball.waypoints.centres = {c.back() + Vec3{{0.6, 0.0, 0.05}}, c.back() + Vec3{{0.0, 0.0, 0.05}}};
    s.obstacles.push_back(ball);
  }
  return s;
}

TEST(ArmReplanning, HoldsStillWhenNoPathIsFoundAndCountsItAsStopped) {
  const RobotModel m = builtin_fr3();
  const ArmScenario s = blocked_goal(false);
  const ArmRunResult r = run_arm_replanning(m, s, repeatable(), 1);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.time_to_goal, s.duration);
  EXPECT_EQ(r.audit.collisions, 0);
  EXPECT_EQ(r.failed_plans, r.cycles);
  // Every period but the first (spent planning the first path) is stopped time.
  EXPECT_NEAR(r.stopped_time, s.duration - 0.02, 1e-9);
  for (const TimedConfig& k : r.executed) EXPECT_EQ(k.q, s.start);
}

TEST(ArmReplanning, EvadesAnObstacleThatDrivesIntoTheWaitingArm) {
  const RobotModel m = builtin_fr3();
  const ArmScenario s = blocked_goal(true);
  ArmReplanningParams hold = repeatable();
  hold.evade = false;
  const ArmRunResult held = run_arm_replanning(m, s, hold, 1);
  EXPECT_GT(held.audit.collisions, 0) << "without evasion the ball must hit the waiting arm";
  const ArmRunResult evaded = run_arm_replanning(m, s, repeatable(), 1);
  EXPECT_GT(evaded.evasions, 0u);
  EXPECT_EQ(evaded.audit.collisions, 0) << evaded.audit.first_collision;
  EXPECT_GT(reference_clearance(m, s, evaded), 0.0);
}

TEST(ArmReplanning, ParametersAreCheckedAndSettableByName) {
  ArmReplanningParams p;
  set_replanning_param(p, "control_period", 0.01, "here");
  EXPECT_EQ(p.control_period, 0.01);
  set_replanning_param(p, "evade", 0, "here");
  EXPECT_FALSE(p.evade);
  try {
    set_replanning_param(p, "period", 0.01, "file.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("file.toml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'period'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("control_period"), std::string::npos) << "lists the known names";
  }
  EXPECT_THROW(set_replanning_param(p, "evade", 2, "here"), Error);
  const RobotModel m = builtin_fr3();
  const ArmScenario s = vary_scenario(builtin_scenario("box-crossing"), 0);
  ArmReplanningParams bad;
  bad.control_period = 0.0;
  EXPECT_THROW(run_arm_replanning(m, s, bad, 1), Error);
  bad = ArmReplanningParams{};
  bad.planner = "no-such-planner";
  EXPECT_THROW(run_arm_replanning(m, s, bad, 1), Error);
  ArmScenario colliding = s;
  colliding.start[0] = 3.5;  // beyond the joint limit
  EXPECT_THROW(run_arm_replanning(m, colliding, ArmReplanningParams{}, 1), Error);
}

// Values that broke the loop's arithmetic (a duration of 1e300 s or a period of 1e-300 s
// overflowed the cycle count, and the run "finished" after 0 cycles) are errors naming them,
// for scenarios and parameters set in code as well as read from files.
TEST(ArmReplanning, ValuesThatWouldBreakTheLoopAreErrors) {
  const RobotModel m = builtin_fr3();
  const ArmScenario s = vary_scenario(builtin_scenario("box-crossing"), 0);
  auto error = [&](const ArmScenario& scenario, const ArmReplanningParams& p) -> std::string {
    try {
      (void)run_arm_replanning(m, scenario, p, 1);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  struct Case {
    const char* name;
    double ArmReplanningParams::*field;
    double value;
  };
  using P = ArmReplanningParams;
  const Case cases[] = {
      {"control_period", &P::control_period, 1e-300},
      {"control_period", &P::control_period, 2.0},
      {"planning_budget", &P::planning_budget, 1e300},
      {"audit_step", &P::audit_step, 1e-300},
      {"planning_iterations", &P::planning_iterations, 1e300},
      {"obstacle_speed_bound", &P::obstacle_speed_bound, 1e300},
      {"shadow_depth", &P::shadow_depth, 1e300},
      {"shadow_spacing", &P::shadow_spacing, 1e-300},
      {"sensor_padding", &P::sensor_padding, 1e300},
      {"sensor_padding", &P::sensor_padding, std::nan("")},
      {"speed_padding_periods", &P::speed_padding_periods, 1e300},
  };
  for (const Case& c : cases) {
    P p;
    p.*c.field = c.value;
    EXPECT_NE(error(s, p).find(c.name), std::string::npos)
        << c.name << " = " << c.value << ": " << error(s, p);
  }
  ArmScenario forever = s;
  forever.duration = 1e300;
  EXPECT_NE(error(forever, P{}).find("duration must be in (0, 3600] s"), std::string::npos)
      << error(forever, P{});
  forever.duration = std::nan("");
  EXPECT_NE(error(forever, P{}).find("duration"), std::string::npos);
  ArmScenario fast = s;
  fast.obstacles[0].waypoints.times = {0.0, 1e-300};
  EXPECT_NE(error(fast, P{}).find("moves faster than 200 m/s"), std::string::npos) << error(fast, P{});
}

ArmCycle cycle(double t, bool holding, bool planned, bool new_motion, double plan, double capt, double filter,
               std::size_t points) {
  ArmCycle c;
  c.t = t;
  c.holding = holding;
  c.planned = planned;
  c.new_motion = new_motion;
  c.status = planned && !new_motion ? PlanStatus::timeout : PlanStatus::solved;
  c.plan_seconds = plan;
  c.capt_seconds = capt;
  c.filter_seconds = filter;
  c.cycle_seconds = plan + capt + filter;
  c.points = points;
  return c;
}

// Five cycles of T = 20 ms, worked by hand: plan, a failed plan (over the period), an evasion,
// another failure, and the arrival at t = 0.09 s.
ArmRunRecord hand_record() {
  ArmRunRecord r;
  r.control_period = 0.02;
  r.duration = 1.0;
  r.cycle_log = {cycle(0.00, true, true, true, 0.004, 0.002, 0.004, 100),    // holding, but the first period
                 cycle(0.02, false, true, false, 0.020, 0.005, 0.005, 200),  // failed; 30 ms > T
                 cycle(0.04, true, true, true, 0.002, 0.002, 0.002, 300),    // evades (below)
                 cycle(0.06, true, true, false, 0.001, 0.001, 0.002, 50),    // failed, holding
                 cycle(0.08, false, false, false, 0.0, 0.001, 0.001, 10)};   // at the goal: no plan
  r.cycle_log[2].evaded = true;
  r.cycle_log[2].status = PlanStatus::invalid_start;
  r.cycle_log[4].reached = true;
  r.executed = {{0.0, {0, 0}}, {0.02, {0, 0}}, {0.05, {3, 4}}, {0.07, {3, 4}}, {0.09, {3, 5}}};
  return r;
}

TEST(ArmReplanningSummary, ComputesTheStatisticsFromTheRecords) {
  const ArmRunSummary s = summarize(hand_record());
  EXPECT_TRUE(s.reached_goal);
  EXPECT_EQ(s.time_to_goal, 0.09);
  EXPECT_NEAR(s.stopped_time, 0.04, 1e-15) << "cycles 2 and 3 hold; cycle 0 is the first period";
  EXPECT_DOUBLE_EQ(s.path_length, 6.0);  // 5 + 1
  EXPECT_EQ(s.cycles, 5u);
  EXPECT_EQ(s.failed_plans, 2u);
  EXPECT_EQ(s.evasions, 1u);
  EXPECT_EQ(s.overruns, 1u);
  // Planning times of the 4 cycles that planned, sorted 1, 2, 4, 20 ms: p50 at rank 1.5, p99 at 2.97.
  EXPECT_NEAR(s.planning_p50, 0.003, 1e-15);
  EXPECT_NEAR(s.planning_p99, 0.004 + 0.97 * 0.016, 1e-15);
  // Cycle times 2, 4, 6, 10, 30 ms.
  EXPECT_NEAR(s.cycle_p50, 0.006, 1e-15);
  EXPECT_NEAR(s.cycle_p99, 0.010 + 0.96 * 0.020, 1e-15);
  EXPECT_NEAR(s.cycle_max, 0.030, 1e-15);
  EXPECT_NEAR(s.capt_p50, 0.002, 1e-15);
  EXPECT_NEAR(s.filter_p50, 0.002, 1e-15);
  EXPECT_EQ(s.points_p50, 100.0);
}

TEST(ArmReplanningSummary, NotArrivedTakesTheDurationAndNoRecordsGiveZeros) {
  ArmRunRecord r = hand_record();
  r.cycle_log.back().reached = false;
  const ArmRunSummary s = summarize(r);
  EXPECT_FALSE(s.reached_goal);
  EXPECT_EQ(s.time_to_goal, 1.0);
  ArmRunRecord none;
  none.duration = 2.0;
  const ArmRunSummary z = summarize(none);
  EXPECT_FALSE(z.reached_goal);
  EXPECT_EQ(z.time_to_goal, 2.0);
  EXPECT_EQ(z.cycles, 0u);
  EXPECT_EQ(z.planning_p99, 0.0);
  EXPECT_EQ(z.cycle_max, 0.0);
  EXPECT_EQ(z.path_length, 0.0);
}

TEST(ArmReplanningCloudFilter, DropsTheRobotAndTheTableThinsAndAddsShadows) {
  Scene table;
  table.boxes.push_back({Vec3{{0.0, 0.0, -0.05}}, Mat3{}, Vec3{{1.0, 1.0, 0.05}}});  // top at z = 0
  const Vec3 sphere{{0.5, 0.0, 0.5}};
  const double radius = 0.1;
  const RobotSpheres robot{&sphere, &radius, 1};
  const Vec3 eye{{0.0, 0.0, 2.0}};
  ArmReplanningParams p;
  p.shadow_depth = 0.0;
  const std::vector<Vec3> seen = {Vec3{{0.5, 0.0, 0.61}},    // on the robot (within radius + 2 cm)
                                  Vec3{{-0.5, 0.5, 0.01}},   // on the table (within 1.5 cm)
                                  Vec3{{-0.5, -0.5, 0.5}},   // kept
                                  Vec3{{-0.5, -0.49, 0.5}},  // 1 cm from the previous one: thinned away
                                  Vec3{{0.3, 0.5, 0.5}}};    // kept
  std::vector<Vec3> raw = seen, out;
  CloudFilter(p, table, eye).apply(raw, robot, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], seen[2]);
  EXPECT_EQ(out[1], seen[4]);

  // Shadows: 0.1 m at 0.05 m spacing puts 2 points behind each kept point, along the ray from
  // the eye; behind a point 6 cm above the table they fall into the table and are dropped.
  p.shadow_depth = 0.1;
  p.shadow_spacing = 0.05;
  raw = {Vec3{{-0.5, -0.5, 0.5}}, Vec3{{0.3, 0.5, 0.06}}};
  CloudFilter(p, table, eye).apply(raw, robot, out);
  ASSERT_EQ(out.size(), 4u);
  std::size_t behind = 0;
  for (const Vec3& q : out) {
    EXPECT_GT(q[2], 0.015) << "no point on the table";
    const Vec3 d = q - Vec3{{-0.5, -0.5, 0.5}};
    if (norm(d) > 1e-12) {
      ++behind;
      EXPECT_GT(norm(q - eye), norm(Vec3{{-0.5, -0.5, 0.5}} - eye)) << "shadows lie behind the seen point";
    }
  }
  EXPECT_EQ(behind, 3u);  // 2 shadow points and the other seen point (whose first shadow is in the table)
}

TEST(ArmReplanningExecutor, TimesPathsAtTheVelocityLimits) {
  const std::vector<double> vmax = {1.0, 0.25};
  TimedPath out(5);  // longer than the result: shrunk
  time_path(Path<2>{Vec<2>{{0, 0}}, Vec<2>{{0, 0}}, Vec<2>{{2, 1}}}, 0.5, vmax, out);
  ASSERT_EQ(out.size(), 2u) << "the repeated waypoint is dropped";
  EXPECT_EQ(out[0].t, 0.5);
  EXPECT_EQ(out[1].t, 4.5) << "joint 1 is the slowest: 1 rad at 0.25 rad/s";
  EXPECT_EQ(out[1].q, (std::vector<double>{2, 1}));
  std::vector<double> q;
  config_at(out, 2.5, q);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  config_at(out, 9.0, q);
  EXPECT_EQ(q, out[1].q);
}

TEST(ArmReplanningExecutor, FollowsHoldsAndArrives) {
  const std::vector<double> start = {0, 0}, goal = {1, 0}, vmax = {1, 1};
  std::vector<TimedConfig> executed;
  ArmExecutor ex(start, goal, executed);
  ASSERT_EQ(executed.size(), 1u);

  ex.begin(0.0, 0.5);  // the first period: holding while the first plan is made
  EXPECT_TRUE(ex.holding());
  EXPECT_FALSE(ex.arrives());
  EXPECT_EQ(ex.q_next(), start);
  time_path(Path<2>{Vec<2>{{0, 0}}, Vec<2>{{1, 0}}}, 0.5, vmax, ex.next());
  EXPECT_FALSE(ex.advance());

  ex.begin(0.5, 1.0);  // moving: halfway at t = 1
  EXPECT_FALSE(ex.holding());
  EXPECT_FALSE(ex.arrives());
  EXPECT_EQ(ex.q_now(), start);
  EXPECT_DOUBLE_EQ(ex.q_next()[0], 0.5);
  hold_at(1.0, ex.q_next(), ex.next());  // no path found: hold where the arm will be
  EXPECT_FALSE(ex.advance());

  ex.begin(1.0, 1.5);
  EXPECT_TRUE(ex.holding());
  EXPECT_DOUBLE_EQ(ex.q_next()[0], 0.5);
  time_path(Path<2>{Vec<2>{{0.5, 0}}, Vec<2>{{1, 0}}}, 1.5, vmax, ex.next());
  EXPECT_FALSE(ex.advance());

  ex.begin(1.5, 2.0);  // the path ends on the goal at t = 2
  EXPECT_TRUE(ex.arrives());
  EXPECT_TRUE(ex.advance());
  EXPECT_EQ(ex.arrival_time(), 2.0);
  const std::vector<double> times = {0.0, 0.5, 1.0, 1.5, 2.0};
  ASSERT_EQ(executed.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(executed[i].t, times[i]) << i;
  EXPECT_EQ(executed[2].q, executed[3].q) << "held still during [1, 1.5]";
  EXPECT_EQ(executed.back().q, goal);
}

TEST(ArmReplanningMap, ClearanceLevelsGoFromThePlanningPaddingToTheBareCloud) {
  const RobotModel m = builtin_fr3();
  ArmMap<7> map(m, Scene{}, arm_planning_checker_params(), 0.06, 0.04);
  const std::vector<double> expected = {0.10, 0.08, 0.06, 0.03, 0.0};
  ASSERT_EQ(map.levels().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(map.levels()[i], expected[i], 1e-15) << i;
  EXPECT_NEAR(map.checker().cloud_padding(), 0.10, 1e-7);  // the checker pads in float
  map.use_level(3);
  EXPECT_NEAR(map.checker().cloud_padding(), 0.03, 1e-7);
  map.points() = {Vec3{{5, 5, 5}}};  // far away: every level is clear at the start
  map.build();
  const ArmScenario s = vary_scenario(builtin_scenario("box-crossing"), 0);
  Vec<7> q{};
  for (int j = 0; j < 7; ++j) q[j] = s.start[static_cast<std::size_t>(j)];
  map.use_level(0);
  EXPECT_TRUE(map.checker().state_valid(q));
}

TEST(ArmReplanning, ARobotWithAJointCountWithoutAPipelineIsAClearError) {
  RobotModel m = builtin_fr3();
  m.joints.resize(1);  // 1 joint: below the compiled counts
  for (RobotLink& l : m.links) l.body = std::min(l.body, 1);
  const ArmScenario s = vary_scenario(builtin_scenario("box-crossing"), 0);
  try {
    run_arm_replanning(m, s, repeatable(), 1);
    FAIL() << "a 1-joint robot has no compiled pipeline";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 movable joints"), std::string::npos) << what;
    EXPECT_NE(what.find("compiled for " + compiled_arm_dims()), std::string::npos) << what;
  }
}

}  // namespace
