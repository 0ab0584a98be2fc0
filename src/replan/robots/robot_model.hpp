#pragma once
// Robots made of collision spheres, read at run time from a spherized URDF and an SRDF, in
// two steps. A RobotDescription holds the whole URDF tree (every joint: fixed, revolute,
// continuous, prismatic; the spheres of every link) and the SRDF (planning groups, allowed
// self-collision pairs). A RobotModel is what the checker and the planners use: the movable
// joints of one group, every other joint folded into the moving body it hangs from (fixed
// joints as they are, the other movable joints held at a value). Body 0 is the base (the URDF
// root); movable joint j turns or slides body j+1 about the z axis of its joint frame. The
// movable joints form a tree (two arms on one torso), numbered parents first.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "replan/geometry/rigid_transform.hpp"

namespace replan {

// Every number read from a robot file (lengths in m: origins, sphere centres and radii; angles
// in rad; joint limits; velocity limits) lies within +-kMaxRobotValue: a larger one is a
// mistake, and would make float sphere tests meaningless (docs/arm-collision-checking.md).
inline constexpr double kMaxRobotValue = 1e3;
// At most this many collision spheres (the self-collision pairs grow with their square).
inline constexpr int kMaxRobotSpheres = 4096;

enum class JointType { revolute, prismatic };

// Values of a request or a held joint this close outside a joint's limits are clamped without
// a warning (files round +-pi to 3.14159).
inline constexpr double kJointLimitTolerance = 1e-5;

struct RobotJoint {
  std::string name;
  JointType type = JointType::revolute;
  double lower = 0.0;  // joint limits, rad or m
  double upper = 0.0;
  bool continuous = false;  // a URDF continuous joint: limits -pi, pi; values wrap around
  double velocity = 0.0;    // the URDF's velocity limit, rad/s or m/s (0: not given)
  // The body this joint hangs from: joint j moves body j+1, and parent_body <= j (bodies are
  // in tree order). A chain has parent_body = j; two arms on one torso share a parent.
  int parent_body = 0;
  // Parent body's frame -> this joint's frame, whose z axis is the joint axis. Body j+1's frame
  // is the joint frame turned by q about z (revolute) or moved by q along z (prismatic).
  RigidTransform origin;
};

struct RobotLink {
  std::string name;
  int body = 0;          // the moving body the link is rigidly attached to
  RigidTransform pose;   // link frame in the body frame
  int first_sphere = 0;  // spheres [first_sphere, first_sphere + sphere_count)
  int sphere_count = 0;
  Vec3 bound_centre{};  // a sphere holding all the link's spheres, body frame
  double bound_radius = 0.0;
};

struct RobotSphere {
  Vec3 centre{};  // body frame
  double radius = 0.0;
  int link = 0;
};

// A movable joint of the robot outside the model's group, held at `value` (within its limits).
struct HeldJoint {
  std::string name;
  double value = 0.0;
  double lower = 0.0, upper = 0.0;
  bool continuous = false;
};

struct RobotModel {
  std::string name;
  std::string urdf_file;                        // where it was read from, for messages
  std::string group;                            // the SRDF group planned ("": every movable joint)
  std::vector<RobotJoint> joints;               // the group's movable joints, parents first
  std::vector<RobotLink> links;                 // every URDF link, in tree order
  std::vector<RobotSphere> spheres;             // grouped by link
  std::vector<std::pair<int, int>> self_pairs;  // link pairs checked against each other
  std::vector<HeldJoint> held;                  // movable joints outside the group, URDF tree order
  std::vector<std::string> fixed_joints;        // the URDF's fixed joints
  // What loading noticed but accepted: the description's warnings, then the model's own
  // (link pairs that collide in every sampled configuration). One line each; not printed.
  std::vector<std::string> warnings;

  int dof() const { return static_cast<int>(joints.size()); }
  int bodies() const { return dof() + 1; }
  int link_index(const std::string& link_name) const;  // -1 when absent

  // Double precision forward kinematics: the frame of every body (bodies() entries), and the
  // world centre of every sphere (spheres.size() entries). q holds dof() values.
  void body_frames(const double* q, RigidTransform* frames) const;
  void sphere_centres(const double* q, Vec3* centres) const;
};

// ---- The description: the URDF tree and the SRDF ----

enum class UrdfJointType { fixed, revolute, continuous, prismatic };

struct DescribedJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::fixed;
  int parent_link = 0, child_link = 0;  // indices into RobotDescription::links
  RigidTransform origin;                // parent link frame -> joint frame (the URDF <origin>)
  Vec3 axis{{1, 0, 0}};                 // unit, joint frame
  double lower = 0.0, upper = 0.0;      // limits (continuous: -pi, pi; fixed: 0, 0)
  double velocity = 0.0;                // the URDF's velocity limit (0: not given)
  bool movable() const { return type != UrdfJointType::fixed; }
};

struct DescribedSphere {
  Vec3 centre{};  // link frame
  double radius = 0.0;
};

struct DescribedLink {
  std::string name;
  int parent_joint = -1;  // index into RobotDescription::joints; -1 for the root
  std::vector<DescribedSphere> spheres;
};

// An SRDF <group>: its movable joints, resolved from <chain>, <joint>, <link> and nested
// <group> entries, in URDF tree order.
struct RobotGroup {
  std::string name;
  std::vector<std::string> joints;
};

struct RobotDescription {
  std::string name;
  std::string urdf_file, srdf_file;  // where they were read from ("" srdf_file: none)
  // Tree order: the root first, then depth first with children in document order. Every link
  // but the root has one parent joint, and joints[i] is the parent joint of links[i + 1].
  std::vector<DescribedLink> links;
  std::vector<DescribedJoint> joints;
  std::vector<RobotGroup> groups;                   // SRDF order
  std::vector<std::pair<int, int>> disabled_pairs;  // SRDF <disable_collisions>, link indices (a < b)
  std::vector<std::string> warnings;                // SRDF entries skipped (one summary line per file)

  int link_index(const std::string& link_name) const;                 // -1 when absent
  int joint_index(const std::string& joint_name) const;               // -1 when absent
  const RobotGroup* find_group(const std::string& group_name) const;  // nullptr when absent
  std::vector<std::string> movable_joints() const;                    // tree order
};

// Reads a spherized URDF and, when srdf_path (srdf_source) is not empty, its SRDF. Throws
// replan::Error naming the file, the line, the element and the problem: for numbers beyond
// kMaxRobotValue, zero axes, empty or inverted joint limits, links that the tree from the
// root does not reach (cycles), a URDF without movable joints or spheres; in the SRDF for
// missing attributes, duplicate or unknown nested groups and cycles of groups. SRDF entries
// naming links or joints the URDF lacks (a spherized URDF often leaves some out) and
// <disable_collisions> of links without spheres are skipped, with one summary warning.
RobotDescription load_robot_description(const std::string& urdf_path, const std::string& srdf_path);
RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& urdf_source,
                                         const std::string& srdf_xml = "",
                                         const std::string& srdf_source = "");
// Adds an SRDF's groups and disabled pairs to a description (as the functions above do).
void add_srdf_text(RobotDescription& robot, const std::string& xml, const std::string& source);

// The movable joints of `group` in tree order ("" : every movable joint of the robot). Throws
// replan::Error for an unknown group (listing the groups) or one without a movable joint.
std::vector<std::string> group_joints(const RobotDescription& robot, const std::string& group);

// The model of one group: its movable joints are the model's joints; every other movable joint
// is held at held_values[name] (default: 0 clamped into its limits; a value outside the limits
// is clamped, with a warning beyond kJointLimitTolerance) and folded into its body. Entries of
// held_values naming a joint of the group are ignored. Throws replan::Error for an unknown
// group, a group without a movable joint or with more than kMaxArmJoints, held values that
// name no movable joint or are not finite. Runs check_always_colliding_pairs.
RobotModel make_robot_model(const RobotDescription& robot, const std::string& group = "",
                            const std::map<std::string, double>& held_values = {});

// Link pairs of model.self_pairs that collide in every one of 256 configurations sampled
// uniformly within the limits (a fixed seed; double precision): one warning each, naming the
// links and the SRDF entry that would disable the pair.
std::vector<std::string> check_always_colliding_pairs(const RobotModel& model);

// ---- One step, as before ----

// Reads a spherized URDF into the model of every movable joint. Without an SRDF every pair of
// links on different bodies is checked for self collision (links on one body never move
// against each other). Errors as for parse_robot_description.
RobotModel load_urdf(const std::string& path);
RobotModel parse_urdf(const std::string& xml, const std::string& source);

// Removes the SRDF's <disable_collisions> pairs from model.self_pairs; a link the model does
// not have is an error.
void apply_srdf(RobotModel& model, const std::string& path);
void apply_srdf_text(RobotModel& model, const std::string& xml, const std::string& source);

// The model of every movable joint: load_robot_description, then make_robot_model(robot, "").
RobotModel load_robot(const std::string& urdf_path, const std::string& srdf_path);

}  // namespace replan
