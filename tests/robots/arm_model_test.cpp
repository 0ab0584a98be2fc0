// Robot models and scenes: bad URDF, SRDF and scene YAML give a clear error naming the file,
// the element or field, and the problem; good ones load with the expected content.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "arm_reference.hpp"
#include "error_of.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

using test::error_of;

// The message of the replan::Error that f throws; a test failure when it throws nothing or
// anything else (a YAML or standard exception is an internal error in the CLI).
std::string only_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a replan::Error: " << e.what();
    return "(other exception)";
  } catch (...) {
    ADD_FAILURE() << "not a std::exception";
    return "(other exception)";
  }
  ADD_FAILURE() << "no error";
  return "(no error)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

std::string fr3_text() {
  std::ifstream in(test::fr3_urdf());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
  // Two movable joints on one body: a tree, numbered parents first.
  const RobotModel tree = parse_urdf(
      urdf(
          R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><limit lower="0" upper="1"/></joint>)",
          R"(<sphere radius="0.05"/>)",
          R"(<link name="side"/><joint name="j3" type="revolute"><parent link="l1"/><child link="side"/><limit lower="0" upper="1"/></joint>)"),
      "a.urdf");
  ASSERT_EQ(tree.dof(), 3);
  EXPECT_EQ(tree.joints[1].parent_body, 1);
  EXPECT_EQ(tree.joints[2].parent_body, 1);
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

// Numbers beyond kMaxRobotValue (1e3) make float sphere tests meaningless: with an origin or
// an axis of 1e300 every configuration of the FR3 came out collision-free. Each is an error
// naming the file, the line, the element and the attribute.
TEST(ArmModel, NumbersOutOfScaleAreErrors) {
  const std::string fr3 = fr3_text();
  struct Case {
    std::string from, to, fragment;
  };
  const Case cases[] = {
      {R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="1e300 1e300 1e300"/>)",
       "attribute 'xyz': 1e300 is out of range"},
      {R"(<origin xyz="0 0 0.333" rpy="0 0 0"/>)", R"(<origin xyz="1e300 0 0.333" rpy="0 0 0"/>)",
       "<origin>: attribute 'xyz': 1e300 is out of range"},
      {R"(<origin xyz="0 0 0.333" rpy="0 0 0"/>)", R"(<origin xyz="0 0 0.333" rpy="0 2e3 0"/>)",
       "attribute 'rpy': 2e3 is out of range"},
      {R"(<sphere radius="0.095"/>)", R"(<sphere radius="1001"/>)",
       "attribute 'radius': 1001 is out of range"},
      {R"(<origin xyz="-0.01 0 0.06"/>)", R"(<origin xyz="-0.01 0 -1e4"/>)",
       "attribute 'xyz': -1e4 is out of range"},
      {R"(lower="-2.7437")", R"(lower="-1e300")", "attribute 'lower': -1e300 is out of range"},
      {R"(upper="2.7437")", R"(upper="inf")", "attribute 'upper': bad number in 'inf'"},
      {R"(velocity="2.62")", R"(velocity="1e9")", "attribute 'velocity': 1e9 is out of range"},
      {R"(velocity="2.62")", R"(velocity="-1")", "velocity must not be negative"},
      {R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 1e-10"/>)", "<axis> is zero"},
      {R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 nan"/>)", "bad number in '0 0 nan'"},
  };
  for (const Case& c : cases) {
    const std::string e = only_error([&] { parse_urdf(replaced(fr3, c.from, c.to), "x.urdf"); });
    EXPECT_THAT(e, AllOf(HasSubstr("urdf 'x.urdf': line "), HasSubstr(c.fragment))) << c.to;
  }
  // The line is the element's.
  EXPECT_THAT(only_error([&] {
                parse_urdf(replaced(fr3, R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="1e300 1e300 1e300"/>)"),
                           "x.urdf");
              }),
              HasSubstr("urdf 'x.urdf': line 83: <axis>"));
  // At the bound itself the model loads.
  EXPECT_NO_THROW(parse_urdf(
      replaced(fr3, R"(<origin xyz="0 0 0.333" rpy="0 0 0"/>)", R"(<origin xyz="0 0 0.333" rpy="0 0 1e3"/>)"),
      "x.urdf"));
}

// A cycle of links beside the tree used to be accepted and its spheres dropped in silence.
TEST(ArmModel, CyclesAndUnreachedLinksAreErrors) {
  const std::string ghosts =
      R"(<link name="ghost_a"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="ghost_b"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="ga" type="fixed"><parent link="ghost_a"/><child link="ghost_b"/></joint>
  <joint name="gb" type="fixed"><parent link="ghost_b"/><child link="ghost_a"/></joint>
</robot>)";
  const std::string fr3 = fr3_text();
  EXPECT_THAT(only_error([&] { parse_urdf(replaced(fr3, "</robot>", ghosts), "c.urdf"); }),
              AllOf(HasSubstr("urdf 'c.urdf': line "),
                    HasSubstr("link 'ghost_a' is not connected to the root link 'fr3_link0'"),
                    HasSubstr("links 'ghost_a', 'ghost_b' form a cycle")));
  // A link hanging from the cycle is named too; a joint from a link to itself is a cycle.
  EXPECT_THAT(only_error([] {
                parse_urdf(urdf(R"(<joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
                   <limit lower="0" upper="1"/></joint>)",
                                R"(<sphere radius="0.05"/>)",
                                R"(<link name="loop"/><link name="leaf"/>
                   <joint name="self" type="fixed"><parent link="loop"/><child link="loop"/></joint>
                   <joint name="hang" type="fixed"><parent link="loop"/><child link="leaf"/></joint>)"),
                           "a.urdf");
              }),
              AllOf(HasSubstr("link 'loop' is not connected"), HasSubstr("links 'loop' form a cycle")));
  // Every sphere of the FR3 is used.
  const RobotModel m = parse_urdf(fr3, "fr3.urdf");
  std::size_t spheres = 0;
  for (std::size_t at = 0; (at = fr3.find("<sphere ", at)) != std::string::npos; ++at) ++spheres;
  EXPECT_EQ(m.spheres.size(), spheres);
  EXPECT_EQ(m.links.size(), 13u);
}

TEST(ArmModel, TooManySpheresIsAnError) {
  std::string spheres;
  for (int i = 0; i <= kMaxRobotSpheres; ++i)
    spheres += R"(<collision><geometry><sphere radius="0.01"/></geometry></collision>)";
  const std::string xml = R"(<robot name="x"><link name="a">)" + spheres + R"(</link><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint></robot>)";
  EXPECT_THAT(only_error([&] { parse_urdf(xml, "many.urdf"); }),
              AllOf(HasSubstr("urdf 'many.urdf': line 1"), HasSubstr("more than 4096 collision spheres")));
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
  EXPECT_THAT(
      err("world: {collision_objects: [{id: a, primitives: [{type: box, dimensions: [1, x, 1]}], "
          "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}]}"),
      AllOf(HasSubstr("line 1: field 'world.collision_objects[0] (id 'a').primitives[0].dimensions[1]'"),
            HasSubstr("'x' is not a number")));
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

// The base scene of the mutants below: one box (lines 1-9).
const std::string kScene = R"(world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.6, 1.2, 0.04]
      primitive_poses:
        - position: [0.55, 0.0, -0.02]
          orientation: [0, 0, 0, 1]
)";

// Wrong node types, out-of-range numbers and duplicate keys: each a replan::Error naming the
// file, the line, the field and the problem (not an internal error from yaml-cpp).
TEST(ArmScene, MutantsNameTheFileLineFieldAndProblem) {
  ASSERT_EQ(parse_moveit_scene(kScene, "s.yaml").boxes.size(), 1u);
  const std::string obj = "world.collision_objects[0] (id 'table')";
  const std::string block =
      "      primitive_poses:\n        - position: [0.55, 0.0, -0.02]\n"
      "          orientation: [0, 0, 0, 1]\n";
  struct Case {
    std::string yaml;
    int line;
    std::string field, problem;
  };
  const Case cases[] = {
      {replaced(kScene, "world:\n", "world: 5\nother:\n"), 1, "world", "expected a map, got '5'"},
      {replaced(kScene, "  collision_objects:\n", "  collision_objects: 5\n  other:\n"), 2,
       "world.collision_objects", "expected a list, got '5'"},
      {replaced(kScene, "    - id: table\n", "    - 7\n    - id: table\n"), 3, "world.collision_objects[0]",
       "expected a map, got '7'"},
      {replaced(kScene, "id: table", "id: [a, b]"), 3, "world.collision_objects[0].id", "got a list"},
      {replaced(kScene, "primitives:\n        - type: box\n          dimensions: [0.6, 1.2, 0.04]",
                "primitives: 5"),
       4, obj + ".primitives", "expected a list, got '5'"},
      {replaced(kScene, "- type: box", "- type: {a: 1}"), 5, obj + ".primitives[0].type", "got a map"},
      {replaced(kScene, "dimensions: [0.6, 1.2, 0.04]", "dimensions: 0.6"), 6,
       obj + ".primitives[0].dimensions", "expected a list of 3 numbers, got '0.6'"},
      {replaced(kScene, "dimensions: [0.6, 1.2, 0.04]", "dimensions: [0.6, [1], 0.04]"), 6,
       obj + ".primitives[0].dimensions[1]", "expected a number, got a list"},
      {replaced(kScene, "dimensions: [0.6, 1.2, 0.04]", "dimensions: [0.7, 0.7, 1000]"), 6,
       obj + ".primitives[0].dimensions[2]", "must be positive and at most 100 m, got '1000'"},
      {replaced(kScene, "dimensions: [0.6, 1.2, 0.04]", "dimensions: [0.6, .nan, 0.04]"), 6,
       obj + ".primitives[0].dimensions[1]", "must be finite"},
      {replaced(kScene, "dimensions: [0.6, 1.2, 0.04]", "dimensions: [0.6, 0, 0.04]"), 6,
       obj + ".primitives[0].dimensions[1]", "must be positive"},
      {replaced(kScene, "position: [0.55, 0.0, -0.02]", "position: [1e300, 0.0, -0.02]"), 8,
       obj + ".primitive_poses[0].position[0]", "must be at most 100 m in magnitude, got '1e300'"},
      {replaced(kScene, "orientation: [0, 0, 0, 1]", "orientation: [0, 0, 0, 0]"), 9,
       obj + ".primitive_poses[0].orientation", "zero quaternion"},
      {replaced(kScene, "orientation: [0, 0, 0, 1]", "orientation: ~"), 9,
       obj + ".primitive_poses[0].orientation", "expected a list of 4 numbers, got null"},
      {replaced(kScene, "orientation: [0, 0, 0, 1]", "orientation: [0, 0, 0, 1e400]"), 9,
       obj + ".primitive_poses[0].orientation[3]", "'1e400' is not a number"},
      {replaced(kScene, block, "      primitive_poses: {}\n"), 7, obj + ".primitive_poses",
       "expected a list of one pose per primitive (1), got a map"},
      {replaced(kScene, block, "      primitive_poses: [5]\n"), 7, obj + ".primitive_poses[0]",
       "expected a map with 'position' and 'orientation', got '5'"},
      {replaced(kScene, block, ""), 3, obj + ".primitive_poses", "missing"},
      {replaced(kScene, "    - id: table\n", "    - id: table\n      meshes: [{}]\n"), 4, obj + ".meshes",
       "mesh objects are not supported"},
      // Duplicate keys: the second one's line, wherever it is (also in parts that are ignored).
      {replaced(kScene, "          dimensions: [0.6, 1.2, 0.04]\n",
                "          dimensions: [0.6, 1.2, 0.04]\n          dimensions: [1, 1, 1]\n"),
       7, "world.collision_objects[0].primitives[0].dimensions", "duplicate key (first given on line 6)"},
      {kScene + "world: {}\n", 10, "world", "duplicate key (first given on line 1)"},
      {"robot_state:\n  joint_state: {name: [a],\n    name: [b]}\n" + kScene, 3,
       "robot_state.joint_state.name", "duplicate key (first given on line 2)"},
      {"- a\n", 1, "(top level)", "expected a map, got a list"},
  };
  for (const Case& c : cases) {
    const std::string e = only_error([&] { parse_moveit_scene(c.yaml, "s.yaml"); });
    EXPECT_THAT(
        e, AllOf(HasSubstr("scene 's.yaml': line " + std::to_string(c.line) + ": field '" + c.field + "': "),
                 HasSubstr(c.problem)))
        << c.yaml;
  }
  EXPECT_THAT(only_error([&] { parse_moveit_scene(replaced(kScene, "0.04]", "0.04"), "s.yaml"); }),
              AllOf(HasSubstr("scene 's.yaml': line "), HasSubstr("not valid YAML")));
  // User text in a message stays on one line.
  EXPECT_THAT(
      only_error([&] { parse_moveit_scene(replaced(kScene, "type: box", "type: \"a\\nb\""), "s.yaml"); }),
      HasSubstr("unsupported primitive type 'a\\nb'"));
}

// Quaternions are normalised, also when their squares would overflow; sizes up to the bound load.
TEST(ArmScene, QuaternionsAreNormalisedAndTheBoundIsInclusive) {
  const Scene s = parse_moveit_scene(
      replaced(replaced(kScene, "orientation: [0, 0, 0, 1]", "orientation: [0, 0, 1e200, 1e200]"),
               "dimensions: [0.6, 1.2, 0.04]", "dimensions: [100, 1.2, 0.04]"),
      "s.yaml");
  ASSERT_EQ(s.boxes.size(), 1u);
  // 90 degrees about z: x goes to y.
  EXPECT_NEAR(s.boxes[0].rotation(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.boxes[0].rotation(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(s.boxes[0].rotation(2, 2), 1.0, 1e-12);
  EXPECT_EQ(s.boxes[0].half_extents[0], 50.0);
  const Scene t = parse_moveit_scene(
      replaced(kScene, "orientation: [0, 0, 0, 1]", "orientation: [0, 0, 0, 2]"), "s.yaml");
  EXPECT_NEAR(t.boxes[0].rotation(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(t.boxes[0].rotation(1, 1), 1.0, 1e-15);
}

}  // namespace
}  // namespace replan
