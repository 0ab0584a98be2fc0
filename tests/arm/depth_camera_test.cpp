// The simulated depth camera: points lie on the surfaces they hit (checked with the exact
// distances of collision/primitives.hpp and by stepping back along the ray), counts match the
// pinhole projection, occlusion, range culling, noise statistics and determinism, field
// validation, the two filters, and first hits against an independent ray march.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "replan/arm/depth_camera.hpp"
#include "replan/core/error.hpp"

namespace replan {
namespace {

const Vec3 kOrigin{{0, 0, 0}};

// A camera at the origin looking along +x with z up: pixel (col, row) has the ray
// (1, -(col + 0.5 - W/2) / f, -(row + 0.5 - H/2) / f), f = (H/2) / tan(fov_y/2).
DepthCameraParams along_x(int w, int h, double fov) {
  DepthCameraParams p;
  p.position = kOrigin;
  p.target = Vec3{{1, 0, 0}};
  p.up = Vec3{{0, 0, 1}};
  p.fov_y = fov;
  p.width = w;
  p.height = h;
  p.min_range = 0.01;
  p.max_range = 10.0;
  return p;
}

struct Robot {
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

std::vector<Vec3> capture(const DepthCamera& cam, const Scene& scene, const Robot& robot = {},
                          std::uint64_t seed = 1) {
  Rng rng(seed);
  std::vector<Vec3> pts;
  cam.capture(scene, robot.centres.data(), robot.radii.data(), robot.centres.size(), rng, pts);
  return pts;
}

// Every solid the camera should see, as distance functions from primitives.hpp.
std::vector<std::function<double(const Vec3&)>> solids(const Scene& s, const Robot& robot) {
  std::vector<std::function<double(const Vec3&)>> f;
  for (const auto& o : s.spheres) f.push_back([o](const Vec3& p) { return squared_distance(p, o); });
  for (const auto& o : s.capsules) f.push_back([o](const Vec3& p) { return squared_distance(p, o); });
  for (const auto& o : s.cylinders) f.push_back([o](const Vec3& p) { return squared_distance(p, o); });
  for (const auto& o : s.boxes) f.push_back([o](const Vec3& p) { return squared_distance(p, o); });
  for (std::size_t i = 0; i < robot.centres.size(); ++i) {
    const SphereObstacle o{robot.centres[i], robot.radii[i]};
    f.push_back([o](const Vec3& p) { return squared_distance(p, o); });
  }
  return f;
}

double min_distance(const Vec3& p, const std::vector<std::function<double(const Vec3&)>>& f) {
  double best = INFINITY;
  for (const auto& g : f) best = std::min(best, std::sqrt(g(p)));
  return best;
}

// p is on a surface, and just before it along the ray from o nothing is solid: a first hit.
void expect_first_surface_hit(const Vec3& o, const Vec3& p,
                              const std::vector<std::function<double(const Vec3&)>>& f) {
  EXPECT_LT(min_distance(p, f), 1e-9) << "point off every surface";
  const Vec3 d = (p - o) * (1.0 / distance(p, o));
  EXPECT_GT(min_distance(p - 1e-6 * d, f), 0.0) << "point inside a solid (not the first hit)";
}

Vec3 random_in(Rng& rng, double lo, double hi) {
  return Vec3{{rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)}};
}
Vec3 random_unit(Rng& rng) {
  for (;;) {
    const Vec3 v = random_in(rng, -1, 1);
    const double n = norm(v);
    if (n > 0.1 && n <= 1.0) return v * (1.0 / n);
  }
}

// Two of each primitive in [-0.8, 0.8]^3, random sizes and orientations, and a few robot spheres.
void random_scene(Rng& rng, Scene& s, Robot& robot) {
  for (int i = 0; i < 2; ++i) {
    s.spheres.push_back({random_in(rng, -0.8, 0.8), rng.uniform(0.05, 0.3)});
    const Vec3 a = random_in(rng, -0.8, 0.8);
    s.capsules.push_back({a, a + rng.uniform(0.05, 0.5) * random_unit(rng), rng.uniform(0.03, 0.15)});
    s.cylinders.push_back(
        {random_in(rng, -0.8, 0.8), random_unit(rng), rng.uniform(0.05, 0.3), rng.uniform(0.03, 0.2)});
    s.boxes.push_back({random_in(rng, -0.8, 0.8),
                       rotation_from_rpy(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)),
                       Vec3{{rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3)}}});
  }
  for (int i = 0; i < 5; ++i) {
    robot.centres.push_back(random_in(rng, -0.6, 0.6));
    robot.radii.push_back(rng.uniform(0.03, 0.1));
  }
}

TEST(DepthCamera, PointsLieOnTheSurfacesTheyHit) {
  Rng rng(7);
  std::size_t total = 0;
  for (int trial = 0; trial < 6; ++trial) {
    Scene scene;
    Robot robot;
    random_scene(rng, scene, robot);
    DepthCameraParams p;
    p.position = 2.5 * random_unit(rng);
    p.target = Vec3{{0, 0, 0}};
    p.width = 80, p.height = 60;
    const DepthCamera cam(p);
    const auto f = solids(scene, robot);
    ASSERT_GT(min_distance(p.position, f), p.min_range);
    const auto pts = capture(cam, scene, robot);
    EXPECT_GT(pts.size(), 100u);
    total += pts.size();
    for (const Vec3& q : pts) {
      expect_first_surface_hit(p.position, q, f);
      EXPECT_GE(distance(q, p.position), p.min_range);
      EXPECT_LE(distance(q, p.position), p.max_range);
    }
  }
  EXPECT_GT(total, 1000u);
}

TEST(DepthCamera, WallOfBoxesSeenHeadOnGivesTheProjectedPixelCount) {
  const int W = 64, H = 48;
  const double fov = 0.8, D = 2.0, hx = 1e-3;
  const DepthCamera cam(along_x(W, H, fov));
  Scene scene;
  double area = 0;
  for (double y : {-0.4, 0.0, 0.4})
    for (double z : {-0.15, 0.15}) {
      scene.boxes.push_back({Vec3{{D, y + 0.013, z + 0.007}}, Mat3{}, Vec3{{hx, 0.15, 0.1}}});
      area += 0.3 * 0.2;
    }
  // Expected: pixels whose ray meets a box face; no ray may pass within the slab's depth of
  // an edge (then front and back faces would disagree and the count would be ambiguous).
  const double f = 0.5 * H / std::tan(0.5 * fov);
  int expected = 0;
  for (int row = 0; row < H; ++row)
    for (int col = 0; col < W; ++col) {
      const double u = (col + 0.5 - 0.5 * W) / f, v = (row + 0.5 - 0.5 * H) / f;
      const auto inside = [&](double x) {
        for (const BoxObstacle& b : scene.boxes)
          if (std::abs(-x * u - b.centre[1]) <= b.half_extents[1] &&
              std::abs(-x * v - b.centre[2]) <= b.half_extents[2])
            return true;
        return false;
      };
      ASSERT_EQ(inside(D - hx), inside(D + hx)) << "ambiguous pixel " << col << "," << row;
      expected += inside(D - hx);
    }
  const auto pts = capture(cam, scene);
  EXPECT_EQ(static_cast<int>(pts.size()), expected);
  // Each point covers one pixel's footprint (D/f)^2 on the wall.
  const double footprint = (D / f) * (D / f);
  EXPECT_NEAR(static_cast<double>(pts.size()) * footprint, area, 0.15 * area);
  for (const Vec3& q : pts) EXPECT_NEAR(q[0], D - hx, 1e-12) << "a point not on a front face";
}

TEST(DepthCamera, SphereBehindABoxIsHidden) {
  const DepthCamera cam(along_x(64, 48, 0.8));
  const SphereObstacle ball{Vec3{{2.5, 0.05, 0.0}}, 0.2};
  Scene open;
  open.spheres.push_back(ball);
  const auto seen = capture(cam, open);
  ASSERT_GT(seen.size(), 50u);  // visible on its own
  for (const Vec3& q : seen) EXPECT_LT(std::sqrt(squared_distance(q, ball)), 1e-9);

  Scene hidden = open;
  const BoxObstacle wall{Vec3{{1.5, 0, 0}}, Mat3{}, Vec3{{0.05, 0.3, 0.3}}};
  hidden.boxes.push_back(wall);
  const auto pts = capture(cam, hidden);
  ASSERT_GT(pts.size(), 50u);
  for (const Vec3& q : pts) {
    EXPECT_LT(std::sqrt(squared_distance(q, wall)), 1e-9);
    EXPECT_GT(std::sqrt(squared_distance(q, ball)), 0.5);
  }
}

TEST(DepthCamera, RobotSpheresOccludeAndTheSelfFilterRemovesThem) {
  const DepthCamera cam(along_x(80, 60, 0.8));
  Scene scene;
  const BoxObstacle obstacle{Vec3{{2.5, 0, 0}}, rotation_from_rpy(0.1, 0.2, 0.3), Vec3{{0.1, 0.5, 0.4}}};
  scene.boxes.push_back(obstacle);
  Robot robot;  // a vertical chain of spheres in front of the obstacle, as an arm would be
  for (int i = 0; i < 8; ++i) {
    robot.centres.push_back(Vec3{{1.5, 0.1, -0.4 + 0.1 * i}});
    robot.radii.push_back(0.06);
  }
  const auto alone = capture(cam, scene);
  const auto pts = capture(cam, scene, robot);
  const auto f = solids(scene, robot);
  std::size_t on_robot = 0, on_obstacle = 0;
  for (const Vec3& q : pts) {
    expect_first_surface_hit(kOrigin, q, f);
    if (std::sqrt(squared_distance(q, obstacle)) < 1e-9)
      ++on_obstacle;
    else
      ++on_robot;
  }
  EXPECT_GT(on_robot, 50u) << "the camera sees the robot";
  EXPECT_LT(on_obstacle + 50, alone.size()) << "the robot hides part of the obstacle";
  EXPECT_EQ(on_robot + on_obstacle, pts.size());

  std::vector<Vec3> filtered = pts;
  const double margin = 0.01;
  remove_points_near_spheres(filtered, robot.centres.data(), robot.radii.data(), robot.centres.size(),
                             margin);
  EXPECT_EQ(filtered.size(), on_obstacle);
  for (const Vec3& q : filtered)
    for (std::size_t i = 0; i < robot.centres.size(); ++i)
      EXPECT_GT(distance(q, robot.centres[i]), robot.radii[i] + margin);
}

TEST(DepthCamera, NoiseIsZeroMeanClampedAlongTheRayAndSeeded) {
  DepthCameraParams p = along_x(80, 60, 0.8);
  Scene scene;
  scene.boxes.push_back({Vec3{{2.0, 0, 0}}, Mat3{}, Vec3{{0.05, 2.0, 2.0}}});  // fills the image
  const auto exact = capture(DepthCamera(p), scene);
  ASSERT_EQ(exact.size(), 80u * 60u);
  const double sd = 0.01, clamp = 1.5;
  p.noise_stddev = sd;
  p.noise_clamp = clamp;
  const DepthCamera noisy(p);
  const auto a = capture(noisy, scene, {}, 42);
  ASSERT_EQ(a.size(), exact.size());
  double sum = 0, sum2 = 0, worst = 0;
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // along the same ray, only the range differs
    EXPECT_LT(norm(cross(a[i] * (1 / norm(a[i])), exact[i] * (1 / norm(exact[i])))), 1e-12);
    const double e = norm(a[i]) - norm(exact[i]);
    sum += e, sum2 += e * e;
    worst = std::max(worst, std::abs(e));
    if (std::abs(e) > clamp * sd - 1e-9) ++clamped;
  }
  const double n = static_cast<double>(a.size());
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4 * 0.88 * sd / std::sqrt(n));
  // A standard normal clamped at +-1.5 has standard deviation 0.882 and is clamped 13.4% of the time.
  EXPECT_NEAR(stddev / sd, 0.882, 0.04);
  EXPECT_LE(worst, clamp * sd + 1e-9);
  EXPECT_NEAR(static_cast<double>(clamped) / n, 0.134, 0.03);

  EXPECT_EQ(capture(noisy, scene, {}, 42), a) << "same seed, same cloud";
  EXPECT_NE(capture(noisy, scene, {}, 43), a);
}

TEST(DepthCamera, EveryFieldIsValidated) {
  const auto message = [](const std::function<void(DepthCameraParams&)>& edit) -> std::string {
    DepthCameraParams p;
    edit(p);
    try {
      const DepthCamera cam(p);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message([](DepthCameraParams& p) { p.width = 0; }),
            "depth camera: field 'width' must be a positive integer (got 0)");
  const double nan = std::nan("");
  const std::vector<std::pair<std::string, std::function<void(DepthCameraParams&)>>> cases = {
      {"position", [&](DepthCameraParams& p) { p.position[1] = nan; }},
      {"target", [&](DepthCameraParams& p) { p.target[2] = INFINITY; }},
      {"target", [](DepthCameraParams& p) { p.target = p.position; }},
      {"up", [&](DepthCameraParams& p) { p.up[0] = nan; }},
      {"up", [](DepthCameraParams& p) { p.up = Vec3{}; }},
      {"up", [](DepthCameraParams& p) { p.up = 2.0 * (p.target - p.position); }},
      {"up", [](DepthCameraParams& p) { p.up = -1.0 * (p.target - p.position); }},
      {"fov_y", [](DepthCameraParams& p) { p.fov_y = 0; }},
      {"fov_y", [](DepthCameraParams& p) { p.fov_y = 3.2; }},
      {"fov_y", [&](DepthCameraParams& p) { p.fov_y = nan; }},
      {"width", [](DepthCameraParams& p) { p.width = -3; }},
      {"width", [](DepthCameraParams& p) { p.width = 100000; }},
      {"height", [](DepthCameraParams& p) { p.height = 0; }},
      {"min_range", [](DepthCameraParams& p) { p.min_range = 0; }},
      {"min_range", [&](DepthCameraParams& p) { p.min_range = nan; }},
      {"max_range", [](DepthCameraParams& p) { p.max_range = p.min_range; }},
      {"max_range", [](DepthCameraParams& p) { p.max_range = INFINITY; }},
      {"noise_stddev", [](DepthCameraParams& p) { p.noise_stddev = -0.001; }},
      {"noise_stddev", [&](DepthCameraParams& p) { p.noise_stddev = nan; }},
      {"noise_clamp", [](DepthCameraParams& p) { p.noise_clamp = 0; }},
      {"noise_clamp", [](DepthCameraParams& p) { p.noise_clamp = INFINITY; }},
  };
  for (const auto& [field, edit] : cases) {
    const std::string m = message(edit);
    EXPECT_EQ(m.rfind("depth camera: field '" + field + "' ", 0), 0u) << field << ": " << m;
    EXPECT_NE(m.find("(got "), std::string::npos) << m;
  }
  EXPECT_EQ(message([](DepthCameraParams&) {}), "") << "the defaults are valid";
}

TEST(DepthCamera, RaysThatMissGiveNothing) {
  const DepthCamera cam(along_x(64, 48, 0.8));
  EXPECT_TRUE(capture(cam, Scene{}).empty());
  Scene behind;
  behind.spheres.push_back({Vec3{{-2, 0, 0}}, 0.5});
  behind.boxes.push_back({Vec3{{-1, 0.3, 0}}, Mat3{}, Vec3{{0.2, 0.2, 0.2}}});
  EXPECT_TRUE(capture(cam, behind).empty());
  Scene aside;  // beyond the field of view (half-angles 0.4 vertical, ~0.51 horizontal)
  aside.spheres.push_back({Vec3{{1, 1.5, 0}}, 0.2});
  aside.cylinders.push_back({Vec3{{1, 0, 1.5}}, Vec3{{0, 0, 1}}, 0.2, 0.2});
  aside.capsules.push_back({Vec3{{1, 0, -1.5}}, Vec3{{1.5, 0, -1.6}}, 0.1});
  EXPECT_TRUE(capture(cam, aside).empty());
  Scene points_only;  // the camera ignores a scene's point cloud
  points_only.points.push_back(Vec3{{2, 0, 0}});
  points_only.point_radius = 0.5;
  EXPECT_TRUE(capture(cam, points_only).empty());
}

TEST(DepthCamera, MinAndMaxRangeCull) {
  DepthCameraParams p = along_x(64, 48, 0.8);
  Scene wall;
  wall.boxes.push_back({Vec3{{2.05, 0, 0}}, Mat3{}, Vec3{{0.05, 3.0, 3.0}}});  // front face at x = 2
  p.max_range = 1.99;  // even the centre pixels are at range >= 2
  EXPECT_TRUE(capture(DepthCamera(p), wall).empty());
  p.max_range = 2.2;  // the centre is in range, the corners (range 2/cos) are not
  const auto partial = capture(DepthCamera(p), wall);
  EXPECT_GT(partial.size(), 100u);
  EXPECT_LT(partial.size(), 64u * 48u);
  for (const Vec3& q : partial) EXPECT_LE(norm(q), 2.2);
  p.max_range = 10;
  const auto full = capture(DepthCamera(p), wall);
  EXPECT_EQ(full.size(), 64u * 48u);

  // A surface nearer than min_range gives no point and hides what is behind it.
  p.min_range = 0.05;
  Scene near = wall;
  near.spheres.push_back({Vec3{{0.04, 0, 0}}, 0.02});  // nearest surface at 0.02
  const auto pts = capture(DepthCamera(p), near);
  EXPECT_LT(pts.size() + 100, full.size());
  for (const Vec3& q : pts) EXPECT_NEAR(q[0], 2.0, 1e-12);
  // A camera inside a solid sees nothing.
  Scene inside = wall;
  inside.spheres.push_back({Vec3{{0, 0, 0}}, 0.5});
  EXPECT_TRUE(capture(DepthCamera(p), inside).empty());
}

TEST(DepthCamera, RotatedBoxShowsItsFacingFaces) {
  const DepthCamera cam(along_x(80, 60, 0.8));
  Scene scene;
  const BoxObstacle box{Vec3{{2, 0.1, 0}}, rotation_from_rpy(0.3, 0.5, 0.7), Vec3{{0.3, 0.2, 0.25}}};
  scene.boxes.push_back(box);
  const auto pts = capture(cam, scene);
  ASSERT_GT(pts.size(), 200u);
  std::set<int> faces;
  for (const Vec3& q : pts) {
    // Independent of squared_distance: the local coordinates reach a face exactly.
    const Vec3 l = transpose(box.rotation) * (q - box.centre);
    int face = 0;
    double most = -1;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(l[i]), box.half_extents[i] + 1e-9);
      const double s = std::abs(l[i]) / box.half_extents[i];
      if (s > most) most = s, face = l[i] > 0 ? i + 1 : -(i + 1);
    }
    EXPECT_NEAR(most, 1.0, 1e-9);
    faces.insert(face);
    // the face seen faces the camera
    Vec3 n = box.rotation.column(std::abs(face) - 1);
    if (face < 0) n = -1.0 * n;
    EXPECT_LT(dot(n, q - kOrigin), 0.0);
  }
  EXPECT_EQ(faces.size(), 3u) << "a box turned about all axes shows three faces";
}

TEST(DepthCamera, CylinderFromTheSideAndThroughTheCap) {
  const CylinderObstacle cyl{Vec3{{2, 0, 0}}, Vec3{{0, 0, 1}}, 0.4, 0.3};
  Scene scene;
  scene.cylinders.push_back(cyl);
  const auto rho = [&](const Vec3& q) { return std::hypot(q[0] - cyl.centre[0], q[1] - cyl.centre[1]); };

  const auto side = capture(DepthCamera(along_x(64, 48, 0.8)), scene);
  ASSERT_GT(side.size(), 200u);
  for (const Vec3& q : side) {
    EXPECT_NEAR(rho(q), cyl.radius, 1e-9);
    EXPECT_LE(std::abs(q[2]), cyl.half_height + 1e-12);
    EXPECT_LT(q[0], cyl.centre[0]) << "the near side";
  }

  DepthCameraParams top = along_x(64, 48, 0.8);
  top.position = Vec3{{2, 0, 2}};
  top.target = cyl.centre;
  top.up = Vec3{{1, 0, 0}};
  const auto cap = capture(DepthCamera(top), scene);
  ASSERT_GT(cap.size(), 100u);
  for (const Vec3& q : cap) {
    EXPECT_NEAR(q[2], cyl.half_height, 1e-9);
    EXPECT_LE(rho(q), cyl.radius + 1e-9);
  }

  DepthCameraParams oblique = top;  // sees the cap and the side
  oblique.position = Vec3{{0, 0.2, 1.5}};
  oblique.up = Vec3{{0, 0, 1}};
  std::size_t on_cap = 0, on_side = 0;
  const auto f = solids(scene, {});
  for (const Vec3& q : capture(DepthCamera(oblique), scene)) {
    expect_first_surface_hit(oblique.position, q, f);
    if (std::abs(q[2] - cyl.half_height) < 1e-9)
      ++on_cap;
    else if (std::abs(rho(q) - cyl.radius) < 1e-9)
      ++on_side;
    else
      ADD_FAILURE() << "point neither on the cap nor on the side";
  }
  EXPECT_GT(on_cap, 50u);
  EXPECT_GT(on_side, 50u);
}

// First hit along o + t d by stepping: sphere tracing with the exact distances of
// primitives.hpp, but never a step shorter than `step`; returns the first t found inside a
// solid (so the true first hit lies in [t - step, t]) or -1.
double march(const Vec3& o, const Vec3& d, const std::vector<std::function<double(const Vec3&)>>& f,
             double step, double t_max) {
  for (double t = 0; t <= t_max;) {
    const double dist = min_distance(o + t * d, f);
    if (dist == 0.0) return t;
    t += std::max(dist, step);
  }
  return -1;
}

TEST(DepthCamera, FirstHitsAgreeWithARayMarch) {
  Rng rng(11);
  const double step = 1e-3;
  int rays = 0, hits = 0, skipped = 0;
  for (int trial = 0; trial < 5; ++trial) {
    Scene scene;
    Robot robot;
    random_scene(rng, scene, robot);
    const auto f = solids(scene, robot);
    const Vec3 o = 2.5 * random_unit(rng);
    ASSERT_GT(min_distance(o, f), 0.01);
    for (int r = 0; r < 400; ++r) {
      // A ray towards the scene, as the optical axis of a one-pixel camera.
      const Vec3 aim = random_in(rng, -0.8, 0.8);
      const Vec3 d = (aim - o) * (1.0 / distance(aim, o));
      DepthCameraParams p;
      p.position = o;
      p.target = o + d;
      p.up = std::abs(d[2]) < 0.9 ? Vec3{{0, 0, 1}} : Vec3{{1, 0, 0}};
      p.width = p.height = 1;
      p.fov_y = 0.01;
      p.min_range = 1e-3;
      p.max_range = 6.0;
      const auto pts = capture(DepthCamera(p), scene, robot);
      const double tm = march(o, d, f, step, 6.0);
      ++rays;
      if (tm < 0) {
        if (!pts.empty()) {  // the march stepped over a chord shorter than its step
          ++skipped;
          expect_first_surface_hit(o, pts[0], f);
        }
        continue;
      }
      ++hits;
      ASSERT_EQ(pts.size(), 1u) << "the camera missed a solid the march found at t=" << tm;
      const double tc = distance(pts[0], o);
      EXPECT_LE(tc, tm + 1e-9) << "the camera's hit is behind a point known to be solid";
      if (tm - tc > step + 1e-9) {
        ++skipped;
        expect_first_surface_hit(o, pts[0], f);
      }
    }
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_LE(skipped, rays / 100) << "too many disagreements to be thin grazing chords";
}

TEST(DepthCamera, PixelPitchIsTheCentralPixelsAngle) {
  const DepthCamera cam{DepthCameraParams{}};
  const double f = 60.0 / std::tan(0.5);  // 120 rows, fov_y 1
  EXPECT_NEAR(cam.pixel_pitch(), 2 * std::atan(0.5 / f), 1e-6);
  EXPECT_NEAR(cam.pixel_pitch(), 1.0 / 120, 0.1 / 120);
}

TEST(DepthCamera, CaptureAndFiltersAllocateNothingOnceGrown) {
  Rng srng(3);
  Scene scene;
  Robot robot;
  random_scene(srng, scene, robot);
  DepthCameraParams p;
  p.position = Vec3{{2.5, 0, 0.5}};
  p.target = Vec3{{0, 0, 0}};
  p.noise_stddev = 0.002;
  const DepthCamera cam(p);
  Rng rng(1);
  std::vector<Vec3> pts;
  cam.capture(scene, robot.centres.data(), robot.radii.data(), robot.centres.size(), rng, pts);
  const Vec3* data = pts.data();
  const std::size_t cap = pts.capacity();
  for (int i = 0; i < 3; ++i) {
    cam.capture(scene, robot.centres.data(), robot.radii.data(), robot.centres.size(), rng, pts);
    ASSERT_FALSE(pts.empty());
    remove_points_near_spheres(pts, robot.centres.data(), robot.radii.data(), robot.centres.size(), 0.02);
    remove_points_near_scene(pts, scene, 0.01);
    EXPECT_EQ(pts.data(), data);
    EXPECT_EQ(pts.capacity(), cap);
  }
}

TEST(DepthCamera, FiltersKeepExactlyThePointsOutsideTheMargin) {
  Rng rng(5);
  Scene scene;
  Robot robot;
  random_scene(rng, scene, robot);
  std::vector<Vec3> cloud;
  for (int i = 0; i < 3000; ++i) cloud.push_back(random_in(rng, -1, 1));
  const double margin = 0.03;

  std::vector<Vec3> self = cloud, expect_self;
  for (const Vec3& q : cloud) {
    bool near = false;
    for (std::size_t i = 0; i < robot.centres.size(); ++i)
      near |= distance(q, robot.centres[i]) <= robot.radii[i] + margin;
    if (!near) expect_self.push_back(q);
  }
  remove_points_near_spheres(self, robot.centres.data(), robot.radii.data(), robot.centres.size(), margin);
  EXPECT_EQ(self, expect_self);
  EXPECT_LT(expect_self.size(), cloud.size());

  std::vector<Vec3> known = cloud, expect_known;
  const auto f = solids(scene, {});
  for (const Vec3& q : cloud)
    if (min_distance(q, f) > margin) expect_known.push_back(q);
  remove_points_near_scene(known, scene, margin);
  EXPECT_EQ(known, expect_known);
  EXPECT_LT(expect_known.size(), cloud.size());
  EXPECT_GT(expect_known.size(), 0u);

  EXPECT_THROW(remove_points_near_scene(known, scene, -1), Error);
  EXPECT_THROW(remove_points_near_spheres(self, robot.centres.data(), robot.radii.data(), 1, std::nan("")),
               Error);
}

}  // namespace
}  // namespace replan
