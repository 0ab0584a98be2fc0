#pragma once
// Point clouds for CAPT: a filter (minimum spacing, range cull) and a sampler that turns a
// scene's primitives into a surface cloud (what a depth camera would see, minus occlusion).
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/core/random.hpp"

namespace replan {

struct PointCloudFilter {
  double min_spacing = 0.0;  // kept points are at least this far apart (0: keep all)
  Vec3 origin{};             // range is measured from here (the sensor or the robot base)
  double min_range = 0.0;    // points nearer than this are dropped (e.g. the robot itself)
  double max_range = 1e300;  // points farther than this are dropped
};

// Points that pass the range cull, thinned greedily in input order so that no two kept points
// are closer than min_spacing; every dropped point lies within min_spacing of a kept one.
std::vector<Vec3> filter_point_cloud(const std::vector<Vec3>& points, const PointCloudFilter& filter);

// Points on the surfaces of the scene's primitives, about one per spacing^2 of area,
// uniformly at random from rng.
std::vector<Vec3> sample_scene_surface(const Scene& scene, double spacing, Rng& rng);

}  // namespace replan
