// Planning on the arm: every arm planner's paths re-checked by an independent fine-resolution
// double-precision checker (tests/support/arm_reference.hpp), determinism by seed, and the
// MotionBenchMaker request loader's errors.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "arm_reference.hpp"
#include "replan/arm/arm_planners.hpp"
#include "replan/benchmarks/mbm.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/error.hpp"
#include "replan/spaces/informed_sampler.hpp"

namespace replan {
namespace {

using test::ReferenceRobot;

std::map<std::string, double> joint_map(const RobotModel& model, const Vec<7>& q) {
  std::map<std::string, double> m;
  for (int j = 0; j < 7; ++j) m[model.joints[static_cast<std::size_t>(j)].name] = q[j];
  return m;
}

// The independent check: every waypoint within the joint limits, and every edge sampled at
// `points_per_unit` per unit of joint-space distance in double precision against the
// reference FK and brute-force collision. Near contact (clearance under 2 mm) the samples
// around it are taken 8x more densely again. Returns "" or what failed.
std::string reference_check(const ReferenceRobot& ref, const RobotModel& model, const Scene& scene,
                            const Path<7>& path, double points_per_unit) {
  for (std::size_t i = 0; i < path.size(); ++i)
    for (int j = 0; j < 7; ++j) {
      const RobotJoint& jt = model.joints[static_cast<std::size_t>(j)];
      if (path[i][j] < jt.lower || path[i][j] > jt.upper)
        return "waypoint " + std::to_string(i) + " outside the limits of " + jt.name;
    }
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil(distance(path[i - 1], path[i]) * points_per_unit)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const double c = ref.clearance(joint_map(model, lerp(path[i - 1], path[i], t)), scene, true);
      if (c <= 0) return "edge " + std::to_string(i) + " collides at t = " + std::to_string(t);
      if (c < 2e-3) {
        for (int m = -7; m <= 7; ++m) {
          const double u = std::clamp(t + m / (8.0 * n), 0.0, 1.0);
          const double cu = ref.clearance(joint_map(model, lerp(path[i - 1], path[i], u)), scene, true);
          if (cu <= 0)
            return "edge " + std::to_string(i) + " collides near contact at t = " + std::to_string(u);
        }
      }
    }
  }
  return "";
}

Vec<7> vec7(std::initializer_list<double> v) {
  Vec<7> q{};
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

// FR3 with a small built-in scene: a table, a post and a ball in front of the robot; the arm
// swings from one side of the post to the other.
struct Fr3Fixture {
  RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  Scene scene = test::table_post_ball_scene();
  Vec<7> start = vec7({-1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
  Vec<7> goal = vec7({1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
};

const char* const kArmPlanners[] = {"rrt-connect", "rrt-connect-smoothed", "rrt-star", "eit-star", "aorrtc"};

// Iteration caps (with a generous deadline) keep the tests' work fixed, whatever the machine
// or sanitizer: the anytime planners stop there with their best path.
ParamValues capped(const std::string& name) {
  if (name == "rrt-star") return {{"max_iterations", 3000}};
  if (name == "eit-star") return {{"max_iterations", 3000}};
  if (name == "aorrtc") return {{"max_iterations", 1000}};
  return {{"max_iterations", 100000}};
}

TEST(ArmPlanning, Fr3EveryPlannerPlansPathsTheReferenceAccepts) {
  const Fr3Fixture f;
  const ArmCheckerParams cp = arm_planning_checker_params();
  const ArmChecker<7> checker(f.model, f.scene, cp);
  const Problem<7> problem =
      arm_problem(checker, {f.start.x.begin(), f.start.x.end()}, {f.goal.x.begin(), f.goal.x.end()});
  ASSERT_TRUE(checker.state_valid(f.start));
  ASSERT_TRUE(checker.state_valid(f.goal));
  ASSERT_FALSE(checker.motion_valid(f.start, f.goal)) << "the post must block the straight swing";
  const ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  for (const char* name : kArmPlanners) {
    auto planner = make_arm_planner<7>(name, capped(name));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Rng rng(seed);
      const PlanResult<7> r = planner->solve(problem, checker, Deadline::in(30), rng);
      ASSERT_TRUE(r.solved()) << name << " seed " << seed;
      EXPECT_EQ(r.path.front(), f.start);
      EXPECT_EQ(r.path.back(), f.goal);
      EXPECT_GT(r.cost, distance(f.start, f.goal)) << name;
      EXPECT_EQ(reference_check(ref, f.model, f.scene, r.path, 8 * cp.resolution), "")
          << name << " seed " << seed;
    }
  }
}

TEST(ArmPlanning, SameSeedSamePath) {
  const Fr3Fixture f;
  const ArmChecker<7> checker(f.model, f.scene, arm_planning_checker_params());
  const Problem<7> problem =
      arm_problem(checker, {f.start.x.begin(), f.start.x.end()}, {f.goal.x.begin(), f.goal.x.end()});
  for (const char* name : kArmPlanners) {
    auto planner = make_arm_planner<7>(name, capped(name));
    Path<7> first;
    for (int rep = 0; rep < 2; ++rep) {
      Rng rng(42);
      const PlanResult<7> r = planner->solve(problem, checker, Deadline::never(), rng);
      ASSERT_TRUE(r.solved()) << name;
      if (rep == 0)
        first = r.path;
      else
        EXPECT_EQ(r.path, first) << name << ": same seed, different path";
    }
    Rng other(43);
    const PlanResult<7> r = planner->solve(problem, checker, Deadline::never(), other);
    ASSERT_TRUE(r.solved()) << name;
    EXPECT_NE(r.path, first) << name << ": another seed should give another path";
  }
}

TEST(ArmPlanning, PaddingShrinksTheFreeSpace) {
  const Fr3Fixture f;
  ArmCheckerParams padded = arm_planning_checker_params();
  const ArmChecker<7> plain(f.model, f.scene, padded);
  padded.padding = 0.05;
  const ArmChecker<7> fat(f.model, f.scene, padded);
  // A configuration 1-4 cm from the obstacles is free, and in collision with 5 cm padding
  // (padding is for obstacles only: self collision is unchanged).
  const ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  Rng rng(7);
  int found = 0;
  for (int i = 0; i < 20000 && found < 5; ++i) {
    Vec<7> q;
    for (int j = 0; j < 7; ++j) q[j] = rng.uniform(f.model.joints[j].lower, f.model.joints[j].upper);
    const double c = ref.clearance(joint_map(f.model, q), f.scene, false);
    if (c > 0.01 && c < 0.04 && ref.clearance(joint_map(f.model, q), f.scene, true) > 0.005) {
      EXPECT_TRUE(plain.state_valid(q));
      EXPECT_FALSE(fat.state_valid(q));
      ++found;
    }
  }
  EXPECT_GT(found, 0);
  EXPECT_THROW(ArmChecker<7>(f.model, f.scene, {.resolution = 32, .self_collision = true, .padding = -1}),
               Error);
}

// MotionBenchMaker: the first problem of every family, re-checked. RRT* is left out: in 7-D
// its single tree rarely reaches the MBM goals (grasps deep in shelves) in a short run.
TEST(ArmPlanning, MbmProblemsEveryPlannerValidUnderTheReference) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  REPLAN_REQUIRE_SHARED(srdf, "robots/panda/panda.srdf");
  REPLAN_REQUIRE_SHARED(mbm, "mbm/panda");
  const RobotModel model = load_robot(urdf, srdf);
  const ReferenceRobot ref(urdf, srdf);
  const ArmCheckerParams cp = arm_planning_checker_params();
  std::vector<MbmProblemFiles> files = list_mbm_problems(mbm);
  std::map<std::string, int> per_family;
  std::erase_if(files, [&](const MbmProblemFiles& p) { return ++per_family[p.family] > 1; });
  ASSERT_EQ(files.size(), 7u);
  std::size_t planner_index = 0;
  for (const MbmProblemFiles& p : files) {
    const MotionRequest req = load_motion_request(p.request_file, model);
    const Scene scene = load_moveit_scene(p.scene_file);
    const ArmChecker<7> checker(model, scene, cp);
    const Problem<7> problem = arm_problem(checker, req.start, req.goal);
    // Two planners per problem, cycling, so every planner meets several families.
    for (int k = 0; k < 2; ++k) {
      const char* const names[] = {"rrt-connect", "rrt-connect-smoothed", "eit-star", "aorrtc"};
      const char* name = names[planner_index++ % std::size(names)];
      auto planner = make_arm_planner<7>(name, capped(name));
      Rng rng(derive_seed(1, planner_index));
      const PlanResult<7> r = planner->solve(problem, checker, Deadline::in(30), rng);
      ASSERT_TRUE(r.solved()) << name << " on " << p.family << "/" << p.id;
      EXPECT_EQ(reference_check(ref, model, scene, r.path, 8 * cp.resolution), "")
          << name << " on " << p.family << "/" << p.id;
    }
  }
}

// ---- request files ----

const char* const kRequest = R"(
start_state:
  joint_state:
    name: [fr3_joint1, fr3_joint2, fr3_joint3, fr3_joint4, fr3_joint5, fr3_joint6, fr3_joint7, fr3_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04]
goal_constraints:
  - joint_constraints:
      - {joint_name: fr3_joint1, position: 1.0}
      - {joint_name: fr3_joint2, position: 0.1}
      - {joint_name: fr3_joint3, position: 0.2}
      - {joint_name: fr3_joint4, position: -1.5}
      - {joint_name: fr3_joint5, position: 0.3}
      - {joint_name: fr3_joint6, position: 1.6}
      - {joint_name: fr3_joint7, position: 0.4}
)";

TEST(MotionRequest, ReadsStartAndGoalInModelOrderIgnoringFingers) {
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const MotionRequest r = parse_motion_request(kRequest, "r.yaml", model);
  EXPECT_EQ(r.start, (std::vector<double>{0, -0.785, 0, -2.356, 0, 1.571, 0.785}));
  EXPECT_EQ(r.goal, (std::vector<double>{1.0, 0.1, 0.2, -1.5, 0.3, 1.6, 0.4}));
}

void expect_request_error(const std::string& yaml, const std::string& fragment) {
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  try {
    parse_motion_request(yaml, "bad.yaml", model);
    ADD_FAILURE() << "no error; expected one containing: " << fragment;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("request 'bad.yaml'"), std::string::npos) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(MotionRequest, BadFilesNameTheFieldAndTheProblem) {
  expect_request_error("start_state: [unclosed", "not valid YAML");
  expect_request_error(replaced(kRequest, "{joint_name: fr3_joint3, position: 0.2}",
                                "{joint_name: fr3_joint3, position: abc}"),
                       "field 'goal_constraints[0].joint_constraints[2].position': 'abc' is not a number");
  expect_request_error(replaced(kRequest, "      - {joint_name: fr3_joint7, position: 0.4}\n", ""),
                       "field 'goal_constraints[0].joint_constraints': missing joint 'fr3_joint7'");
  expect_request_error(replaced(kRequest, "0.785, 0.04]", "0.785]"),
                       "field 'start_state.joint_state.position': expected 8 values (one per name), got 7");
  expect_request_error(replaced(kRequest, "{joint_name: fr3_joint1,", "{joint_name: elbow,"),
                       "field 'goal_constraints[0].joint_constraints': unknown joint 'elbow'");
  expect_request_error(replaced(kRequest, "goal_constraints:", "goals:"),
                       "field 'goal_constraints': missing");
  expect_request_error(replaced(kRequest, "{joint_name: fr3_joint2, position: 0.1}",
                                "{joint_name: fr3_joint1, position: 0.1}"),
                       "joint 'fr3_joint1' given twice");
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  EXPECT_THROW(load_motion_request("/nonexistent/request.yaml", model), Error);
}

// Wrong node types where the request has a map, a list or a number (26 mutants of a fuzzing
// campaign gave "internal error" or a message without the field), out-of-range values and
// duplicate keys: each a replan::Error naming the file, the line, the field and the problem.
TEST(MotionRequest, MutantsNameTheFileLineFieldAndProblem) {
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const std::string base = kRequest;  // line 1 is empty; start_state is on line 2
  const std::string c1 = "{joint_name: fr3_joint1, position: 1.0}";
  struct Case {
    std::string yaml;
    int line;
    std::string field, problem;
  };
  const Case cases[] = {
      {replaced(base, "start_state:\n  joint_state:\n", "start_state: 5\nstart_state_old:\n  joint_state:\n"),
       2, "start_state", "expected a map with 'joint_state', got '5'"},
      {replaced(base, "start_state:", "begin_state:"), 2, "start_state", "missing"},
      {replaced(base, "  joint_state:\n", "  joint_state: [1]\n  joint_state_old:\n"), 3,
       "start_state.joint_state", "expected a map with 'name' and 'position', got a list"},
      {replaced(base, "fr3_joint7, fr3_finger_joint1]", "fr3_joint7, fr3_finger_joint1]]"), 4,
       "start_state.joint_state.name", "not valid YAML"},
      {replaced(base,
                "name: [fr3_joint1, fr3_joint2, fr3_joint3, fr3_joint4, fr3_joint5, fr3_joint6, fr3_joint7, "
                "fr3_finger_joint1]",
                "name: fr3_joint1"),
       4, "start_state.joint_state.name", "expected a list of joint names, got 'fr3_joint1'"},
      {replaced(base, "[fr3_joint1,", "[[fr3_joint1],"), 4, "start_state.joint_state.name[0]",
       "expected a joint name, got a list"},
      {replaced(base, "position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04]", "position: {a: 1}"), 5,
       "start_state.joint_state.position", "expected a list of numbers, got a map"},
      {replaced(base, "0.785, 0.04]", "0.785, 1e300]"), 5, "start_state.joint_state.position[7]",
       "must be at most 1000 in magnitude, got '1e300'"},
      {replaced(base, "0.785, 0.04]", "0.785, .inf]"), 5, "start_state.joint_state.position[7]",
       "must be finite"},
      {replaced(base, "goal_constraints:\n", "goal_constraints: 5\ngoal_constraints_old:\n"), 6,
       "goal_constraints", "expected a list with one joint-space goal, got '5'"},
      {replaced(base, "goal_constraints:\n", "goal_constraints: [5]\ngoal_constraints_old:\n"), 6,
       "goal_constraints[0]", "expected a map with 'joint_constraints', got '5'"},
      {replaced(base, "goal_constraints:\n", "goal_constraints: []\ngoal_constraints_old:\n"), 6,
       "goal_constraints", "expected one goal, got 0"},
      {replaced(base, "  - joint_constraints:\n",
                "  - joint_constraints: {a: 1}\n    joint_constraints_old:\n"),
       7, "goal_constraints[0].joint_constraints", "expected a list of {joint_name, position}, got a map"},
      {replaced(base, c1, "5"), 8, "goal_constraints[0].joint_constraints[0]",
       "expected a map with 'joint_name' and 'position', got '5'"},
      {replaced(base, c1, "{joint_name: [fr3_joint1], position: 1.0}"), 8,
       "goal_constraints[0].joint_constraints[0].joint_name", "expected a joint name, got a list"},
      {replaced(base, c1, "{joint_name: fr3_joint1, position: ~}"), 8,
       "goal_constraints[0].joint_constraints[0].position", "expected a number, got null"},
      {replaced(base, c1, "{joint_name: fr3_joint1, position: [1]}"), 8,
       "goal_constraints[0].joint_constraints[0].position", "expected a number, got a list"},
      {replaced(base, c1, "{joint_name: fr3_joint1}"), 8, "goal_constraints[0].joint_constraints[0].position",
       "missing (expected a number)"},
      {replaced(base, c1, "{joint_name: \"a\\x01b\", position: 1.0}"), 8,
       "goal_constraints[0].joint_constraints", "unknown joint 'a\\x01b'"},
      {replaced(base, c1, "{joint_name: fr3_joint1, position: 1.0, position: 2.0}"), 8,
       "goal_constraints[0].joint_constraints[0].position", "duplicate key (first given on line 8)"},
      {base + "start_state: {}\n", 15, "start_state", "duplicate key (first given on line 2)"},
      {"", 1, "(top level)", "expected a map, got null"},
      {"- 1\n", 1, "(top level)", "expected a map, got a list"},
  };
  for (const Case& c : cases) {
    try {
      (void)parse_motion_request(c.yaml, "bad.yaml", model);
      ADD_FAILURE() << "no error: " << c.yaml;
    } catch (const Error& e) {
      const std::string m = e.what();
      if (c.problem == "not valid YAML") {
        EXPECT_NE(m.find("request 'bad.yaml': line " + std::to_string(c.line) + ": not valid YAML"),
                  std::string::npos)
            << m;
        continue;
      }
      EXPECT_NE(m.find("request 'bad.yaml': line " + std::to_string(c.line) + ": field '" + c.field + "': "),
                std::string::npos)
          << m;
      EXPECT_NE(m.find(c.problem), std::string::npos) << m;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a replan::Error: " << e.what() << "\n" << c.yaml;
    }
  }
}

TEST(MotionRequest, ListsFamiliesAndNeedsEachScene) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("replan_mbm_" + std::to_string(::getpid()));
  fs::create_directories(dir / "fam_a");
  fs::create_directories(dir / "fam_b");
  for (const char* f : {"fam_a/request0002.yaml", "fam_a/scene0002.yaml", "fam_a/request0001.yaml",
                        "fam_a/scene0001.yaml", "fam_b/request0001.yaml", "fam_b/scene0001.yaml"})
    std::ofstream(dir / f) << "{}\n";
  const auto files = list_mbm_problems(dir.string());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].family, "fam_a");
  EXPECT_EQ(files[0].id, "0001");
  EXPECT_EQ(files[1].id, "0002");
  EXPECT_EQ(files[2].family, "fam_b");
  EXPECT_EQ(list_mbm_problems((dir / "fam_b").string()).at(0).family, "fam_b");
  fs::remove(dir / "fam_b/scene0001.yaml");
  try {
    list_mbm_problems(dir.string());
    ADD_FAILURE() << "a request without its scene must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no scene 'scene0001.yaml'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace replan

namespace replan {
namespace {

// Informed sampling within joint limits: where the spheroid reaches far past the limits the
// sampler draws from its bounding box clipped to them. Samples stay in both sets and match
// plain rejection from the bounds in distribution (means and spreads per axis).
TEST(ArmPlanning, InformedSamplingRespectsJointLimits) {
  Box<7> bounds;
  for (int i = 0; i < 7; ++i) {
    bounds.lo[i] = -2.9;
    bounds.hi[i] = 2.9;
  }
  bounds.lo[3] = -3.0;  // a joint-4-like narrow, one-sided range
  bounds.hi[3] = -0.1;
  const EuclideanSpace<7> space(bounds);
  const Vec<7> start = vec7({-2.5, 0.0, 0.0, -0.2, 0.0, 2.5, 0.0});
  const Vec<7> goal = vec7({2.5, 0.5, 0.0, -0.3, 0.0, 2.5, 0.0});
  const InformedSampler<7> sampler(space, start, goal);
  const double cost = distance(start, goal) * 1.3;
  Rng rng(5), ref_rng(6);
  constexpr int kN = 20000;
  double mean[7] = {}, sq[7] = {}, ref_mean[7] = {}, ref_sq[7] = {};
  for (int k = 0; k < kN; ++k) {
    const Vec<7> x = sampler.sample(rng, cost);
    ASSERT_TRUE(space.contains(x));
    ASSERT_TRUE(sampler.can_improve(x, cost));
    Vec<7> y;
    do y = space.sample_uniform(ref_rng);
    while (!sampler.can_improve(y, cost));
    for (int i = 0; i < 7; ++i) {
      mean[i] += x[i] / kN;
      sq[i] += x[i] * x[i] / kN;
      ref_mean[i] += y[i] / kN;
      ref_sq[i] += y[i] * y[i] / kN;
    }
  }
  for (int i = 0; i < 7; ++i) {
    const double sd = std::sqrt(ref_sq[i] - ref_mean[i] * ref_mean[i]);
    EXPECT_NEAR(mean[i], ref_mean[i], 5 * sd / std::sqrt(kN) + 1e-9) << "axis " << i;
    EXPECT_NEAR(std::sqrt(sq[i] - mean[i] * mean[i]), sd, 0.05 * sd + 1e-9) << "axis " << i;
  }
}

}  // namespace
}  // namespace replan
