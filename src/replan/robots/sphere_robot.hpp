#pragma once
// A RobotModel compiled for SIMD blocks: float copies of the joint frames and spheres. Its
// forward kinematics over W configurations at once is in sphere_robot_simd.hpp.
#include <cstdint>
#include <vector>

#include "replan/robots/robot_model.hpp"

namespace replan {

inline constexpr int kMaxArmJoints = 16;
inline constexpr int kMaxArmSpheres = 256;
inline constexpr int kMaxArmLinks = 64;

// Float rounding in FK and the sphere tests is far below this (tests measure it); every
// float sphere is this much larger than its model sphere, so the float path never reports
// free what double precision reports in collision.
inline constexpr double kFloatMargin = 1e-5;

struct SphereRobot {
  struct Joint {
    float r[9];  // body j -> joint frame rotation (row-major)
    float t[3];
    int parent;  // the body it hangs from (RobotJoint::parent_body)
    bool prismatic;
    // When r is a signed permutation (DH-style frames: every rpy a multiple of pi/2), column
    // b of r is sign[b] times unit vector perm[b]: FK then needs no multiply by r.
    bool permutation;
    int perm[3];
    float sign[3];
  };
  struct Link {
    int body;
    int first, count;  // spheres
    float bc[3], br;   // bounding sphere, body frame (br includes the margin)
  };
  struct Sphere {
    float x, y, z, r;  // body frame; r includes the margin
  };

  explicit SphereRobot(const RobotModel& model, double margin = kFloatMargin);

  int dof = 0;
  std::vector<Joint> joints;
  std::vector<Link> links;  // only links with spheres
  std::vector<Sphere> spheres;
  std::vector<std::pair<int, int>> self_pairs;  // indices into links
  std::vector<double> lower, upper;             // joint limits
  double min_radius = 0.0, max_radius = 0.0;    // over the inflated spheres
};

}  // namespace replan
