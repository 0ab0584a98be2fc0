// Arm replanning scenarios (arm/scenario.hpp) and the independent motion audit
// (arm/motion_audit.hpp), against the Eigen reference robot of tests/support/arm_reference.hpp.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "arm_reference.hpp"
#include "replan/arm/motion_audit.hpp"
#include "replan/arm/scenario.hpp"
#include "replan/collision/arm_checker.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/fr3_model.hpp"

namespace {

using namespace replan;

std::map<std::string, double> by_name(const RobotModel& m, const std::vector<double>& q) {
  return test::joint_map(m, q);
}

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_scenario_yaml(yaml, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ArmScenario, BuiltInFr3IsTheRepositoryModel) {
  const RobotModel a = builtin_fr3(), b = load_robot(test::fr3_urdf(), test::fr3_srdf());
  ASSERT_EQ(a.dof(), 7);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  const std::vector<double> q = {0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5};
  std::vector<Vec3> ca(a.spheres.size()), cb(b.spheres.size());
  a.sphere_centres(q.data(), ca.data());
  b.sphere_centres(q.data(), cb.data());
  for (std::size_t i = 0; i < ca.size(); ++i) EXPECT_NEAR(distance(ca[i], cb[i]), 0.0, 1e-12);
  for (const RobotJoint& j : a.joints) EXPECT_GT(j.velocity, 0.0) << j.name;
}

// Every variation's start and goal are collision-free, with margin, at every time: the
// obstacles never drive into the arm where it starts or ends (reference clearance).
TEST(ArmScenario, BuiltInStartsAndGoalsStayClearOfEveryObstacle) {
  const RobotModel m = builtin_fr3();
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  for (const std::string& name : builtin_scenario_names()) {
    const ScenarioSpec spec = builtin_scenario(name);
    for (std::uint64_t seed = 0; seed <= 100; ++seed) {
      const ArmScenario s = vary_scenario(spec, seed);
      ASSERT_EQ(s.start.size(), 7u);
      EXPECT_GT(ref.clearance(by_name(m, s.start), s.static_scene(), true), 0.0) << s.name;
      EXPECT_GT(ref.clearance(by_name(m, s.goal), s.static_scene(), true), 0.0) << s.name;
      for (double t = 0.0; t <= s.duration; t += 0.05) {
        const Scene w = s.scene_at(t);
        EXPECT_GT(ref.clearance(by_name(m, s.start), w, false), 0.02) << s.name << " start, t = " << t;
        EXPECT_GT(ref.clearance(by_name(m, s.goal), w, false), 0.02) << s.name << " goal, t = " << t;
      }
      EXPECT_LE(s.max_obstacle_speed(), 0.6) << s.name << ": faster than the default speed bound";
    }
  }
}

// The obstacles do get in the way: the direct joint-space motion from start to goal at the
// velocity limits would hit one in the nominal scenario.
TEST(ArmScenario, BuiltInObstaclesBlockTheDirectMotion) {
  const RobotModel m = builtin_fr3();
  for (const std::string& name : builtin_scenario_names()) {
    const ArmScenario s = vary_scenario(builtin_scenario(name), 0);
    double duration = 0.0;
    for (std::size_t j = 0; j < 7; ++j)
      duration = std::max(duration, std::abs(s.goal[j] - s.start[j]) / m.joints[j].velocity);
    // Leaving after the first control period, as the replanning loop does.
    const MotionAudit a = audit_motion(m, s, {{0.0, s.start}, {0.02, s.start}, {0.02 + duration, s.goal}});
    EXPECT_GT(a.collisions, 0) << name;
  }
}

TEST(ArmScenario, VariationsAreSeededAndSeedZeroIsNominal) {
  const ScenarioSpec spec = builtin_scenario("box-crossing");
  const ArmScenario n = vary_scenario(spec, 0), a = vary_scenario(spec, 7), b = vary_scenario(spec, 7),
                    c = vary_scenario(spec, 8);
  EXPECT_EQ(n.start, spec.nominal.start);
  EXPECT_EQ(distance(n.scene_at(1.0).boxes.at(1).centre, spec.nominal.scene_at(1.0).boxes.at(1).centre), 0.0);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(distance(a.scene_at(1.0).boxes.at(1).centre, b.scene_at(1.0).boxes.at(1).centre), 0.0);
  EXPECT_NE(a.start, c.start);
  EXPECT_GT(distance(a.scene_at(1.0).boxes.at(1).centre, c.scene_at(1.0).boxes.at(1).centre), 0.0);
}

TEST(ArmScenario, MotionsFollowTheirKeyframesAndSwing) {
  MovingObstacle o;
  o.waypoints.times = {1.0, 3.0};
  o.waypoints.centres = {Vec3{{0, 0, 0}}, Vec3{{1, 0, 0}}};
  EXPECT_NEAR(o.centre_at(0.0)[0], 0.0, 1e-12);  // waits at the first keyframe
  EXPECT_NEAR(o.centre_at(2.0)[0], 0.5, 1e-12);
  EXPECT_NEAR(o.centre_at(9.0)[0], 1.0, 1e-12);
  EXPECT_NEAR(o.max_speed(), 0.5, 1e-12);
  MovingObstacle p;
  p.swings = true;
  p.swing.pivot = Vec3{{0, 0, 1}};
  p.swing.length = 0.5;
  p.swing.amplitude = 0.4;
  p.swing.period = 2.0;
  for (double t : {0.0, 0.3, 1.1}) EXPECT_NEAR(distance(p.centre_at(t), p.swing.pivot), 0.5, 1e-12);
  EXPECT_NEAR(p.centre_at(0.0)[2], 0.5, 1e-12);  // hangs straight down at phase 0
  // The fastest point is the bottom: length * amplitude * 2 pi / period.
  EXPECT_NEAR(p.max_speed(), 0.5 * 0.4 * M_PI, 1e-3);
}

TEST(ArmScenario, YamlFileParsesEveryField) {
  const ScenarioSpec s = parse_scenario_yaml(R"(
name: two
start: [0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
goal: [-0.9, 0.35, 0, -1.9, 0, 2.25, 0.785]
duration: 6
static:
  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}
obstacles:
  - name: crate
    shape: box
    half_extents: [0.1, 0.1, 0.1]
    waypoints: [[0, 0.6, 0.4, 0.3], [2, 0.6, -0.4, 0.3]]
  - name: ball
    shape: sphere
    radius: 0.08
    swing: {pivot: [0.6, 0, 1.0], axis: [1, 0, 0], length: 0.6, amplitude: 0.4, period: 3}
camera: {position: [1.7, 0.3, 1.3], target: [0.45, 0, 0.2], noise_stddev: 0.002}
variation: {time_shift: 0.5, offset: 0.02}
)",
                                             "two.yaml");
  EXPECT_EQ(s.nominal.name, "two");
  EXPECT_EQ(s.nominal.duration, 6.0);
  ASSERT_EQ(s.nominal.obstacles.size(), 2u);
  EXPECT_NEAR(s.nominal.obstacles[0].centre_at(1.0)[1], 0.0, 1e-12);
  EXPECT_TRUE(s.nominal.obstacles[1].swings);
  EXPECT_EQ(s.nominal.camera.noise_stddev, 0.002);
  EXPECT_EQ(s.variation.time_shift, 0.5);
  EXPECT_EQ(s.nominal.statics.size(), 1u);
}

TEST(ArmScenario, YamlErrorsNameTheFileAndTheField) {
  const std::string base = "start: [0, 0, 0, -1.5, 0, 1.5, 0]\ngoal: [0.5, 0, 0, -1.5, 0, 1.5, 0]\n";
  struct Case {
    std::string yaml, field;
  };
  const Case cases[] = {
      {base + "speed: 3\n", "speed"},
      {"start: [0, 0]\ngoal: [0, 0, 0]\n", "goal"},
      {base + "duration: -1\n", "duration"},
      {base + "obstacles:\n  - {shape: cone}\n", "obstacles[0].shape"},
      {base + "obstacles:\n  - {shape: sphere, radius: x}\n", "obstacles[0].radius"},
      {base + "obstacles:\n  - {shape: box, half_extents: [0.1, 0.1]}\n", "obstacles[0].half_extents"},
      {base + "obstacles:\n  - {shape: box, half_extents: [0.1, 0.1, 0.1], waypoints: [[1, 0, 0, 0], [0, 1, "
              "0, 0]]}\n",
       "obstacles[0].waypoints[1]"},
      {base + "obstacles:\n  - {shape: box, half_extents: [0.1, 0.1, 0.1]}\n", "obstacles[0]"},
      {base + "camera: {fov_y: 4}\n", "fov_y"},
      {base + "variation: {speed_scale: 1.5}\n", "variation.speed_scale"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.yaml);
    EXPECT_NE(e.find("s.yaml"), std::string::npos) << c.yaml << " -> " << e;
    EXPECT_NE(e.find(c.field), std::string::npos) << c.yaml << " -> " << e;
  }
  EXPECT_NE(error_of("start: [0, 0\n").find("s.yaml"), std::string::npos);  // YAML syntax
  try {
    (void)load_scenario("no-such-scenario");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("box-crossing"), std::string::npos) << e.what();
  }
  try {
    (void)load_scenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos) << e.what();
  }
}

// The base of the mutants below (lines 1-17).
const std::string kScenario = R"(name: s
start: [0, 0, 0, -1.5, 0, 1.5, 0]
goal: [0.5, 0, 0, -1.5, 0, 1.5, 0]
duration: 5
static:
  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}
obstacles:
  - name: crate
    shape: box
    half_extents: [0.1, 0.1, 0.1]
    waypoints: [[0, 0.6, 0.4, 0.3], [2, 0.6, -0.4, 0.3]]
  - name: ball
    shape: sphere
    radius: 0.08
    swing: {pivot: [0.6, 0, 1.0], axis: [1, 0, 0], length: 0.6, amplitude: 0.4, period: 3}
camera: {position: [1.7, 0.3, 1.3], target: [0.45, 0, 0.2], width: 64, height: 48}
variation: {time_shift: 0.5, offset: 0.02}
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// A list or map where text or a number belongs (39 mutants of a fuzzing campaign gave "bad
// conversion", an internal error), values beyond the bounds (duration: 1e300 ran 0 control
// cycles and exited 0) and duplicate keys: each a replan::Error naming the file, the line,
// the field and the problem.
TEST(ArmScenario, MutantsNameTheFileLineFieldAndProblem) {
  const ScenarioSpec ok = parse_scenario_yaml(kScenario, "s.yaml");
  ASSERT_EQ(ok.nominal.obstacles.size(), 2u);
  EXPECT_EQ(ok.nominal.camera.width, 64);
  const std::string crate =
      "  - name: crate\n    shape: box\n    half_extents: [0.1, 0.1, 0.1]\n"
      "    waypoints: [[0, 0.6, 0.4, 0.3], [2, 0.6, -0.4, 0.3]]\n";
  const std::string way = "waypoints: [[0, 0.6, 0.4, 0.3], [2, 0.6, -0.4, 0.3]]";
  const std::string swing =
      "swing: {pivot: [0.6, 0, 1.0], axis: [1, 0, 0], length: 0.6, amplitude: 0.4, period: 3}";
  const std::string cam =
      "camera: {position: [1.7, 0.3, 1.3], target: [0.45, 0, 0.2], width: 64, height: 48}";
  struct Case {
    std::string yaml;
    int line;
    std::string field, problem;
  };
  const Case cases[] = {
      {replaced(kScenario, "name: s", "name: [1, 2]"), 1, "name", "expected a name (text), got a list"},
      {replaced(kScenario, "name: s", "name: {a: 1}"), 1, "name", "expected a name (text), got a map"},
      {replaced(kScenario, "start: [0, 0, 0, -1.5, 0, 1.5, 0]", "start: 5"), 2, "start",
       "expected a list of numbers, got '5'"},
      {replaced(kScenario, "start: [0,", "start: [[0],"), 2, "start[0]", "expected a number, got a list"},
      {replaced(kScenario, "start: [0, 0, 0, -1.5, 0, 1.5, 0]", "start: []"), 2, "start", "empty"},
      {replaced(kScenario, "duration: 5", "duration: 1e300"), 4, "duration",
       "must be positive and at most 3600 s, got '1e300'"},
      {replaced(kScenario, "duration: 5", "duration: 0"), 4, "duration", "must be positive"},
      {replaced(kScenario, "duration: 5", "duration: [1]"), 4, "duration", "expected a number, got a list"},
      {kScenario + "duration: 6\n", 18, "duration", "duplicate key (first given on line 4)"},
      {replaced(kScenario,
                "static:\n  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}",
                "static: {a: 1}"),
       5, "static", "expected a list of boxes, got a map"},
      {replaced(kScenario, "  - {name: table, centre: [0.7, 0, -0.03], half_extents: [0.42, 0.8, 0.03]}",
                "  - 5"),
       6, "static[0]", "expected a map, got '5'"},
      {replaced(kScenario, "centre: [0.7, 0, -0.03]", "centre: 5"), 6, "static[0].centre",
       "expected a list of 3 numbers, got '5'"},
      {replaced(kScenario, "half_extents: [0.42, 0.8, 0.03]", "half_extents: [0.42, 1000, 0.03]"), 6,
       "static[0].half_extents[1]", "must be positive and at most 100 m"},
      {replaced(kScenario, "{name: table,", "{name: table, shape: [box],"), 6, "static[0].shape",
       "expected box, got a list"},
      {replaced(kScenario, crate, "  - 5\n"), 8, "obstacles[0]", "expected a map, got '5'"},
      {replaced(kScenario, "shape: box", "shape: [box]"), 9, "obstacles[0].shape",
       "expected box, sphere or cylinder, got a list"},
      {replaced(kScenario, "shape: box", "shape: box\n    shape: sphere"), 10, "obstacles[0].shape",
       "duplicate key (first given on line 9)"},
      {replaced(kScenario, "half_extents: [0.1, 0.1, 0.1]", "half_extents: {x: 1}"), 10,
       "obstacles[0].half_extents", "got a map"},
      {replaced(kScenario, way, "waypoints: 5"), 11, "obstacles[0].waypoints",
       "expected a list of [t, x, y, z], got '5'"},
      {replaced(kScenario, way, "waypoints: [5]"), 11, "obstacles[0].waypoints[0]",
       "expected [t, x, y, z], got '5'"},
      {replaced(kScenario, way, "waypoints: [[0, 1e300, 0.4, 0.3]]"), 11, "obstacles[0].waypoints[0][1]",
       "must be at most 100 m in magnitude"},
      {replaced(kScenario, way, "waypoints: [[1e300, 0.6, 0.4, 0.3]]"), 11, "obstacles[0].waypoints[0][0]",
       "must be at most 3600 s in magnitude"},
      {replaced(kScenario, way, "waypoints: [[0, 0.6, 0.4, 0.3], [0.001, 50, 0.4, 0.3]]"), 11,
       "obstacles[0].waypoints[1]", "at most 100 m/s"},
      {replaced(kScenario, "radius: 0.08", "radius: [1]"), 14, "obstacles[1].radius",
       "expected a number, got a list"},
      {replaced(kScenario, swing, "swing: 5"), 15, "obstacles[1].swing", "expected a map, got '5'"},
      {replaced(kScenario, "period: 3}", "period: 1e-9}"), 15, "obstacles[1].swing.period",
       "must be in [0.001, 3600] s"},
      {replaced(kScenario, "amplitude: 0.4", "amplitude: 1e300"), 15, "obstacles[1].swing.amplitude",
       "in magnitude"},
      {replaced(kScenario, "amplitude: 0.4, period: 3}", "amplitude: 6, period: 0.001}"), 15,
       "obstacles[1].swing", "at most 100 m/s"},
      {replaced(kScenario, "axis: [1, 0, 0]", "axis: [0, 0, 0]"), 15, "obstacles[1].swing.axis",
       "must not be zero"},
      {replaced(kScenario, cam, "camera: 5"), 16, "camera", "expected a map, got '5'"},
      {replaced(kScenario, "width: 64", "width: 1e300"), 16, "camera.width", "must be in [1, 8192]"},
      {replaced(kScenario, "width: 64", "width: 2.5"), 16, "camera.width", "must be a whole number"},
      {replaced(kScenario, "target: [0.45, 0, 0.2]", "target: [1.7, 0.3, 1.3]"), 16, "camera.target",
       "must differ from its position"},
      {replaced(kScenario, "{time_shift: 0.5, offset: 0.02}", "[1]"), 17, "variation",
       "expected a map, got a list"},
      {replaced(kScenario, "time_shift: 0.5", "time_shift: 1e300"), 17, "variation.time_shift",
       "must be non-negative and at most 3600 s"},
      {replaced(kScenario, "{time_shift: 0.5, offset: 0.02}", "{[a]: 0.5}"), 17, "variation",
       "a key is a list, not text"},
      {replaced(kScenario, "duration: 5", "speed: 3"), 4, "speed", "unknown field"},
  };
  for (const Case& c : cases) {
    try {
      (void)parse_scenario_yaml(c.yaml, "s.yaml");
      ADD_FAILURE() << "no error: " << c.yaml;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("scenario 's.yaml': line " + std::to_string(c.line) + ": field '" + c.field + "': "),
                std::string::npos)
          << m;
      EXPECT_NE(m.find(c.problem), std::string::npos) << m;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a replan::Error: " << e.what() << "\n" << c.yaml;
    }
  }
}

// The audit against the reference: a ball swept through a resting arm is a contact exactly
// while the reference clearance is negative, and the reported clearance matches the reference.
TEST(ArmAudit, AgreesWithTheReferenceRobot) {
  const RobotModel m = builtin_fr3();
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  ArmScenario s;
  s.start = s.goal = {0.0, 0.2, 0.0, -1.8, 0.0, 2.0, 0.785};
  MovingObstacle ball;
  ball.name = "ball";
  ball.shape = ObstacleShape::sphere;
  ball.radius = 0.05;
  // Along y through the hand.
  std::vector<Vec3> centres(m.spheres.size());
  m.sphere_centres(s.start.data(), centres.data());
  const Vec3 hand = centres.back();
  ball.waypoints.times = {0.0, 2.0};
  ball.waypoints.centres = {hand + Vec3{{0.0, -0.8, 0.0}}, hand + Vec3{{0.0, 0.8, 0.0}}};
  s.obstacles.push_back(ball);
  const std::vector<TimedConfig> knots = {{0.0, s.start}, {2.0, s.start}};
  const MotionAudit a = audit_motion(m, s, knots, 0.001);
  double ref_min = 1e300, first_contact = -1.0;
  int contacts = 0;
  bool inside = false;
  for (double t = 0.0; t <= 2.0; t += 0.0005) {
    const double c = ref.clearance(by_name(m, s.start), s.scene_at(t), false);
    ref_min = std::min(ref_min, c);
    if (c <= 0.0 && !inside) ++contacts, first_contact = first_contact < 0 ? t : first_contact;
    inside = c <= 0.0;
  }
  ASSERT_LT(ref_min, 0.0) << "the ball must pass through the arm for this test";
  EXPECT_EQ(a.collisions, contacts);
  EXPECT_NEAR(a.first_collision_time, first_contact, 0.002);
  EXPECT_NEAR(a.min_clearance, ref_min, 0.002);
  EXPECT_NE(a.first_collision.find("ball"), std::string::npos);

  // Well away in x the ball misses; the audit's clearance is the reference's.
  s.obstacles[0].waypoints.centres = {hand + Vec3{{0.5, -0.8, 0.0}}, hand + Vec3{{0.5, 0.8, 0.0}}};
  const MotionAudit b = audit_motion(m, s, knots, 0.001);
  ref_min = 1e300;
  for (double t = 0.0; t <= 2.0; t += 0.0005)
    ref_min = std::min(ref_min, ref.clearance(by_name(m, s.start), s.scene_at(t), false));
  ASSERT_GT(ref_min, 0.0);
  EXPECT_EQ(b.collisions, 0);
  EXPECT_NEAR(b.min_clearance, ref_min, 0.002);
}

// The audit samples finely enough to see a fast arm graze a small static obstacle that coarse
// knots skip over.
TEST(ArmAudit, SeesContactsBetweenKnots) {
  const RobotModel m = builtin_fr3();
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  ArmScenario s;
  const std::vector<double> a = {0.9, 0.35, 0.0, -1.9, 0.0, 2.25, 0.785},
                            b = {-0.9, 0.35, 0.0, -1.9, 0.0, 2.25, 0.785};
  s.start = a;
  s.goal = b;
  // A small box where the hand passes at the middle of the sweep.
  std::vector<double> mid = a;
  mid[0] = 0.0;
  std::vector<Vec3> c(m.spheres.size());
  m.sphere_centres(mid.data(), c.data());
  MovingObstacle box;
  box.name = "post";
  box.half_extents = Vec3{{0.01, 0.01, 0.01}};
  box.waypoints.times = {0.0};
  box.waypoints.centres = {c.back()};
  s.obstacles.push_back(box);
  ASSERT_LT(ref.clearance(by_name(m, mid), s.scene_at(0.0), false), 0.0);
  ASSERT_GT(ref.clearance(by_name(m, a), s.scene_at(0.0), false), 0.0);
  ASSERT_GT(ref.clearance(by_name(m, b), s.scene_at(0.0), false), 0.0);
  const MotionAudit r = audit_motion(m, s, {{0.0, a}, {0.7, b}}, 0.001);
  int contacts = 0;
  bool inside = false;
  for (int k = 0; k <= 20000; ++k) {
    std::vector<double> q = a;
    q[0] = a[0] + (b[0] - a[0]) * k / 20000.0;
    const bool now = ref.clearance(by_name(m, q), s.scene_at(0.0), false) <= 0.0;
    contacts += now && !inside;
    inside = now;
  }
  EXPECT_GE(contacts, 1);
  EXPECT_EQ(r.collisions, contacts);
  EXPECT_LT(r.min_clearance, 0.0);
}

}  // namespace
