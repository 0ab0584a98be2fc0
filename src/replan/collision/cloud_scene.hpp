#pragma once
// A point-cloud stand-in for a scene of primitives (`replan bench mbm --point-cloud`): each primitive's
// surface covered by a deterministic pattern with a known covering radius
// (collision/surface_cover.hpp), optionally its deep inside too, thinned by the spacing
// filter, plus the sphere padding that makes "free against the cloud" imply "free against the
// primitives":
//
//   For every sphere (c, r), r >= 0: if it touches the SURFACE of a primitive of `truth`, some
//   point of the cloud lies within r + padding of c. With fill_radius > 0 the same holds for
//   every sphere with r >= fill_radius that touches the SOLID (also wholly inside it).
//
// Without the fill, a sphere wholly inside a solid, deeper than r below every face, is not
// seen (nor would a depth camera see it); see docs/arm-collision-checking.md, "Point-cloud scenes", for what
// a planner needs then.
#include <cstddef>

#include "replan/collision/primitives.hpp"

namespace replan {

struct CloudSceneParams {
  double spacing = 0.02;         // surface point spacing, m (points at most this far apart)
  double points_per_object = 0;  // if > 0, overrides spacing per primitive: sqrt(area / this)
  double filter_spacing = 0.0;   // 0 = keep; else filter_point_cloud's min_spacing
  double fill_radius = 0.0;      // > 0: also fill each solid's inside (points inside it, spaced
                                 // so that spheres of radius >= this wholly inside are seen
                                 // without more padding); 0 = surfaces only
};

struct CloudScene {
  Scene scene;           // no primitives, only the filtered cloud (point_radius 0)
  double padding = 0.0;  // m to add to every robot sphere
  std::size_t raw_points = 0, kept_points = 0;
  double sample_seconds = 0.0, filter_seconds = 0.0;
  // Additions: the parts of padding = covering_radius + filter_spacing + rounding margin.
  double covering_radius = 0.0;                 // worst covering radius over primitives, before the filter
  double rounding_margin = 0.0;                 // float storage of the points in CAPT (and double rounding)
  std::size_t interior_points = 0;              // raw points that fill_radius added
  double min_spacing = 0.0, max_spacing = 0.0;  // surface spacing used, over primitives
};

// The most points a cloud scene may sample: 5e6 points of 24 bytes are 120 MB, a few copies
// (raw, filtered, the scene, CAPT's float copy) stay well under 1 GB. (CAPT adds about 100-400
// bytes per point; see docs/measurements.md.)
inline constexpr double kMaxCloudPoints = 5e6;

// Throws replan::Error for non-positive or non-finite parameters, negative or non-finite
// primitive sizes, or a cloud of more than kMaxCloudPoints points: estimated from each
// primitive's area (and volume, with fill_radius) before anything is sampled.
CloudScene make_cloud_scene(const Scene& truth, const CloudSceneParams& params);

}  // namespace replan
