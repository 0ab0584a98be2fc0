#pragma once
// A serial robot made of collision spheres, read at run time from a spherized URDF (and an
// SRDF for the allowed self-collision pairs). Fixed joints are folded into the moving body
// they hang from, so the model is a chain of bodies: body 0 is the base (the URDF root),
// movable joint j turns or slides body j+1 about the z axis of its joint frame. Any tree whose
// movable joints form one chain works; fixed branches (hands, fingers) are fine.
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

struct RobotJoint {
  std::string name;
  JointType type = JointType::revolute;
  double lower = 0.0;  // joint limits, rad or m
  double upper = 0.0;
  double velocity = 0.0;  // the URDF's velocity limit, rad/s or m/s (0: not given)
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

struct RobotModel {
  std::string name;
  std::string urdf_file;                        // where it was read from, for messages
  std::vector<RobotJoint> joints;               // movable joints, base to tip
  std::vector<RobotLink> links;                 // every URDF link, in tree order
  std::vector<RobotSphere> spheres;             // grouped by link
  std::vector<std::pair<int, int>> self_pairs;  // link pairs checked against each other

  int dof() const { return static_cast<int>(joints.size()); }
  int bodies() const { return dof() + 1; }
  int link_index(const std::string& link_name) const;  // -1 when absent

  // Double precision forward kinematics: the frame of every body (bodies() entries), and the
  // world centre of every sphere (spheres.size() entries). q holds dof() values.
  void body_frames(const double* q, RigidTransform* frames) const;
  void sphere_centres(const double* q, Vec3* centres) const;
};

// Reads a spherized URDF. Without an SRDF every pair of links on different bodies is checked
// for self collision (links on one body never move against each other). Throws replan::Error
// naming the file, the line, the element and the problem: also for numbers beyond
// kMaxRobotValue, zero axes, empty or inverted joint limits, and links that the tree from the
// root does not reach (cycles).
RobotModel load_urdf(const std::string& path);
RobotModel parse_urdf(const std::string& xml, const std::string& source);

// Removes the SRDF's <disable_collisions> pairs from model.self_pairs.
void apply_srdf(RobotModel& model, const std::string& path);
void apply_srdf_text(RobotModel& model, const std::string& xml, const std::string& source);

// load_urdf, then apply_srdf when srdf_path is not empty.
RobotModel load_robot(const std::string& urdf_path, const std::string& srdf_path);

}  // namespace replan
