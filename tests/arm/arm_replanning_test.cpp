// The arm replanning loop (arm/replanning.hpp): runs re-checked by the Eigen reference robot
// of tests/support/arm_reference.hpp against the true obstacles, the velocity limits, determinism,
// holding and evasion. Plans stop after a number of iterations, so runs repeat exactly.
#include <gtest/gtest.h>

#include <map>

#include "arm_reference.hpp"
#include "replan/arm/replanning.hpp"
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
  const ArmRunResult a = run_arm_replanning(m, s, repeatable(), 5), b = run_arm_replanning(m, s, repeatable(), 5);
  ASSERT_EQ(a.executed.size(), b.executed.size());
  for (std::size_t i = 0; i < a.executed.size(); ++i) {
    EXPECT_EQ(a.executed[i].t, b.executed[i].t);
    EXPECT_EQ(a.executed[i].q, b.executed[i].q);
  }
  EXPECT_EQ(a.time_to_goal, b.time_to_goal);
  const ArmRunResult c = run_arm_replanning(m, s, repeatable(), 6);
  bool differs = c.executed.size() != a.executed.size();
  for (std::size_t i = 0; !differs && i < a.executed.size(); ++i) differs = a.executed[i].q != c.executed[i].q;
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

}  // namespace
