// Point-cloud scenes (collision/cloud_scene.hpp): the padding guarantee checked by brute force
// against an independent exact sphere-vs-solid test written here with Eigen (not the
// library's squared_distance), through CAPT too, on random primitives (thin boxes like MBM
// shelves included) and on the MotionBenchMaker scenes; counts, the filter, determinism,
// timings and bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arm_reference.hpp"
#include "replan/collision/capt.hpp"
#include "replan/collision/cloud_scene.hpp"
#include "replan/collision/point_cloud.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/error.hpp"
#include "replan/core/random.hpp"

namespace replan {
namespace {

using Eigen::Vector3d;

Vector3d e(const Vec3& v) { return {v[0], v[1], v[2]}; }

// Distance from p to the solid (0 inside) and, inside, depth below its surface (0 outside).
struct Exact {
  double outside = 0.0, depth = 0.0;
};

Exact exact(const Vec3& p, const BoxObstacle& b) {
  Eigen::Matrix3d rot;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot(r, c) = b.rotation(r, c);
  const Vector3d l = rot.transpose() * (e(p) - e(b.centre)), h = e(b.half_extents);
  const Vector3d q = l.cwiseMax(-h).cwiseMin(h);
  if ((l.cwiseAbs().array() <= h.array()).all()) return {0.0, (h - l.cwiseAbs()).minCoeff()};
  return {(l - q).norm(), 0.0};
}
Exact exact(const Vec3& p, const CylinderObstacle& c) {
  const Vector3d a = e(c.axis).normalized(), v = e(p) - e(c.centre);
  const double t = v.dot(a);
  const Vector3d radial = v - t * a;
  const double rho = radial.norm();
  if (std::abs(t) <= c.half_height && rho <= c.radius)
    return {0.0, std::min(c.half_height - std::abs(t), c.radius - rho)};
  const Vector3d q = std::clamp(t, -c.half_height, c.half_height) * a +
                     (rho > c.radius ? (c.radius / rho) * radial : radial);
  return {(v - q).norm(), 0.0};
}
Exact exact(const Vec3& p, const SphereObstacle& s) {
  const double d = (e(p) - e(s.centre)).norm();
  return {std::max(0.0, d - s.radius), std::max(0.0, s.radius - d)};
}
Exact exact(const Vec3& p, const CapsuleObstacle& c) {
  const Vector3d a = e(c.a), ab = e(c.b) - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((e(p) - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  const double d = (e(p) - (a + t * ab)).norm();
  return {std::max(0.0, d - c.radius), std::max(0.0, c.radius - d)};
}

// Does the sphere touch a primitive's surface / its solid?
struct Truth {
  bool surface = false, solid = false;
  double distance = 1e300;  // to the nearest solid
};
template <class O>
void add(Truth& t, const Vec3& c, double r, const O& o) {
  const Exact x = exact(c, o);
  t.solid |= x.outside <= r;
  t.surface |= x.outside > 0 ? x.outside <= r : x.depth <= r;
  t.distance = std::min(t.distance, x.outside);
}
Truth truth(const Scene& s, const Vec3& c, double r) {
  Truth t;
  for (const auto& o : s.boxes) add(t, c, r, o);
  for (const auto& o : s.cylinders) add(t, c, r, o);
  for (const auto& o : s.spheres) add(t, c, r, o);
  for (const auto& o : s.capsules) add(t, c, r, o);
  return t;
}

double nearest(const std::vector<Vec3>& pts, const Vec3& c) {
  double best = 1e300;
  for (const auto& p : pts) best = std::min(best, (e(p) - e(c)).norm());
  return best;
}

Vec3 unit(Rng& rng) {
  while (true) {
    const Vec3 v{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}};
    const double n = norm(v);
    if (n > 0.1 && n <= 1.0) return v * (1.0 / n);
  }
}
Mat3 random_rotation(Rng& rng) {
  const Vec3 u = unit(rng);
  return rotation_from_quaternion(u[0], u[1], u[2], rng.uniform(-1, 1));
}

constexpr double kRMin = 0.01, kRMax = 0.1;  // the robot's sphere radii

struct Tally {
  long queries = 0, surface_touching = 0, solid_touching = 0;
  long missed_surface = 0, missed_solid = 0, capt_missed = 0, far_hits = 0;
  long missed_unpadded = 0;  // surface-touching spheres the bare cloud misses: padding is needed
  double worst_slack = 0.0;  // largest (nearest point - r) / padding over surface-touching spheres
};

// One sphere against a cloud scene: brute force (when `brute`) and CAPT with r + padding.
void judge(const Scene& truth_scene, const CloudScene& cloud, const Capt& capt, const Vec3& c, double r,
           bool brute, bool fill, Tally& k) {
  const Truth t = truth(truth_scene, c, r);
  ++k.queries;
  k.surface_touching += t.surface;
  k.solid_touching += t.solid;
  const float pr = static_cast<float>(r + cloud.padding);
  const bool capt_hit =
      capt.collides(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), pr);
  const bool must = fill ? t.solid : t.surface;
  if (must && !capt_hit) ++k.capt_missed;
  if (!brute) return;
  const double d = nearest(cloud.scene.points, c);
  const bool hit = d <= r + cloud.padding;
  if (t.surface) {
    k.worst_slack = std::max(k.worst_slack, (d - r) / cloud.padding);
    k.missed_unpadded += d > r + cloud.rounding_margin;
  }
  if (t.surface && !hit) ++k.missed_surface;
  if (fill && t.solid && !hit) ++k.missed_solid;
  // Every cloud point lies in a solid: a hit is never farther than r + padding from one.
  if (hit && t.distance > r + cloud.padding + 1e-9) ++k.far_hits;
}

// Random spheres around the scene and spheres touching a random surface point.
void probe(const Scene& s, const CloudScene& cloud, int n, int brute_every, bool fill, Rng& rng, Tally& k) {
  // Robot-sized spheres, and every third one small (the guarantee holds for every r >= 0, and
  // small spheres come nearest the bound: a point on the surface is within the covering
  // radius of a cloud point, not less).
  const Capt capt(cloud.scene.points, cloud.padding, kRMax + cloud.padding);
  Rng surface_rng(rng.next());
  const std::vector<Vec3> surface = sample_scene_surface(s, 0.01, surface_rng);  // random, not the pattern
  Vec3 lo = surface[0], hi = surface[0];
  for (const auto& p : surface)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  for (int i = 0; i < n; ++i) {
    const double r = i % 3 == 0 && !fill ? rng.uniform(0.0, kRMin) : rng.uniform(kRMin, kRMax);
    const bool brute = i % brute_every == 0;
    Vec3 c;
    for (int d = 0; d < 3; ++d) c[d] = rng.uniform(lo[d] - 0.12, hi[d] + 0.12);
    judge(s, cloud, capt, c, r, brute, fill, k);
    // Touching the surface at x: |c - x| = r (a hair less, for rounding).
    const Vec3& x = surface[static_cast<std::size_t>(rng.next() % surface.size())];
    judge(s, cloud, capt, x + unit(rng) * (r * (1 - 1e-9)), r, brute, fill, k);
  }
}

Scene random_primitive(int kind, Rng& rng) {
  Scene s;
  const Vec3 centre{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)}};
  switch (kind) {
    case 0: {  // boxes, one in three a thin shelf (1-2 cm thick)
      BoxObstacle b{centre,
                    random_rotation(rng),
                    {{rng.uniform(0.005, 0.15), rng.uniform(0.005, 0.15), rng.uniform(0.005, 0.15)}}};
      if (rng.next() % 3 == 0) b.half_extents[static_cast<int>(rng.next() % 3)] = rng.uniform(0.005, 0.01);
      s.boxes.push_back(b);
      break;
    }
    case 1:
      s.cylinders.push_back({centre, unit(rng), rng.uniform(0.005, 0.15), rng.uniform(0.005, 0.12)});
      break;
    case 2:
      s.spheres.push_back({centre, rng.uniform(0.005, 0.15)});
      break;
    default:
      s.capsules.push_back({centre, centre + unit(rng) * rng.uniform(0.0, 0.2), rng.uniform(0.005, 0.1)});
  }
  return s;
}

TEST(CloudScene, FreeAgainstTheCloudIsFreeAgainstEveryPrimitiveKind) {
  const char* names[] = {"box", "cylinder", "sphere", "capsule"};
  for (int kind = 0; kind < 4; ++kind) {
    Rng rng(derive_seed(91, static_cast<std::uint64_t>(kind)));
    Tally plain, filled, filtered;
    for (int rep = 0; rep < 18; ++rep) {
      const Scene s = random_primitive(kind, rng);
      CloudSceneParams p;
      p.spacing = rng.uniform(0.012, 0.04);
      const int mode = rep % 3;  // plain, filtered, filled
      if (mode == 1) p.filter_spacing = p.spacing * rng.uniform(0.3, 1.2);
      if (mode == 2) p.fill_radius = kRMin;
      const CloudScene cloud = make_cloud_scene(s, p);
      ASSERT_GT(cloud.kept_points, 0u);
      EXPECT_LE(cloud.covering_radius, p.spacing / std::sqrt(2.0) + 1e-12) << names[kind];
      EXPECT_NEAR(cloud.padding, cloud.covering_radius + p.filter_spacing + cloud.rounding_margin, 1e-15);
      probe(s, cloud, 300, 1, mode == 2, rng, mode == 0 ? plain : mode == 1 ? filtered : filled);
    }
    for (const Tally* k : {&plain, &filtered, &filled}) {
      EXPECT_EQ(k->missed_surface, 0) << names[kind];
      EXPECT_EQ(k->missed_solid, 0) << names[kind];
      EXPECT_EQ(k->capt_missed, 0) << names[kind];
      EXPECT_EQ(k->far_hits, 0) << names[kind];
      EXPECT_GT(k->surface_touching, 1000) << names[kind];
    }
    // Without the padding the cloud misses contacts (the test can fail), and some contacts
    // come near the padding: it is not much larger than needed.
    EXPECT_GT(plain.missed_unpadded, 0) << names[kind];
    EXPECT_GT(plain.worst_slack, 0.75) << names[kind];
    std::printf(
        "%s: %ld queries, %ld touch a surface, %ld of them missed without padding; worst slack %.2f "
        "padding\n",
        names[kind], plain.queries, plain.surface_touching, plain.missed_unpadded, plain.worst_slack);
  }
}

// The guarantee's limit: a sphere wholly inside a thick solid is not seen by a surface cloud;
// fill_radius fills the inside so that it is.
TEST(CloudScene, DeepInsideNeedsTheFill) {
  Scene s;
  s.boxes.push_back({{{0.5, 0.0, 0.3}}, rotation_about(Vec3{{0, 0, 1}}, 0.3), {{0.2, 0.15, 0.12}}});
  s.cylinders.push_back({{{-0.4, 0.2, 0.3}}, Vec3{{0, 0, 1}}, 0.2, 0.12});
  s.spheres.push_back({{{0.0, -0.5, 0.4}}, 0.15});
  s.capsules.push_back({{{0.0, 0.5, 0.3}}, {{0.2, 0.6, 0.4}}, 0.11});
  s.boxes.push_back({{{0.0, 0.0, 0.8}}, Mat3{}, {{0.3, 0.2, 0.0075}}});  // a 1.5 cm shelf: no core
  const CloudScene surface = make_cloud_scene(s, {.spacing = 0.02});
  const CloudScene filled = make_cloud_scene(s, {.spacing = 0.02, .fill_radius = kRMin});
  EXPECT_EQ(surface.interior_points, 0u);
  EXPECT_GT(filled.interior_points, 0u);
  EXPECT_EQ(filled.raw_points, surface.raw_points + filled.interior_points);
  EXPECT_NEAR(filled.padding, surface.padding, 1e-6);  // the fill adds points, not padding
  {                                                    // the shelf alone gets no interior points
    Scene shelf;
    shelf.boxes.push_back(s.boxes.back());
    EXPECT_EQ(make_cloud_scene(shelf, {.spacing = 0.02, .fill_radius = kRMin}).interior_points, 0u);
  }
  Rng rng(7);
  long deep = 0, missed_surface_only = 0;
  Tally k;
  const Capt capt(filled.scene.points, kRMin + filled.padding, kRMax + filled.padding);
  for (int i = 0; i < 6000; ++i) {
    const double r = rng.uniform(kRMin, 0.05);
    const Vec3 c{{rng.uniform(-0.7, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(0.0, 0.9)}};
    const Truth t = truth(s, c, r);
    if (t.solid && !t.surface) {
      ++deep;
      missed_surface_only += nearest(surface.scene.points, c) > r + surface.padding;
    }
    judge(s, filled, capt, c, r, i % 2 == 0, true, k);
  }
  EXPECT_GT(deep, 100);
  EXPECT_GT(missed_surface_only, deep / 4);  // the limit is real
  EXPECT_EQ(k.missed_solid, 0);
  EXPECT_EQ(k.capt_missed, 0);
  EXPECT_EQ(k.far_hits, 0);
}

TEST(CloudScene, MotionBenchMakerScenes) {
  REPLAN_REQUIRE_SHARED(probe_file, "mbm/panda/box/scene0001.yaml");
  const char* families[] = {"bookshelf_small", "bookshelf_tall",  "bookshelf_thin", "box", "cage",
                            "table_pick",      "table_under_pick"};
  Rng rng(2024);
  for (const char* f : families) {
    const std::string path = test::shared_file(std::string("mbm/panda/") + f + "/scene0001.yaml");
    ASSERT_FALSE(path.empty()) << f;
    const Scene s = load_moveit_scene(path);
    const CloudSceneParams configs[] = {{.spacing = 0.02},
                                        {.points_per_object = 3000, .filter_spacing = 0.02},
                                        {.spacing = 0.02, .fill_radius = kRMin}};
    for (const CloudSceneParams& p : configs) {
      const CloudScene cloud = make_cloud_scene(s, p);
      EXPECT_GT(cloud.sample_seconds, 0.0);
      EXPECT_GT(cloud.filter_seconds, 0.0);
      EXPECT_LE(cloud.padding, cloud.max_spacing / std::sqrt(2.0) + p.filter_spacing + 1e-5) << f;
      Tally k;
      probe(s, cloud, 1000, 25, p.fill_radius > 0, rng, k);
      EXPECT_EQ(k.missed_surface, 0) << f;
      EXPECT_EQ(k.missed_solid, 0) << f;
      EXPECT_EQ(k.capt_missed, 0) << f;
      EXPECT_EQ(k.far_hits, 0) << f;
      EXPECT_GE(k.surface_touching, 1000) << f;
    }
  }
}

TEST(CloudScene, PointsPerObjectFilterAndDeterminism) {
  Scene s;
  s.boxes.push_back({{{0.5, 0, 0.2}}, rotation_about(Vec3{{0, 1, 0}}, 0.4), {{0.4, 0.25, 0.01}}});
  s.cylinders.push_back({{{0, 0.5, 0.3}}, Vec3{{0, 0, 1}}, 0.06, 0.03});
  s.spheres.push_back({{{-0.5, 0, 0.3}}, 0.1});
  s.capsules.push_back({{{0, -0.5, 0.3}}, {{0.3, -0.5, 0.4}}, 0.05});
  const double n = 10000;
  std::size_t total = 0;
  for (int kind = 0; kind < 4; ++kind) {  // each primitive alone
    Scene one;
    if (kind == 0) one.boxes = s.boxes;
    if (kind == 1) one.cylinders = s.cylinders;
    if (kind == 2) one.spheres = s.spheres;
    if (kind == 3) one.capsules = s.capsules;
    const CloudScene c = make_cloud_scene(one, {.points_per_object = n});
    EXPECT_GE(static_cast<double>(c.raw_points), 0.9 * n) << kind;
    EXPECT_LE(static_cast<double>(c.raw_points), 1.5 * n) << kind;
    total += c.raw_points;
  }
  const CloudScene all = make_cloud_scene(s, {.points_per_object = n});
  EXPECT_EQ(all.raw_points, total);
  EXPECT_EQ(all.kept_points, all.raw_points);
  EXPECT_LT(all.min_spacing, all.max_spacing);  // spacing per object: a small cylinder gets a fine one

  // Same input, same cloud.
  const CloudScene again = make_cloud_scene(s, {.points_per_object = n});
  ASSERT_EQ(again.scene.points.size(), all.scene.points.size());
  for (std::size_t i = 0; i < all.scene.points.size(); ++i)
    ASSERT_EQ(again.scene.points[i], all.scene.points[i]);
  EXPECT_EQ(again.padding, all.padding);

  // The filter: kept points at least filter_spacing apart, every raw point within it of one.
  const CloudScene raw = make_cloud_scene(s, {.spacing = 0.01});
  const CloudScene thin = make_cloud_scene(s, {.spacing = 0.01, .filter_spacing = 0.025});
  EXPECT_EQ(thin.raw_points, raw.raw_points);
  EXPECT_LT(thin.kept_points, raw.kept_points / 3);
  EXPECT_NEAR(thin.padding - raw.padding, 0.025, 1e-6);
  const auto& kept = thin.scene.points;
  double closest = 1e300;
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = i + 1; j < kept.size(); ++j) closest = std::min(closest, distance(kept[i], kept[j]));
  EXPECT_GE(closest, 0.025);
  double farthest = 0;
  for (const auto& p : raw.scene.points) farthest = std::max(farthest, nearest(kept, p));
  EXPECT_LT(farthest, 0.025);
}

TEST(CloudScene, EmptySceneAndBadInput) {
  const CloudScene empty = make_cloud_scene(Scene{}, {});
  EXPECT_EQ(empty.kept_points, 0u);
  EXPECT_TRUE(empty.scene.points.empty());
  EXPECT_EQ(empty.scene.primitive_count(), 0u);
  Scene s;
  s.spheres.push_back({{{0, 0, 0}}, 0.1});
  EXPECT_THROW(make_cloud_scene(s, {.spacing = 0.0}), Error);
  EXPECT_THROW(make_cloud_scene(s, {.spacing = -1.0}), Error);
  EXPECT_THROW(make_cloud_scene(s, {.spacing = std::nan("")}), Error);
  EXPECT_THROW(make_cloud_scene(s, {.spacing = 0.02, .filter_spacing = -0.1}), Error);
  EXPECT_THROW(make_cloud_scene(s, {.spacing = 0.02, .fill_radius = -0.1}), Error);
  EXPECT_THROW(make_cloud_scene(s, {.spacing = 1e-7}), Error);  // billions of points
  try {
    make_cloud_scene(s, {.spacing = 0.0});
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("'spacing'"), std::string::npos) << err.what();
  }
  Scene bad;
  bad.boxes.push_back({{{0, 0, 0}}, Mat3{}, {{0.1, -0.2, 0.1}}});
  EXPECT_THROW(make_cloud_scene(bad, {}), Error);
  // The scene's own points come through: radius 0 is the point itself.
  Scene pts;
  pts.points = {Vec3{{0.1, 0.2, 0.3}}, Vec3{{0.4, 0.5, 0.6}}};
  const CloudScene c = make_cloud_scene(pts, {});
  EXPECT_EQ(c.scene.points, pts.points);
  EXPECT_LT(c.padding, 1e-5);
}

// A 0.7 x 0.7 x 1000 m box took more than 3 GB: the estimate from the area (and, with the
// fill, the volume) refuses it before anything is sampled, naming the primitive.
TEST(CloudScene, HugePrimitivesAreRefusedBeforeSampling) {
  EXPECT_LE(kMaxCloudPoints, 5e6) << "5e6 points of 24 bytes, a few copies, stay under 1 GB";
  Scene s;
  s.spheres.push_back({{{0, 0, 1}}, 0.1});
  s.boxes.push_back({{{0.55, 0, 0}}, Mat3{}, {{0.35, 0.35, 500}}});
  const CloudSceneParams params[] = {{.spacing = 0.02},
                                     {.spacing = 0.025},
                                     {.spacing = 0.05, .fill_radius = 0.02},
                                     {.points_per_object = 1e7}};
  for (const CloudSceneParams& p : params) {
    try {
      (void)make_cloud_scene(s, p);
      ADD_FAILURE() << "accepted spacing " << p.spacing;
    } catch (const Error& err) {
      const std::string m = err.what();
      EXPECT_NE(m.find("cloud scene: these parameters give about "), std::string::npos) << m;
      // (With points per object, every primitive gets as many.)
      if (p.points_per_object == 0) {
        EXPECT_NE(m.find("(box 0 alone about "), std::string::npos) << m;
      }
      EXPECT_NE(m.find("more than 5e+06"), std::string::npos) << m;
    }
  }
  // A tenth of the box (100 m) samples, with fewer points than the bound.
  s.boxes[0].half_extents[2] = 50;
  const CloudScene c = make_cloud_scene(s, {.spacing = 0.05});
  EXPECT_GT(c.raw_points, 100000u);
  EXPECT_LT(static_cast<double>(c.raw_points), kMaxCloudPoints);
}

}  // namespace
}  // namespace replan
