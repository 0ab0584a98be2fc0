// MotionBenchMaker requests against a robot and one of its groups: the group's joints are
// required, the robot's other movable joints are held at their start values, fixed and unknown
// joints are ignored with one warning, values are clamped into the limits (with a warning
// beyond the tolerance). With REPLAN_VAMP_RESOURCES set, every request of the first family of
// the UR5, Fetch and Baxter problems parses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "error_of.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/robot_model.hpp"
#include "two_arm_robot.hpp"
#include "vamp_resources.hpp"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

using test::error_of;

// Every joint of the robot in the start state, as MotionBenchMaker writes it, and the left arm's goal.
std::string request(const std::string& left_2_goal = "0.5", const std::string& extra_goal = "") {
  return R"(group_name: left_arm
start_state:
  joint_state:
    name: [torso_fixed, left_1, left_2, right_1, right_2, head_pan, wheel_joint, camera_fixed]
    position: [0, 0.1, 0.2, 0.3, 0.04, 0.5, 7, 0]
goal_constraints:
  - joint_constraints:
      - {joint_name: left_1, position: 1.0}
      - {joint_name: left_2, position: )" +
         left_2_goal + "}\n" + extra_goal;
}

TEST(MbmRequest, GroupJointsPlannedOtherJointsHeld) {
  const RobotDescription d = test::two_arms();
  const MotionRequest r = parse_motion_request(request(), "r.yaml", d, "left_arm");
  EXPECT_EQ(r.group, "left_arm");
  EXPECT_EQ(r.start, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(r.goal, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(r.held, (std::map<std::string, double>{{"right_1", 0.3}, {"right_2", 0.04}, {"head_pan", 0.5}}));
  // One warning for the fixed and the unknown joints.
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0],
              AllOf(HasSubstr("request 'r.yaml'"), HasSubstr("fixed: torso_fixed, camera_fixed"),
                    HasSubstr("not in the robot: wheel_joint")));
  // The model for this problem holds them there; the same request read against it agrees.
  const RobotModel m = make_robot_model(d, "left_arm", r.held);
  ASSERT_EQ(m.held.size(), 3u);
  EXPECT_EQ(m.held[2].value, 0.5);
  const MotionRequest again = parse_motion_request(request(), "r.yaml", m);
  EXPECT_EQ(again.start, r.start);
  EXPECT_EQ(again.goal, r.goal);
  EXPECT_EQ(again.held, r.held);
  EXPECT_EQ(again.warnings, r.warnings);
  // Every movable joint ("" group): all five are planned, none held.
  const MotionRequest all = parse_motion_request(
      request("0.5",
              "      - {joint_name: right_1, position: 0}\n      - {joint_name: right_2, position: 0}\n"
              "      - {joint_name: head_pan, position: 0.3}\n"),
      "r.yaml", d, "");
  EXPECT_EQ(all.start, (std::vector<double>{0.1, 0.2, 0.3, 0.04, 0.5}));
  EXPECT_TRUE(all.held.empty());
  // A group joint missing from the goal is an error; a held joint is not needed there.
  EXPECT_THAT(error_of([&] { parse_motion_request(request(), "r.yaml", d, "both_arms"); }),
              AllOf(HasSubstr("field 'goal_constraints[0].joint_constraints'"),
                    HasSubstr("missing joint 'right_1'")));
  EXPECT_THAT(error_of([&] { parse_motion_request(request(), "r.yaml", d, "legs"); }),
              HasSubstr("no group 'legs'"));
}

TEST(MbmRequest, ValuesAreClampedIntoTheLimits) {
  const RobotDescription d = test::two_arms();
  // Within the tolerance: clamped without a word.
  const MotionRequest near = parse_motion_request(request("2.000001"), "r.yaml", d, "left_arm");
  EXPECT_EQ(near.goal[1], 2.0);
  EXPECT_EQ(near.warnings.size(), 1u);  // only the ignored joints
  // Beyond it: clamped, with a warning naming the file, the field, the joint, the value and the limits.
  const MotionRequest far = parse_motion_request(request("2.1"), "r.yaml", d, "left_arm");
  EXPECT_EQ(far.goal[1], 2.0);
  ASSERT_EQ(far.warnings.size(), 2u);
  EXPECT_THAT(
      far.warnings[1],
      AllOf(HasSubstr("request 'r.yaml': line 9: field 'goal_constraints[0].joint_constraints[1].position'"),
            HasSubstr("joint 'left_2': 2.1 is outside its limits [-2, 2]"), HasSubstr("clamped to 2")));
  // A wider tolerance accepts it silently; the tolerance is a parameter.
  EXPECT_EQ(parse_motion_request(request("2.1"), "r.yaml", d, "left_arm", 0.2).warnings.size(), 1u);
  EXPECT_EQ(parse_motion_request(request("2.000001"), "r.yaml", d, "left_arm", 0.0).warnings.size(), 2u);
  // Held values are clamped too; continuous joints wrap.
  std::string held_out = request();
  held_out.replace(held_out.find("0.5, 7, 0]"), 10, "1.2, 7, 0]");
  held_out.replace(held_out.find("0.3, 0.04"), 9, "6.5, 0.04");
  const MotionRequest h = parse_motion_request(held_out, "r.yaml", d, "left_arm");
  EXPECT_EQ(h.held.at("head_pan"), 1.0);
  EXPECT_NEAR(h.held.at("right_1"), 6.5 - 2 * M_PI, 1e-12);
  ASSERT_EQ(h.warnings.size(), 2u);
  EXPECT_THAT(h.warnings[1], AllOf(HasSubstr("field 'start_state.joint_state.position[5]'"),
                                   HasSubstr("joint 'head_pan': 1.2 is outside its limits [0.2, 1]")));
  // Not a number or not finite: an error.
  EXPECT_THAT(
      error_of([&] { parse_motion_request(request(".nan"), "r.yaml", d, "left_arm"); }),
      AllOf(HasSubstr("goal_constraints[0].joint_constraints[1].position"), HasSubstr("must be finite")));
  EXPECT_THAT(error_of([&] { parse_motion_request(request("-.inf"), "r.yaml", d, "left_arm"); }),
              HasSubstr("must be finite"));
  EXPECT_THAT(error_of([&] { parse_motion_request(request(), "r.yaml", d, "left_arm", -1.0); }),
              HasSubstr("tolerance"));
}

TEST(MbmRequest, AMisspeltGroupJointNamesTheUnknownName) {
  const RobotDescription d = test::two_arms();
  std::string yaml = request();
  yaml.replace(yaml.find("{joint_name: left_1,"), 20, "{joint_name: left_one,");
  EXPECT_THAT(
      error_of([&] { parse_motion_request(yaml, "r.yaml", d, "left_arm"); }),
      AllOf(HasSubstr("line 8: field 'goal_constraints[0].joint_constraints': unknown joint 'left_one'"),
            HasSubstr("missing joint 'left_1'")));
  // Given twice is still an error.
  EXPECT_THAT(error_of([&] {
                parse_motion_request(request("0.5", "      - {joint_name: left_1, position: 0}\n"), "r.yaml",
                                     d, "left_arm");
              }),
              HasSubstr("joint 'left_1' given twice"));
}

// ---- the real robots' problems ----

void check_family(const char* robot, const char* group, int dof, const char* family) {
  const std::string dir = std::string(robot) + "/";
  REPLAN_REQUIRE_VAMP(urdf, dir + robot + "_spherized.urdf");
  const std::string srdf = test::vamp_file(dir + robot + ".srdf");
  const std::string problems = test::vamp_file(dir + "problems/" + family);
  ASSERT_FALSE(srdf.empty());
  ASSERT_FALSE(problems.empty()) << family;
  const RobotDescription d = load_robot_description(urdf, srdf);
  const std::vector<MbmProblemFiles> files = list_mbm_problems(problems);
  ASSERT_FALSE(files.empty());
  std::size_t warnings = 0, clamped = 0, requests = 0;
  std::string first_warning;
  for (const MbmProblemFiles& f : files) {
    const MotionRequest r = load_motion_request(f.request_file, d, group);
    ASSERT_EQ(r.start.size(), static_cast<std::size_t>(dof)) << f.request_file;
    ASSERT_EQ(r.goal.size(), static_cast<std::size_t>(dof)) << f.request_file;
    EXPECT_EQ(r.group, group) << f.request_file;
    const RobotModel m = make_robot_model(d, group, r.held);
    EXPECT_EQ(m.dof(), dof);
    const MotionRequest again = parse_motion_request(read_file(f.request_file), f.request_file, m);
    EXPECT_EQ(again.goal, r.goal);
    warnings += r.warnings.size();
    for (const std::string& w : r.warnings) clamped += w.find("clamped") != std::string::npos;
    if (first_warning.empty() && !r.warnings.empty()) first_warning = r.warnings[0];
    ++requests;
  }
  std::printf(
      "%s %s (%d joints): %zu requests of %s parse; %zu warnings, %zu of them clamped values\n  e.g. %s\n",
      robot, group, dof, requests, family, warnings, clamped, first_warning.c_str());
}

TEST(MbmRequest, Ur5Problems) { check_family("ur5", "manipulator", 6, "bookshelf_small_ur5"); }
TEST(MbmRequest, FetchProblems) { check_family("fetch", "arm_with_torso", 8, "bookshelf_small_fetch"); }
TEST(MbmRequest, BaxterProblems) {
  check_family("baxter", "both_arms", 14, "bookshelf_tall_both_arms_easy_baxter");
}

}  // namespace
}  // namespace replan
