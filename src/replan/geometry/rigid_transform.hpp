#pragma once
// 3D rotations and rigid transforms in double precision, for building robot models and scenes
// (the hot paths use the float copies the checkers compile from these).
#include <array>
#include <cmath>

#include "replan/geometry/vec.hpp"

namespace replan {

using Vec3 = Vec<3>;

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// Row-major 3x3 matrix.
struct Mat3 {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double operator()(int r, int c) const { return m[static_cast<std::size_t>(3 * r + c)]; }
  double& operator()(int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; }
  Vec3 column(int c) const { return Vec3{{(*this)(0, c), (*this)(1, c), (*this)(2, c)}}; }
};

inline Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return r;
}
inline Vec3 operator*(const Mat3& a, const Vec3& v) {
  return Vec3{{a(0, 0) * v[0] + a(0, 1) * v[1] + a(0, 2) * v[2],
               a(1, 0) * v[0] + a(1, 1) * v[1] + a(1, 2) * v[2],
               a(2, 0) * v[0] + a(2, 1) * v[1] + a(2, 2) * v[2]}};
}
inline Mat3 transpose(const Mat3& a) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(j, i);
  return r;
}

// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Mat3 rotation_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 r;
  r.m = {cy * cp,
         cy * sp * sr - sy * cr,
         cy * sp * cr + sy * sr,  //
         sy * cp,
         sy * sp * sr + cy * cr,
         sy * sp * cr - cy * sr,  //
         -sp,
         cp * sr,
         cp * cr};
  return r;
}

// Unit quaternion (x, y, z, w) to rotation; the quaternion is normalised first.
inline Mat3 rotation_from_quaternion(double x, double y, double z, double w) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n, y /= n, z /= n, w /= n;
  Mat3 r;
  r.m = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),  //
         2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),  //
         2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
  return r;
}

// Rotation about a unit axis by angle (Rodrigues).
inline Mat3 rotation_about(const Vec3& u, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  Mat3 r;
  r.m = {t * u[0] * u[0] + c,        t * u[0] * u[1] - s * u[2], t * u[0] * u[2] + s * u[1],
         t * u[0] * u[1] + s * u[2], t * u[1] * u[1] + c,        t * u[1] * u[2] - s * u[0],
         t * u[0] * u[2] - s * u[1], t * u[1] * u[2] + s * u[0], t * u[2] * u[2] + c};
  return r;
}

// A rotation whose third column is the unit vector z_axis (any such rotation).
inline Mat3 rotation_with_z_axis(const Vec3& z_axis) {
  if (squared_distance(z_axis, Vec3{{0, 0, 1}}) < 1e-24) return Mat3{};  // keep z joints' frames as they are
  const Vec3 helper = std::abs(z_axis[0]) < 0.9 ? Vec3{{1, 0, 0}} : Vec3{{0, 1, 0}};
  Vec3 x = cross(helper, z_axis);
  x *= 1.0 / norm(x);
  const Vec3 y = cross(z_axis, x);
  Mat3 r;
  r.m = {x[0], y[0], z_axis[0], x[1], y[1], z_axis[1], x[2], y[2], z_axis[2]};
  return r;
}

// x -> R x + t.
struct RigidTransform {
  Mat3 rotation;
  Vec3 translation{};
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

inline RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
  return RigidTransform{a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

}  // namespace replan
