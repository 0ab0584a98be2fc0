#pragma once
// A RobotModel compiled for SIMD blocks: float copies of the joint frames and spheres, and
// forward kinematics of W configurations at once (joint-major: one vector per joint).
#include <cstdint>
#include <vector>

#include "replan/robots/robot_model.hpp"
#include "replan/robots/simd.hpp"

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
  std::vector<Link> links;    // only links with spheres
  std::vector<Sphere> spheres;
  std::vector<std::pair<int, int>> self_pairs;  // indices into links
  std::vector<double> lower, upper;             // joint limits
  double min_radius = 0.0, max_radius = 0.0;    // over the inflated spheres
};

template <int W>
struct ConfigBlock {
  simd::F<W> q[kMaxArmJoints];  // q[j][lane]
};

template <int W>
struct BodyFrames {
  simd::F<W> r[kMaxArmJoints + 1][9];
  simd::F<W> p[kMaxArmJoints + 1][3];
};

// Frames of bodies 1..dof for every lane (body 0 is the base: identity).
template <int W>
inline void forward_kinematics(const SphereRobot& robot, const ConfigBlock<W>& q, BodyFrames<W>& f) {
  using F = simd::F<W>;
  for (int j = 0; j < robot.dof; ++j) {
    const SphereRobot::Joint& jt = robot.joints[static_cast<std::size_t>(j)];
    F* r = f.r[j + 1];
    F* p = f.p[j + 1];
    if (j == 0) {
      for (int k = 0; k < 9; ++k) r[k] = simd::broadcast<W>(jt.r[k]);
      for (int k = 0; k < 3; ++k) p[k] = simd::broadcast<W>(jt.t[k]);
    } else if (jt.permutation && !jt.prismatic) {
      // r = parent * r0 * Rz(q), with r0's columns picked from the parent's: 18 operations.
      const F* pr = f.r[j];
      const F* pp = f.p[j];
      F s, c;
      simd::sincos<W>(q.q[j], s, c);
      const F c0 = c * jt.sign[0], s0 = s * jt.sign[0], c1 = c * jt.sign[1], s1 = s * jt.sign[1];
      for (int a = 0; a < 3; ++a) {
        const F x = pr[3 * a + jt.perm[0]], y = pr[3 * a + jt.perm[1]];
        p[a] = pp[a] + pr[3 * a] * jt.t[0] + pr[3 * a + 1] * jt.t[1] + pr[3 * a + 2] * jt.t[2];
        r[3 * a] = x * c0 + y * s1;
        r[3 * a + 1] = y * c1 - x * s0;
        r[3 * a + 2] = jt.sign[2] > 0 ? pr[3 * a + jt.perm[2]] : -pr[3 * a + jt.perm[2]];
      }
      continue;
    } else {
      const F* pr = f.r[j];
      const F* pp = f.p[j];
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b)
          r[3 * a + b] = pr[3 * a] * jt.r[b] + pr[3 * a + 1] * jt.r[3 + b] + pr[3 * a + 2] * jt.r[6 + b];
        p[a] = pp[a] + pr[3 * a] * jt.t[0] + pr[3 * a + 1] * jt.t[1] + pr[3 * a + 2] * jt.t[2];
      }
    }
    if (jt.prismatic) {
      for (int a = 0; a < 3; ++a) p[a] += r[3 * a + 2] * q.q[j];
    } else {
      F s, c;
      simd::sincos<W>(q.q[j], s, c);
      for (int a = 0; a < 3; ++a) {
        const F x = r[3 * a], y = r[3 * a + 1];
        r[3 * a] = x * c + y * s;
        r[3 * a + 1] = y * c - x * s;
      }
    }
  }
}

// World position of a body-frame point for every lane.
template <int W>
inline void body_point(const BodyFrames<W>& f, int body, const float* v, simd::F<W>& x, simd::F<W>& y,
                       simd::F<W>& z) {
  if (body == 0) {
    x = simd::broadcast<W>(v[0]), y = simd::broadcast<W>(v[1]), z = simd::broadcast<W>(v[2]);
    return;
  }
  const simd::F<W>* r = f.r[body];
  const simd::F<W>* p = f.p[body];
  x = p[0] + r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  y = p[1] + r[3] * v[0] + r[4] * v[1] + r[5] * v[2];
  z = p[2] + r[6] * v[0] + r[7] * v[1] + r[8] * v[2];
}

}  // namespace replan

namespace replan {

// World centres of every sphere for every lane (robot.spheres.size() entries each).
template <int W>
inline void sphere_centres(const SphereRobot& robot, const BodyFrames<W>& f, simd::F<W>* x, simd::F<W>* y,
                           simd::F<W>* z) {
  for (const SphereRobot::Link& link : robot.links)
    for (int i = link.first; i < link.first + link.count; ++i) {
      const SphereRobot::Sphere& s = robot.spheres[static_cast<std::size_t>(i)];
      const float v[3] = {s.x, s.y, s.z};
      body_point<W>(f, link.body, v, x[i], y[i], z[i]);
    }
}

}  // namespace replan
