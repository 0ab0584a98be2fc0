#pragma once
// A simulated depth camera for the arm's replanning loop: a pinhole camera at a fixed pose casts
// one ray through each pixel centre and reports the nearest surface it meets (exact ray
// intersections with the scene's primitives and the robot's spheres), with optional Gaussian
// range noise. The cloud then goes through the self filter (drop points on the robot) and,
// when wanted, the known-geometry filter (drop points on the table) before CAPT is built.
#include <cstddef>
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/core/random.hpp"

namespace replan {

struct DepthCameraParams {                   // every field validated (finite, ranges), Error names the field
  Vec3 position{{1.5, 0.0, 1.0}};            // camera centre, base frame
  Vec3 target{{0.4, 0.0, 0.3}};              // the optical axis points here
  Vec3 up{{0.0, 0.0, 1.0}};                  // image "up" is this, made orthogonal to the axis
  double fov_y = 1.0;                        // vertical field of view, rad, in (0, pi); pixels are square
  int width = 160, height = 120;             // pixels
  double min_range = 0.05, max_range = 3.0;  // m, along the ray; hits outside are dropped
  double noise_stddev = 0.0;                 // m, Gaussian range noise along the ray
  double noise_clamp = 3.0;  // noise is clamped to +-noise_clamp*stddev (so padding can bound it)
};

class DepthCamera {
 public:
  // Throws replan::Error("depth camera: field 'fov_y' ...") for any invalid field, and when
  // `up` is parallel to the view direction.
  explicit DepthCamera(const DepthCameraParams& p);

  // One frame: every pixel's ray against the scene's primitives (spheres, capsules, cylinders,
  // boxes; exact ray intersections; scene.points are ignored) and the robot's spheres (they
  // occlude, and the camera sees them: the self filter removes those points). The nearest
  // surface along each ray counts; if its measured range (true range plus noise) lies outside
  // [min_range, max_range] the pixel gives no point, so a surface closer than min_range hides
  // what is behind it. A camera inside a solid sees nothing through it. Points come in pixel
  // order (rows top to bottom, columns left to right); `points` is cleared first. Noise draws
  // one Box-Muller pair from rng per two hit pixels, in pixel order (none when stddev is 0), so
  // a seed gives the same cloud. Allocates nothing once `points` has held width*height points.
  void capture(const Scene& scene, const Vec3* robot_centres, const double* robot_radii,
               std::size_t robot_spheres, Rng& rng, std::vector<Vec3>& points) const;

  const DepthCameraParams& params() const { return params_; }
  double pixel_pitch() const {
    return pixel_pitch_;
  }  // angle between neighbouring pixel rays, rad (max over the image)

  // The camera frame (unit, right-handed: right x up = forward) and the focal length in pixels.
  const Vec3& forward() const { return forward_; }
  const Vec3& right() const { return right_; }
  const Vec3& image_up() const { return up_; }
  double focal_pixels() const { return focal_; }

 private:
  DepthCameraParams params_;
  Vec3 forward_{}, right_{}, up_{};
  double focal_ = 0.0;
  double pixel_pitch_ = 0.0;
  std::vector<Vec3> directions_;  // unit ray per pixel, row-major
};

// Cloud processing, in place, allocation-free. Both throw replan::Error for a negative or
// non-finite margin.
// Drop points within radius + margin of any robot sphere (the self filter).
void remove_points_near_spheres(std::vector<Vec3>& points, const Vec3* centres, const double* radii,
                                std::size_t n, double margin);
// Drop points within margin of the scene's primitives (known static geometry such as the
// table); known.points are not used.
void remove_points_near_scene(std::vector<Vec3>& points, const Scene& known, double margin);

}  // namespace replan
