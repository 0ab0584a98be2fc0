#include "replan/collision/surface_cover.hpp"

#include <algorithm>
#include <cmath>

namespace replan {

namespace {

constexpr double kPi = M_PI;

// Equal intervals of at most `spacing` over a length (0 for a zero length).
int intervals(double length, double spacing) {
  if (!(length > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::ceil(length / spacing)));
}

// Points on a circle of this radius so that neighbours are at most `spacing` apart along it.
int ring_points(double radius, double spacing) {
  if (!(radius > 0.0)) return 1;
  return std::max(1, static_cast<int>(std::ceil(2 * kPi * radius / spacing)));
}

// The i-th of n+1 equally spaced values from -h to h (0 when n == 0).
double lattice(double h, int i, int n) { return n == 0 ? 0.0 : -h + 2 * h * i / n; }

// k points at angles 2 pi l / k on the circle of radius t at local height z.
void ring(const Mat3& frame, const Vec3& origin, double t, double z, int k, std::vector<Vec3>& out) {
  for (int l = 0; l < k; ++l) {
    const double phi = 2 * kPi * l / k;
    out.push_back(frame * Vec3{{t * std::cos(phi), t * std::sin(phi), z}} + origin);
  }
}

// The disk of radius r at local height z: rings at radii t_i = i r / n, ring i answering for
// radii within dt/2 of t_i. A point at radius t, angle off by dphi <= pi / k_i from a ring
// point: |P - Q|^2 = (t - t_i)^2 + 4 t t_i sin^2(dphi / 2). The rim ring (k = ring_points(r))
// is left out when `rim` is false (the caller emits the same ring).
double disk(const Mat3& frame, const Vec3& origin, double r, double z, bool rim, double spacing,
            std::vector<Vec3>& out) {
  const int n = intervals(r, spacing);
  if (n == 0) {
    if (rim) out.push_back(frame * Vec3{{0, 0, z}} + origin);
    return 0.0;
  }
  const double dt = r / n;
  double worst2 = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = i == n ? r : r * i / n;
    const double t_max = std::min(r, t + dt / 2);
    const int k = i == 0 ? 1 : ring_points(t_max, spacing);
    const double s = std::sin(kPi / (2 * k));
    worst2 = std::max(worst2, dt * dt / 4 + 4 * t_max * t * s * s);
    if (i < n || rim) ring(frame, origin, t, z, k, out);
  }
  return std::sqrt(worst2);
}

// Latitude rings on the sphere of radius r about `origin`, polar angle 0..theta_end measured
// from the frame's z axis (negated when z_sign < 0), ring i at theta_i = i dtheta answering for
// polar angles within dtheta/2. With S_i the largest sin over that band and k_i points:
// |P - Q|^2 = 4 r^2 sin^2((th - th_i)/2) + 4 r^2 sin(th) sin(th_i) sin^2(dphi/2)
//           <= 4 r^2 sin^2(dtheta/4) + 4 r^2 S_i sin(th_i) sin^2(pi / (2 k_i)).
// skip_last leaves out the last ring (a capsule's equator, which its side emits identically).
double zone(const Mat3& frame, const Vec3& origin, double r, double theta_end, double z_sign, bool skip_last,
            double spacing, std::vector<Vec3>& out) {
  const int m = intervals(r * theta_end, spacing);
  if (m == 0) {
    out.push_back(origin);
    return 0.0;
  }
  const bool full = theta_end >= kPi;
  const double dth = theta_end / m, q = std::sin(dth / 4);
  double worst2 = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double th = i == m ? theta_end : theta_end * i / m;
    const bool pole = i == 0 || (full && i == m);
    const double lo = std::max(0.0, th - dth / 2), hi = std::min(kPi, th + dth / 2);
    const double band_sin = lo <= kPi / 2 && kPi / 2 <= hi ? 1.0 : std::max(std::sin(lo), std::sin(hi));
    const double sin_th = pole ? 0.0 : std::sin(th);
    const int k = pole ? 1 : ring_points(r * band_sin, spacing);
    const double s = std::sin(kPi / (2 * k));
    worst2 = std::max(worst2, 4 * r * r * (q * q + band_sin * sin_th * s * s));
    if (skip_last && i == m) continue;
    const double z = z_sign * r * (pole ? (i == 0 ? 1.0 : -1.0) : std::cos(th));
    ring(frame, origin, r * sin_th, z, k, out);
  }
  return std::sqrt(worst2);
}

}  // namespace

double cover_surface(const BoxObstacle& b, double spacing, std::vector<Vec3>& out) {
  const Vec3& h = b.half_extents;
  int n[3];
  double step[3];
  for (int d = 0; d < 3; ++d) {
    n[d] = intervals(2 * h[d], spacing);
    step[d] = n[d] == 0 ? 0.0 : 2 * h[d] / n[d];
  }
  // Every lattice node with an index at either end lies on a face.
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j) {
      const bool side = i == 0 || i == n[0] || j == 0 || j == n[1];
      for (int k = 0; k <= n[2]; k += side || n[2] == 0 ? 1 : n[2]) {
        const Vec3 l{{lattice(h[0], i, n[0]), lattice(h[1], j, n[1]), lattice(h[2], k, n[2])}};
        out.push_back(b.rotation * l + b.centre);
      }
    }
  // A face point lies in a cell of its face's lattice: half that cell's diagonal, largest face.
  std::sort(step, step + 3);
  return 0.5 * std::sqrt(step[1] * step[1] + step[2] * step[2]);
}

double cover_surface(const CylinderObstacle& c, double spacing, std::vector<Vec3>& out) {
  const Mat3 frame = rotation_with_z_axis(c.axis);
  const double h = c.half_height, r = c.radius;
  const int nz = intervals(2 * h, spacing), k = ring_points(r, spacing);
  for (int j = 0; j <= nz; ++j) ring(frame, c.centre, r, lattice(h, j, nz), k, out);
  const double dz = nz == 0 ? 0.0 : 2 * h / nz, s = std::sin(kPi / (2 * k));
  double worst = std::sqrt(dz * dz / 4 + 4 * r * r * s * s);
  for (double z : {-h, h}) worst = std::max(worst, disk(frame, c.centre, r, z, false, spacing, out));
  return worst;
}

double cover_surface(const SphereObstacle& s, double spacing, std::vector<Vec3>& out) {
  return zone(Mat3{}, s.centre, s.radius, kPi, 1.0, false, spacing, out);
}

double cover_surface(const CapsuleObstacle& c, double spacing, std::vector<Vec3>& out) {
  const Vec3 ab = c.b - c.a;
  const double len = norm(ab), r = c.radius;
  const Mat3 frame = rotation_with_z_axis(len > 0 ? ab * (1.0 / len) : Vec3{{0, 0, 1}});
  const int n = intervals(len, spacing), k = ring_points(r, spacing);
  for (int j = 0; j <= n; ++j) ring(frame, c.a, r, n == 0 ? 0.0 : len * j / n, k, out);
  const double dz = n == 0 ? 0.0 : len / n, s = std::sin(kPi / (2 * k));
  double worst = std::sqrt(dz * dz / 4 + 4 * r * r * s * s);
  if (r > 0) {  // the end rings are both hemispheres' equators
    worst = std::max(worst, zone(frame, c.b, r, kPi / 2, 1.0, true, spacing, out));
    worst = std::max(worst, zone(frame, c.a, r, kPi / 2, -1.0, true, spacing, out));
  }
  return worst;
}

double cover_core(const BoxObstacle& b, double depth, double spacing, std::vector<Vec3>& out) {
  Vec3 h;
  int n[3];
  double sum2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    h[d] = b.half_extents[d] - depth;
    if (h[d] < 0) return 0.0;
    n[d] = intervals(2 * h[d], spacing);
    const double step = n[d] == 0 ? 0.0 : 2 * h[d] / n[d];
    sum2 += step * step;
  }
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k)
        out.push_back(b.rotation *
                          Vec3{{lattice(h[0], i, n[0]), lattice(h[1], j, n[1]), lattice(h[2], k, n[2])}} +
                      b.centre);
  return 0.5 * std::sqrt(sum2);
}

double cover_core(const CylinderObstacle& c, double depth, double spacing, std::vector<Vec3>& out) {
  const double h = c.half_height - depth, r = c.radius - depth;
  if (h < 0 || r < 0) return 0.0;
  const Mat3 frame = rotation_with_z_axis(c.axis);
  const int nz = intervals(2 * h, spacing);
  double disk_worst = 0.0;
  for (int j = 0; j <= nz; ++j) disk_worst = disk(frame, c.centre, r, lattice(h, j, nz), true, spacing, out);
  const double dz = nz == 0 ? 0.0 : 2 * h / nz;  // layers are planes across the axis: Pythagoras
  return std::sqrt(dz * dz / 4 + disk_worst * disk_worst);
}

double cover_core(const SphereObstacle& s, double depth, double spacing, std::vector<Vec3>& out) {
  const double r = s.radius - depth;
  if (r < 0) return 0.0;
  const int n = intervals(r, spacing);
  out.push_back(s.centre);
  if (n == 0) return 0.0;
  const double dt = r / n;
  double worst = dt / 2;
  // Shell i answers for radii within dt/2 of its own: the radial step, then the shell's cover.
  for (int i = 1; i <= n; ++i)
    worst = std::max(worst,
                     dt / 2 + zone(Mat3{}, s.centre, i == n ? r : r * i / n, kPi, 1.0, false, spacing, out));
  return worst;
}

double cover_core(const CapsuleObstacle& c, double depth, double spacing, std::vector<Vec3>& out) {
  const double r = c.radius - depth;
  if (r < 0) return 0.0;
  const Vec3 ab = c.b - c.a;
  const double len = norm(ab);
  const Mat3 frame = rotation_with_z_axis(len > 0 ? ab * (1.0 / len) : Vec3{{0, 0, 1}});
  const int n = intervals(len, spacing);
  double disk_worst = 0.0;
  for (int j = 0; j <= n; ++j)
    disk_worst = disk(frame, c.a, r, n == 0 ? 0.0 : len * j / n, true, spacing, out);
  const double dz = n == 0 ? 0.0 : len / n;
  double worst = std::sqrt(dz * dz / 4 + disk_worst * disk_worst);
  // Core points nearest an end of the segment lie in that end's ball.
  for (const Vec3& end : {c.a, c.b})
    worst = std::max(worst, cover_core(SphereObstacle{end, r}, 0.0, spacing, out));
  return worst;
}

double surface_area(const BoxObstacle& b) {
  const Vec3& h = b.half_extents;
  return 8 * (h[0] * h[1] + h[0] * h[2] + h[1] * h[2]);
}
double surface_area(const CylinderObstacle& c) {
  return 4 * kPi * c.radius * c.half_height + 2 * kPi * c.radius * c.radius;
}
double surface_area(const SphereObstacle& s) { return 4 * kPi * s.radius * s.radius; }
double surface_area(const CapsuleObstacle& c) {
  return 2 * kPi * c.radius * norm(c.b - c.a) + 4 * kPi * c.radius * c.radius;
}

}  // namespace replan
