// Robot descriptions and models of groups: trees of movable joints, SRDF groups (chains,
// joints, links, nested groups), held joints, warnings (skipped SRDF entries, link pairs that
// always collide), explain_invalid_state, random chains against the independent references,
// and the real robots of VAMP's resources when REPLAN_VAMP_RESOURCES is set.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "arm_reference.hpp"
#include "error_of.hpp"
#include "random_chain.hpp"
#include "replan/core/error.hpp"
#include "replan/core/random.hpp"
#include "replan/robots/robot_model.hpp"
#include "replan/robots/sphere_robot_simd.hpp"
#include "replan/robots/state_diagnosis.hpp"
#include "simd_centres.hpp"
#include "two_arm_robot.hpp"
#include "vamp_resources.hpp"

namespace replan {
namespace {

using test::kTwoArms;
using test::kTwoArmsSrdf;
using test::two_arms;
using ::testing::AllOf;
using ::testing::HasSubstr;

using test::error_of;

std::vector<std::string> joint_names(const RobotModel& m) {
  std::vector<std::string> out;
  for (const RobotJoint& j : m.joints) out.push_back(j.name);
  return out;
}

// A file in the test's scratch directory holding `text` (the reference reads files).
std::string scratch_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/robot_description_test_" + name;
  std::ofstream(path) << text;
  return path;
}

using test::model_order;

// Largest sphere-centre distance between the model at q (held joints at their held values) and
// the Eigen reference.
double reference_error(const RobotModel& m, const test::ReferenceRobot& ref, const std::vector<double>& q) {
  std::map<std::string, double> values;
  for (int j = 0; j < m.dof(); ++j)
    values[m.joints[static_cast<std::size_t>(j)].name] = q[static_cast<std::size_t>(j)];
  for (const HeldJoint& h : m.held) values[h.name] = h.value;
  std::vector<Vec3> got(m.spheres.size());
  m.sphere_centres(q.data(), got.data());
  const auto c = ref.centres(values);
  const std::vector<int> order = model_order(m, ref);
  double worst = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& g = got[static_cast<std::size_t>(order[i])];
    worst = std::max(worst, (Eigen::Vector3d(g[0], g[1], g[2]) - c[i]).norm());
  }
  return worst;
}

std::vector<double> random_state(const RobotModel& m, Rng& rng) {
  std::vector<double> q;
  for (const RobotJoint& j : m.joints) q.push_back(rng.uniform(j.lower, j.upper));
  return q;
}

// Largest distance between the SIMD sphere centres (W lanes) and the double-precision model's.
template <int W>
double simd_error(const RobotModel& m, const std::vector<std::vector<double>>& qs) {
  double worst = 0.0;
  std::vector<Vec3> want(m.spheres.size());
  test::for_simd_centres<W>(m, qs, [&](const std::vector<double>& qf, const std::vector<Vec3>& got) {
    m.sphere_centres(qf.data(), want.data());
    for (std::size_t k = 0; k < want.size(); ++k) worst = std::max(worst, distance(got[k], want[k]));
  });
  return worst;
}

// ---- the description ----

TEST(RobotDescription, ReadsTheWholeTreeAndTheSrdf) {
  const RobotDescription d = two_arms();
  EXPECT_EQ(d.name, "twoarms");
  ASSERT_EQ(d.links.size(), 9u);
  ASSERT_EQ(d.joints.size(), 8u);
  EXPECT_EQ(d.links[0].name, "base");
  for (std::size_t i = 1; i < d.links.size(); ++i) {  // joints[i - 1] is the parent joint of links[i]
    EXPECT_EQ(d.links[i].parent_joint, static_cast<int>(i) - 1);
    EXPECT_EQ(d.joints[i - 1].child_link, static_cast<int>(i));
    EXPECT_LT(d.joints[i - 1].parent_link, static_cast<int>(i));
  }
  EXPECT_EQ(d.movable_joints(),
            (std::vector<std::string>{"left_1", "left_2", "right_1", "right_2", "head_pan"}));
  const DescribedJoint& r1 = d.joints[static_cast<std::size_t>(d.joint_index("right_1"))];
  EXPECT_EQ(r1.type, UrdfJointType::continuous);
  EXPECT_EQ(d.joints[static_cast<std::size_t>(d.joint_index("torso_fixed"))].type, UrdfJointType::fixed);
  EXPECT_EQ(d.links[static_cast<std::size_t>(d.link_index("camera"))].spheres.size(), 0u);
  EXPECT_EQ(d.disabled_pairs.size(), 7u);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
  ASSERT_EQ(d.groups.size(), 5u);
  EXPECT_EQ(d.find_group("left_arm")->joints, (std::vector<std::string>{"left_1", "left_2"}));
  EXPECT_EQ(d.find_group("right_arm")->joints, (std::vector<std::string>{"right_1", "right_2"}));
  // A nested group: its groups' joints, in tree order.
  EXPECT_EQ(d.find_group("both_arms")->joints,
            (std::vector<std::string>{"left_1", "left_2", "right_1", "right_2"}));
  // A <link>: the joint it hangs from, when movable.
  EXPECT_EQ(d.find_group("head")->joints, (std::vector<std::string>{"head_pan"}));
  EXPECT_TRUE(d.find_group("nothing")->joints.empty());
}

TEST(RobotDescription, BadSrdfGroupsAreErrors) {
  auto srdf_error = [](const std::string& body) {
    return error_of(
        [&] { parse_robot_description(kTwoArms, "t.urdf", "<robot>" + body + "</robot>", "t.srdf"); });
  };
  EXPECT_THAT(srdf_error(R"(<group name="a"><group name="b"/></group>)"),
              AllOf(HasSubstr("srdf 't.srdf': line 1"), HasSubstr("<group name='b'> names no group")));
  EXPECT_THAT(
      srdf_error(R"(<group name="a"><group name="b"/></group><group name="b"><group name="a"/></group>)"),
      HasSubstr("groups form a cycle"));
  EXPECT_THAT(srdf_error(R"(<group name="a"/><group name="a"/>)"), HasSubstr("duplicate group name"));
  EXPECT_THAT(srdf_error(R"(<group name="a"><chain base_link="l2" tip_link="l1"/></group>)"),
              HasSubstr("tip_link 'l1' does not hang from base_link 'l2'"));
  EXPECT_THAT(srdf_error(R"(<group name="a"><chain base_link="l2"/></group>)"),
              HasSubstr("missing attribute 'tip_link'"));
  EXPECT_THAT(srdf_error(R"(<group><joint name="left_1"/></group>)"), HasSubstr("missing attribute 'name'"));
  EXPECT_THAT(srdf_error(R"(<disable_collisions link1="l1"/>)"), HasSubstr("missing attribute 'link2'"));
  EXPECT_THAT(error_of([] { load_robot_description("/nonexistent/x.urdf", ""); }), HasSubstr("cannot read"));
}

// Entries naming links the URDF lacks (a spherized URDF leaves some out) or links without
// spheres are skipped, with one warning for the file.
TEST(RobotDescription, SrdfEntriesForMissingLinksAreSkippedWithOneWarning) {
  std::string srdf = kTwoArmsSrdf;
  std::string extra;
  for (int i = 0; i < 12; ++i)
    extra +=
        "<disable_collisions link1=\"ghost" + std::to_string(i) + "\" link2=\"torso\" reason=\"Never\"/>\n";
  extra += R"(<disable_collisions link1="camera" link2="l2" reason="Never"/>
    <group name="with_ghosts"><link name="ghost_link"/><joint name="ghost_joint"/><joint name="left_1"/>
    <chain base_link="ghost_base" tip_link="l2"/></group>)";
  srdf.insert(srdf.find("</robot>"), extra);
  const RobotDescription d = parse_robot_description(kTwoArms, "twoarms.urdf", srdf, "ghosts.srdf");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_THAT(
      d.warnings[0],
      AllOf(
          HasSubstr("srdf 'ghosts.srdf': skipped 16 entries; 15 name links or joints that the URDF "
                    "'twoarms.urdf' lacks: 'ghost_link', 'joint ghost_joint', 'ghost_base', 'ghost0'"),
          HasSubstr("'ghost6', ...; 1 <disable_collisions> name links without collision spheres: 'camera'")));
  EXPECT_EQ(d.disabled_pairs.size(), 7u);
  EXPECT_EQ(d.find_group("with_ghosts")->joints, (std::vector<std::string>{"left_1"}));
  // The model carries the description's warnings.
  const RobotModel m = make_robot_model(d, "both_arms");
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_EQ(m.warnings[0], d.warnings[0]);
}

// ---- models of groups ----

TEST(RobotModelGroups, EveryMovableJointFormsATree) {
  const RobotDescription d = two_arms();
  const RobotModel m = make_robot_model(d, "");
  EXPECT_EQ(m.group, "");
  EXPECT_EQ(joint_names(m), (std::vector<std::string>{"left_1", "left_2", "right_1", "right_2", "head_pan"}));
  // Parents first: the arms and the head hang from the torso (body 0), each second joint from its first.
  std::vector<int> parents;
  for (const RobotJoint& j : m.joints) parents.push_back(j.parent_body);
  EXPECT_EQ(parents, (std::vector<int>{0, 1, 0, 3, 0}));
  EXPECT_TRUE(m.joints[2].continuous);
  EXPECT_EQ(m.joints[2].lower, -M_PI);
  EXPECT_EQ(m.joints[3].type, JointType::prismatic);
  EXPECT_EQ(m.joints[0].velocity, 1.0);
  EXPECT_TRUE(m.held.empty());
  EXPECT_EQ(m.fixed_joints, (std::vector<std::string>{"torso_fixed", "right_tool", "camera_fixed"}));
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.link_index("r_tool"))].body, 4);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.link_index("camera"))].body, 5);
  // Forward kinematics against the Eigen reference, and the SIMD kinematics against the model.
  const test::ReferenceRobot ref(scratch_file("twoarms.urdf", kTwoArms), "");
  Rng rng(3);
  std::vector<std::vector<double>> qs;
  for (int i = 0; i < 64; ++i) qs.push_back(random_state(m, rng));
  for (const auto& q : qs) EXPECT_LT(reference_error(m, ref, q), 1e-9);
  EXPECT_LT(simd_error<1>(m, qs), 1e-5);
  EXPECT_LT(simd_error<simd::kNativeLanes>(m, qs), 1e-5);
  // load_robot is the model of every movable joint.
  const RobotModel loaded =
      load_robot(scratch_file("twoarms2.urdf", kTwoArms), scratch_file("twoarms2.srdf", kTwoArmsSrdf));
  EXPECT_EQ(joint_names(loaded), joint_names(m));
  EXPECT_EQ(loaded.self_pairs, m.self_pairs);
}

TEST(RobotModelGroups, GroupsChooseTheJointsAndHoldTheRest) {
  const RobotDescription d = two_arms();
  const RobotModel left = make_robot_model(d, "left_arm");
  EXPECT_EQ(left.group, "left_arm");
  EXPECT_EQ(joint_names(left), (std::vector<std::string>{"left_1", "left_2"}));
  ASSERT_EQ(left.held.size(), 3u);
  EXPECT_EQ(left.held[0].name, "right_1");
  EXPECT_EQ(left.held[0].value, 0.0);
  EXPECT_EQ(left.held[2].name, "head_pan");
  EXPECT_EQ(left.held[2].value, 0.2);  // 0 clamped into [0.2, 1]
  // Held joints fold into their body: the right arm and the head do not move.
  EXPECT_EQ(left.links[static_cast<std::size_t>(left.link_index("r2"))].body, 0);
  EXPECT_EQ(left.links[static_cast<std::size_t>(left.link_index("head"))].body, 0);
  const RobotModel right = make_robot_model(d, "right_arm");
  EXPECT_EQ(joint_names(right), (std::vector<std::string>{"right_1", "right_2"}));
  EXPECT_EQ(right.joints[0].parent_body, 0);
  EXPECT_EQ(right.joints[1].parent_body, 1);
  const RobotModel both = make_robot_model(d, "both_arms");
  EXPECT_EQ(joint_names(both), (std::vector<std::string>{"left_1", "left_2", "right_1", "right_2"}));
  EXPECT_EQ(make_robot_model(d, "head").dof(), 1);
  // Links on one body are never checked against each other.
  for (const auto& [a, b] : left.self_pairs)
    EXPECT_NE(left.links[static_cast<std::size_t>(a)].body, left.links[static_cast<std::size_t>(b)].body);
  EXPECT_LT(left.self_pairs.size(), make_robot_model(d, "").self_pairs.size());

  EXPECT_THAT(error_of([&] { make_robot_model(d, "legs"); }),
              AllOf(HasSubstr("srdf 'twoarms.srdf'"), HasSubstr("no group 'legs'"),
                    HasSubstr("groups: 'left_arm', 'right_arm', 'both_arms', 'head', 'nothing'")));
  EXPECT_THAT(error_of([&] { make_robot_model(d, "nothing"); }),
              HasSubstr("group 'nothing' has no movable joint"));
  EXPECT_THAT(error_of([&] {
                make_robot_model(d, "left_arm", {{"elbow", 1.0}});
              }),
              HasSubstr("held joint 'elbow' is not a movable joint"));
  EXPECT_THAT(error_of([&] {
                make_robot_model(d, "left_arm", {{"torso_fixed", 1.0}});
              }),
              HasSubstr("held joint 'torso_fixed' is not a movable joint"));
  EXPECT_THAT(error_of([&] {
                make_robot_model(d, "left_arm", {{"head_pan", std::nan("")}});
              }),
              HasSubstr("not finite"));
  const test::RandomChain big = test::random_chain(5, kMaxArmJoints + 1);
  EXPECT_THAT(error_of([&] { make_robot_model(parse_robot_description(big.urdf, "big.urdf"), ""); }),
              AllOf(HasSubstr("big.urdf"), HasSubstr("17 movable joints; at most 16")));
}

TEST(RobotModelGroups, HeldValuesMoveTheSpheres) {
  const RobotDescription d = two_arms();
  const test::ReferenceRobot ref(scratch_file("twoarms3.urdf", kTwoArms), "");
  const RobotModel at_rest = make_robot_model(d, "left_arm");
  const std::map<std::string, double> held{
      {"right_1", 2.0}, {"right_2", 0.05}, {"head_pan", 0.9}, {"left_1", 7.0}};
  const RobotModel moved = make_robot_model(d, "left_arm", held);
  ASSERT_EQ(moved.held.size(), 3u);
  EXPECT_EQ(moved.held[0].value, 2.0);
  EXPECT_EQ(moved.held[1].value, 0.05);
  EXPECT_EQ(moved.held[2].value, 0.9);
  EXPECT_TRUE(moved.warnings.empty()) << moved.warnings[0];  // left_1 is planned: ignored
  const std::vector<double> q{0.3, -0.4};
  std::vector<Vec3> a(at_rest.spheres.size()), b(moved.spheres.size());
  at_rest.sphere_centres(q.data(), a.data());
  moved.sphere_centres(q.data(), b.data());
  for (const char* link : {"r2", "r_tool", "head"}) {
    const RobotLink& l = moved.links[static_cast<std::size_t>(moved.link_index(link))];
    EXPECT_GT(
        distance(a[static_cast<std::size_t>(l.first_sphere)], b[static_cast<std::size_t>(l.first_sphere)]),
        0.01)
        << link;
  }
  for (const char* link : {"base", "torso", "l1", "l2"}) {
    const RobotLink& l = moved.links[static_cast<std::size_t>(moved.link_index(link))];
    EXPECT_EQ(
        distance(a[static_cast<std::size_t>(l.first_sphere)], b[static_cast<std::size_t>(l.first_sphere)]),
        0.0)
        << link;
  }
  EXPECT_LT(reference_error(at_rest, ref, q), 1e-9);
  EXPECT_LT(reference_error(moved, ref, q), 1e-9);
  // A held value outside the limits is clamped, with a warning.
  const RobotModel clamped = make_robot_model(d, "left_arm", {{"head_pan", 1.5}});
  EXPECT_EQ(clamped.held[2].value, 1.0);
  ASSERT_EQ(clamped.warnings.size(), 1u);
  EXPECT_THAT(clamped.warnings[0], AllOf(HasSubstr("held joint 'head_pan'"), HasSubstr("clamped")));
}

// Two spheres on different bodies that overlap whatever the joint does: one warning, naming
// the pair and the SRDF entry that disables it.
TEST(RobotModelGroups, PairsCollidingInEveryConfigurationAreReported) {
  const char* const urdf = R"(<robot name="stuck">
    <link name="base"><collision><geometry><sphere radius="0.2"/></geometry></collision></link>
    <link name="arm"><collision><geometry><sphere radius="0.1"/></geometry></collision>
      <collision><origin xyz="0 0 1"/><geometry><sphere radius="0.1"/></geometry></collision></link>
    <link name="tip"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
    <joint name="turn" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3"/></joint>
    <joint name="slide" type="prismatic"><parent link="arm"/><child link="tip"/><origin xyz="0 0 1"/>
      <limit lower="0" upper="0.1"/></joint></robot>)";
  const RobotDescription d = parse_robot_description(urdf, "stuck.urdf");
  const RobotModel m = make_robot_model(d, "");
  ASSERT_EQ(m.warnings.size(), 2u) << m.warnings[0];
  EXPECT_THAT(m.warnings[0],
              AllOf(HasSubstr("links 'base' and 'arm' collide in every one of 256"),
                    HasSubstr(R"(<disable_collisions link1="base" link2="arm" reason="Always"/>)")));
  EXPECT_THAT(m.warnings[1], HasSubstr("links 'arm' and 'tip'"));
  EXPECT_EQ(check_always_colliding_pairs(m), m.warnings);
  // Disabled in an SRDF: no warning.
  const RobotModel quiet = make_robot_model(parse_robot_description(
      urdf, "stuck.urdf",
      R"(<robot><disable_collisions link1="base" link2="arm" reason="Always"/><disable_collisions link1="tip" link2="arm" reason="Adjacent"/></robot>)",
      "stuck.srdf"));
  EXPECT_TRUE(quiet.warnings.empty()) << quiet.warnings[0];
  // parse_urdf (no SRDF, adjacent links overlap) does not check.
  EXPECT_TRUE(parse_urdf(urdf, "stuck.urdf").warnings.empty());
}

// ---- why a state is invalid ----

TEST(ExplainInvalidState, NamesTheJointThePairOrTheObject) {
  const RobotModel m = make_robot_model(two_arms(), "both_arms");
  Scene empty;
  const std::vector<double> rest{0, 0, 0, 0};
  EXPECT_EQ(explain_invalid_state(m, empty, rest), "");
  EXPECT_THAT(explain_invalid_state(m, empty, {0, 2.5, 0, 0}),
              AllOf(HasSubstr("joint 'left_2'"), HasSubstr("2.5"), HasSubstr("[-2, 2]")));
  EXPECT_THAT(explain_invalid_state(m, empty, {0, std::nan(""), 0, 0}), HasSubstr("joint 'left_2'"));
  EXPECT_THROW(explain_invalid_state(m, empty, {0, 0}), Error);
  // The right arm turned about: r2 meets the torso.
  std::string self;
  Rng rng(11);
  for (int i = 0; i < 2000 && self.empty(); ++i) {
    const std::vector<double> q = random_state(m, rng);
    const std::string why = explain_invalid_state(m, empty, q);
    if (why.find("self collision") != std::string::npos) self = why;
  }
  EXPECT_THAT(self,
              AllOf(HasSubstr("self collision: links '"), HasSubstr("' and '"), HasSubstr("overlap by")));
  // A box around r1's sphere (at rest: torso origin + (0, -0.2, 0.3) + (0, -0.1, 0)).
  Scene boxed;
  boxed.spheres.push_back({Vec3{{5, 5, 5}}, 0.1});
  BoxObstacle box;
  box.centre = Vec3{{0, -0.3, 0.5}};
  box.half_extents = Vec3{{0.05, 0.05, 0.05}};
  boxed.boxes.push_back(box);
  boxed.boxes.push_back(box);
  boxed.boxes[0].centre = Vec3{{3, 3, 3}};
  EXPECT_THAT(explain_invalid_state(m, boxed, rest),
              AllOf(HasSubstr("environment collision: link 'r1'"), HasSubstr("touches box 1")));
  Scene cloud;
  cloud.points = {Vec3{{4, 4, 4}}, Vec3{{0, 0, 0.1}}};
  cloud.point_radius = 0.01;
  EXPECT_THAT(explain_invalid_state(m, cloud, rest),
              AllOf(HasSubstr("link 'base'"), HasSubstr("touches cloud point 1")));
}

// ---- random chains ----

TEST(RandomChain, LoadsAndForwardKinematicsAgree) {
  for (int joints = 3; joints <= 12; ++joints)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("joints " + std::to_string(joints) + ", seed " + std::to_string(seed));
      const test::RandomChain chain =
          test::random_chain(seed * 100 + static_cast<std::uint64_t>(joints), joints);
      const RobotDescription d = parse_robot_description(chain.urdf, "chain.urdf", chain.srdf, "chain.srdf");
      EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
      const RobotModel m = make_robot_model(d, "arm");
      ASSERT_EQ(m.dof(), joints);
      EXPECT_EQ(make_robot_model(d, "").dof(), joints);
      for (int j = 0; j < m.dof(); ++j) EXPECT_EQ(m.joints[static_cast<std::size_t>(j)].parent_body, j);
      const test::ReferenceRobot ref(scratch_file("chain.urdf", chain.urdf),
                                     scratch_file("chain.srdf", chain.srdf));
      Rng rng(seed);
      std::vector<std::vector<double>> qs;
      for (int i = 0; i < 40; ++i) qs.push_back(random_state(m, rng));
      double worst = 0.0;
      for (const auto& q : qs) worst = std::max(worst, reference_error(m, ref, q));
      EXPECT_LT(worst, 1e-9);
      EXPECT_LT(simd_error<1>(m, qs), 1e-5);
      EXPECT_LT(simd_error<8>(m, qs), 1e-5);
      EXPECT_LT(simd_error<simd::kNativeLanes>(m, qs), 1e-5);
    }
}

// ---- the real robots (VAMP's resources) ----

struct RealRobot {
  const char* urdf;
  const char* srdf;
  const char* group;
  int dof;
  std::size_t always_colliding;  // pairs reported as colliding in every sampled configuration
};

void check_real_robot(const RealRobot& r) {
  REPLAN_REQUIRE_VAMP(urdf, r.urdf);
  const std::string srdf = test::vamp_file(r.srdf);
  ASSERT_FALSE(srdf.empty()) << r.srdf;
  const RobotDescription d = load_robot_description(urdf, srdf);
  const auto t0 = std::chrono::steady_clock::now();
  const RobotModel m = make_robot_model(d, r.group);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.dof(), r.dof);
  EXPECT_EQ(m.group, r.group);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(check_always_colliding_pairs(m).size(), r.always_colliding);
  const double check_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  std::printf(
      "%s group %s: %d joints, %zu held, %zu spheres, %zu self pairs, %zu warnings (%zu from the SRDF); "
      "model %.1f ms, pair check %.1f ms\n",
      d.name.c_str(), r.group, m.dof(), m.held.size(), m.spheres.size(), m.self_pairs.size(),
      m.warnings.size(), d.warnings.size(), ms, check_ms);
  for (const std::string& w : m.warnings) std::printf("  warning: %s\n", w.c_str());
  ::testing::Test::RecordProperty("warnings", static_cast<int>(m.warnings.size()));
  EXPECT_EQ(d.warnings.size(), 1u);  // the SRDF names links that the spherized URDF leaves out
  EXPECT_EQ(m.warnings.size(), d.warnings.size() + r.always_colliding);
  EXPECT_LT(check_ms, 200.0);  // well under 20 ms on an idle core; slack for a loaded machine
  const SphereRobot simd(m);   // the checker's compiled form accepts it
  EXPECT_EQ(simd.dof, r.dof);
}

// VAMP's UR5 SRDF leaves one pair checked that overlaps in every configuration.
TEST(RealRobots, Ur5Manipulator) {
  check_real_robot({"ur5/ur5_spherized.urdf", "ur5/ur5.srdf", "manipulator", 6, 1});
}
TEST(RealRobots, FetchArmWithTorso) {
  check_real_robot({"fetch/fetch_spherized.urdf", "fetch/fetch.srdf", "arm_with_torso", 8, 0});
}
TEST(RealRobots, FetchArm) {
  check_real_robot({"fetch/fetch_spherized.urdf", "fetch/fetch.srdf", "arm", 7, 0});
}
TEST(RealRobots, BaxterBothArms) {
  check_real_robot({"baxter/baxter_spherized.urdf", "baxter/baxter.srdf", "both_arms", 14, 0});
}
TEST(RealRobots, BaxterLeftArm) {
  check_real_robot({"baxter/baxter_spherized.urdf", "baxter/baxter.srdf", "left_arm", 7, 0});
}

}  // namespace
}  // namespace replan
