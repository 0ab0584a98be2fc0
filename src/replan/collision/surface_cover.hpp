#pragma once
// Deterministic point coverings of obstacle primitives, with a proven covering radius: every
// point of the covered set lies within the returned radius of an emitted point. Random
// sampling gives no such bound; these patterns do, so a point cloud made of them can stand in
// for the primitives with a known sphere padding (collision/cloud_scene.hpp).
//
// Surfaces: box faces are one lattice per box (every lattice node on the boundary, so edges
// and corners are included and shared); cylinder sides are rings including both rims, caps
// are concentric rings; spheres and capsule ends are latitude rings with enough points per
// ring. Radii come from exact distance identities on each pattern, e.g. on a sphere
// |P - Q|^2 = 4R^2 sin^2((th - th_i)/2) + 4R^2 sin(th) sin(th_i) sin^2(dphi/2), bounded over
// the band each ring answers for; rounding (about 1e-15 m) is left to the caller's epsilon.
//
// Cores: the points of a solid deeper than `depth` below its surface, covered by points
// inside the solid (a lattice, layered disks, concentric shells); nothing when no point is
// that deep (e.g. a 2 cm shelf and depth 1 cm).
#include <vector>

#include "replan/collision/primitives.hpp"

namespace replan {

// Append a covering of the primitive's surface with points at most about `spacing` apart
// (spacing > 0) to `out`; return its covering radius (<= about spacing / sqrt(2)).
double cover_surface(const BoxObstacle& b, double spacing, std::vector<Vec3>& out);
double cover_surface(const CylinderObstacle& c, double spacing, std::vector<Vec3>& out);
double cover_surface(const SphereObstacle& s, double spacing, std::vector<Vec3>& out);
double cover_surface(const CapsuleObstacle& c, double spacing, std::vector<Vec3>& out);

// Append points inside the solid covering {x : the ball of radius depth around x lies in the
// solid} with about `spacing` between points; return the covering radius (0 when that set is
// empty and nothing was appended).
double cover_core(const BoxObstacle& b, double depth, double spacing, std::vector<Vec3>& out);
double cover_core(const CylinderObstacle& c, double depth, double spacing, std::vector<Vec3>& out);
double cover_core(const SphereObstacle& s, double depth, double spacing, std::vector<Vec3>& out);
double cover_core(const CapsuleObstacle& c, double depth, double spacing, std::vector<Vec3>& out);

double surface_area(const BoxObstacle& b);
double surface_area(const CylinderObstacle& c);
double surface_area(const SphereObstacle& s);
double surface_area(const CapsuleObstacle& c);

}  // namespace replan
