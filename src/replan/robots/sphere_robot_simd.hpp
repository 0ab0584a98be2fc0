#pragma once
// Forward kinematics of W configurations at once (joint-major: one vector per joint), in the
// instruction-set namespace (robots/simd.hpp).
#include "replan/robots/simd.hpp"
#include "replan/robots/sphere_robot.hpp"

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN

template <int W>
struct ConfigBlock {
  simd::F<W> q[kMaxArmJoints];  // q[j][lane]
};

template <int W>
struct BodyFrames {
  simd::F<W> r[kMaxArmJoints + 1][9];
  simd::F<W> p[kMaxArmJoints + 1][3];
};

// Frames of bodies 1..dof for every lane (body 0 is the base: identity). Joint j moves body
// j+1 from its parent body, which comes earlier (a chain, or arms sharing a torso).
template <int W>
inline void forward_kinematics(const SphereRobot& robot, const ConfigBlock<W>& q, BodyFrames<W>& f) {
  using F = simd::F<W>;
  for (int j = 0; j < robot.dof; ++j) {
    const SphereRobot::Joint& jt = robot.joints[static_cast<std::size_t>(j)];
    F* r = f.r[j + 1];
    F* p = f.p[j + 1];
    if (jt.parent == 0) {
      for (int k = 0; k < 9; ++k) r[k] = simd::broadcast<W>(jt.r[k]);
      for (int k = 0; k < 3; ++k) p[k] = simd::broadcast<W>(jt.t[k]);
    } else if (jt.permutation && !jt.prismatic) {
      // r = parent * r0 * Rz(q), with r0's columns picked from the parent's: 18 operations.
      const F* pr = f.r[jt.parent];
      const F* pp = f.p[jt.parent];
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
      const F* pr = f.r[jt.parent];
      const F* pp = f.p[jt.parent];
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

REPLAN_SIMD_NAMESPACE_END
}  // namespace replan
