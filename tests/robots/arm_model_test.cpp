// Robot models and scenes: bad URDF, SRDF and scene YAML give a clear error naming the file,
// the element or field, and the problem; good ones load with the expected content.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "arm_reference.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A two-joint chain with spheres; pieces can be replaced to break it.
std::string urdf(
    const std::string& joint2 = R"(<joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3" rpy="0 1.5707963 0"/><axis xyz="1 0 0"/><limit lower="-0.1" upper="0.2"/></joint>)",
    const std::string& sphere = R"(<sphere radius="0.05"/>)", const std::string& extra = "") {
  return R"(<?xml version="1.0"?><robot name="toy">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0 0 0.1"/><geometry>)" +
         sphere + R"(</geometry></collision></link>
  <link name="l2"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="tool"><collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 1 1"/><limit lower="-1" upper="1"/></joint>
  )" + joint2 +
         R"(
  <joint name="jt" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0 0 0.1" rpy="0.3 0 0"/></joint>
  )" + extra +
         "</robot>";
}

TEST(ArmModel, ToyChainLoads) {
  RobotModel m = parse_urdf(urdf(), "toy.urdf");
  EXPECT_EQ(m.name, "toy");
  ASSERT_EQ(m.dof(), 2);
  EXPECT_EQ(m.joints[1].type, JointType::prismatic);
  EXPECT_EQ(m.joints[1].lower, -0.1);
  EXPECT_EQ(m.spheres.size(), 4u);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.link_index("tool"))].body, 2);  // fixed to l2's body
  // Every pair of links on different bodies is checked by default.
  EXPECT_EQ(m.self_pairs.size(), 5u);  // base-l1, base-l2, base-tool, l1-l2, l1-tool
  apply_srdf_text(
      m, R"(<robot name="toy"><disable_collisions link1="l1" link2="base" reason="Adjacent"/></robot>)",
      "toy.srdf");
  EXPECT_EQ(m.self_pairs.size(), 4u);
}

TEST(ArmModel, BadUrdfErrorsNameFileElementAndProblem) {
  // Missing joint element parts and undefined links.
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      AllOf(HasSubstr("urdf 'a.urdf'"), HasSubstr("joint name='j2'"), HasSubstr("missing <child>")));
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="nope"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      AllOf(HasSubstr("child link 'nope' is not defined")));
  // A link without its joint: two roots.
  EXPECT_THAT(error_of([] { parse_urdf(urdf(""), "a.urdf"); }), HasSubstr("more than one root link"));
  // Non-chain: two movable joints on one body.
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><limit lower="0" upper="1"/></joint>)",
                R"(<sphere radius="0.05"/>)",
                R"(<link name="side"/><joint name="j3" type="revolute"><parent link="l1"/><child link="side"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      AllOf(HasSubstr("a.urdf"), HasSubstr("not a chain"), HasSubstr("link 'l1'")));
  // Bad numbers.
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 abc"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      AllOf(HasSubstr("line"), HasSubstr("attribute 'xyz'"), HasSubstr("bad number")));
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      HasSubstr("expected 3 numbers"));
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><limit lower="1" upper="0"/></joint>)"),
            "a.urdf");
      }),
      HasSubstr("lower must be below upper"));
  EXPECT_THAT(error_of([] {
                parse_urdf(
                    urdf(R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/></joint>)"),
                    "a.urdf");
              }),
              HasSubstr("missing <limit>"));
  EXPECT_THAT(error_of([] {
                parse_urdf(
                    urdf(R"(<joint name="j2" type="floating"><parent link="l1"/><child link="l2"/></joint>)"),
                    "a.urdf");
              }),
              HasSubstr("joint type 'floating' is not supported"));
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            urdf(
                R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 0 0"/><limit lower="0" upper="1"/></joint>)"),
            "a.urdf");
      }),
      HasSubstr("<axis> is zero"));
  // Spheres: bad radius, other geometry, none at all.
  EXPECT_THAT(error_of([] {
                parse_urdf(
                    urdf(R"(<joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/></joint>)",
                         R"(<sphere radius="-1"/>)"),
                    "a.urdf");
              }),
              AllOf(HasSubstr("link 'l1'"), HasSubstr("radius must be positive")));
  EXPECT_THAT(error_of([] {
                parse_urdf(
                    urdf(R"(<joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/></joint>)",
                         R"(<box size="1 1 1"/>)"),
                    "a.urdf");
              }),
              AllOf(HasSubstr("link 'l1'"), HasSubstr("<box> is not supported")));
  EXPECT_THAT(
      error_of([] {
        parse_urdf(
            R"(<robot name="x"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint></robot>)",
            "x.urdf");
      }),
      AllOf(HasSubstr("urdf 'x.urdf'"), HasSubstr("no collision spheres")));
  EXPECT_THAT(error_of([] { parse_urdf("<robot><link", "bad.urdf"); }),
              AllOf(HasSubstr("bad.urdf"), HasSubstr("not well-formed XML")));
  EXPECT_THAT(error_of([] { load_urdf("/nonexistent/robot.urdf"); }),
              AllOf(HasSubstr("/nonexistent/robot.urdf"), HasSubstr("cannot read")));
}

TEST(ArmModel, BadSrdfErrors) {
  RobotModel m = parse_urdf(urdf(), "toy.urdf");
  EXPECT_THAT(error_of([&] {
                apply_srdf_text(m, R"(<robot><disable_collisions link1="l1" link2="ghost"/></robot>)",
                                "t.srdf");
              }),
              AllOf(HasSubstr("srdf 't.srdf'"), HasSubstr("line 1"), HasSubstr("link2"),
                    HasSubstr("'ghost' is not in the URDF")));
  EXPECT_THAT(
      error_of([&] { apply_srdf_text(m, R"(<robot><disable_collisions link1="l1"/></robot>)", "t.srdf"); }),
      HasSubstr("missing attribute 'link2'"));
  EXPECT_THAT(error_of([&] { apply_srdf_text(m, "<robot", "t.srdf"); }), HasSubstr("not well-formed XML"));
  EXPECT_THAT(error_of([&] { apply_srdf(m, "/nonexistent/x.srdf"); }), HasSubstr("cannot read"));
}

TEST(ArmModel, Fr3ModelShipsWithTheProject) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  EXPECT_EQ(m.name, "fr3");
  ASSERT_EQ(m.dof(), 7);
  // Franka's published FR3 limits.
  EXPECT_DOUBLE_EQ(m.joints[3].lower, -3.0421);
  EXPECT_DOUBLE_EQ(m.joints[3].upper, -0.1518);
  EXPECT_DOUBLE_EQ(m.joints[5].lower, 0.5445);
  EXPECT_DOUBLE_EQ(m.joints[5].upper, 4.5169);
  EXPECT_GT(m.spheres.size(), 30u);
  EXPECT_GT(m.self_pairs.size(), 10u);
  // The flange is 0.107 beyond joint 7 and 0.088 out from joint 6: at q = 0 the tool frame
  // sits at x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 = 0.926.
  std::vector<RigidTransform> f(static_cast<std::size_t>(m.bodies()));
  const double q[7] = {0, 0, 0, 0, 0, 0, 0};
  m.body_frames(q, f.data());
  const Vec3 flange = f[7].apply(Vec3{{0, 0, 0.107}});
  EXPECT_NEAR(flange[0], 0.088, 1e-9);
  EXPECT_NEAR(flange[1], 0.0, 1e-9);
  EXPECT_NEAR(flange[2], 0.926, 1e-9);
}

TEST(ArmScene, MbmSceneLoads) {
  REPLAN_REQUIRE_SHARED(p, "mbm/panda/box/scene0001.yaml");
  const Scene s = load_moveit_scene(p);
  EXPECT_EQ(s.boxes.size(), 6u);
  ASSERT_EQ(s.cylinders.size(), 1u);
  EXPECT_NEAR(s.cylinders[0].half_height, 0.07, 1e-12);
  EXPECT_NEAR(s.cylinders[0].radius, 0.03, 1e-12);
  EXPECT_NEAR(s.boxes[0].half_extents[2], 0.02, 1e-12);
  // The box "base" is turned about z only: its z axis stays vertical.
  EXPECT_NEAR(s.boxes[0].rotation(2, 2), 1.0, 1e-9);
}

TEST(ArmScene, PosesAndPrimitives) {
  const Scene s = parse_moveit_scene(R"(
world:
  collision_objects:
    - id: thing
      pose: {position: [1, 0, 0], orientation: [0, 0, 0, 1]}
      primitives:
        - {type: sphere, dimensions: [0.1]}
        - {type: cylinder, dimensions: [0.4, 0.05]}
      primitive_poses:
        - {position: [0, 0, 0.5], orientation: [0, 0, 0, 1]}
        - {position: [0, 0, 0], orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]}
)",
                                     "inline.yaml");
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_NEAR(s.spheres[0].centre[0], 1.0, 1e-12);
  EXPECT_NEAR(s.spheres[0].centre[2], 0.5, 1e-12);
  ASSERT_EQ(s.cylinders.size(), 1u);
  // Turned 90 degrees about x: the axis points along -y.
  EXPECT_NEAR(s.cylinders[0].axis[1], -1.0, 1e-9);
  EXPECT_NEAR(s.cylinders[0].half_height, 0.2, 1e-12);
}

TEST(ArmScene, BadSceneErrors) {
  auto err = [](const std::string& y) { return error_of([&] { parse_moveit_scene(y, "s.yaml"); }); };
  EXPECT_THAT(
      err("world: {collision_objects: [{id: a, primitives: [{type: cone, dimensions: [1, 1]}], "
          "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}]}"),
      AllOf(HasSubstr("scene 's.yaml'"), HasSubstr("world.collision_objects[0] (id 'a').primitives[0].type"),
            HasSubstr("unsupported primitive type 'cone'")));
  EXPECT_THAT(err("world: {collision_objects: [{id: a, primitives: [{type: box, dimensions: [1, 1]}], "
                  "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}]}"),
              AllOf(HasSubstr("dimensions"), HasSubstr("expected 3 numbers, got 2")));
  EXPECT_THAT(err("world: {collision_objects: [{id: a, primitives: [{type: box, dimensions: [1, x, 1]}], "
                  "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}]}"),
              HasSubstr("element 1 is not a number"));
  EXPECT_THAT(err("world: {collision_objects: [{id: a, primitives: [{type: box, dimensions: [1, 1, 1]}]}]}"),
              AllOf(HasSubstr("primitive_poses"), HasSubstr("one pose per primitive")));
  EXPECT_THAT(err("world: {collision_objects: [{id: a, primitives: [{type: sphere, dimensions: [-1]}], "
                  "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}]}"),
              HasSubstr("must be positive"));
  EXPECT_THAT(err("world: {collision_objects: [{id: a, primitives: [{type: sphere, dimensions: [1]}], "
                  "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 0]}]}]}"),
              HasSubstr("zero quaternion"));
  EXPECT_THAT(err("world: [unclosed"), HasSubstr("not valid YAML"));
  EXPECT_THAT(error_of([] { load_moveit_scene("/nonexistent/s.yaml"); }), HasSubstr("cannot read"));
}

}  // namespace
}  // namespace replan
