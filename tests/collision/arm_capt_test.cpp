// CAPT against brute force on random and near-contact queries: zero false negatives, and a
// measured false-positive rate. Also the point-cloud filter.
#include <gtest/gtest.h>

#include <cmath>

#include "replan/collision/capt.hpp"
#include "replan/collision/capt_simd.hpp"
#include "replan/collision/cloud_scene.hpp"
#include "replan/collision/point_cloud.hpp"
#include "replan/collision/surface_cover.hpp"
#include "replan/core/error.hpp"
#include "replan/core/random.hpp"
#include "table_scene.hpp"

namespace replan {
namespace {

bool brute(const std::vector<Vec3>& pts, const Vec3& c, double r, double pr) {
  for (const auto& p : pts)
    if (distance(p, c) <= r + pr) return true;
  return false;
}

Vec3 unit(Rng& rng) {
  while (true) {
    const Vec3 v{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}};
    const double n = norm(v);
    if (n > 0.1 && n <= 1.0) return v * (1.0 / n);
  }
}

struct Counts {
  long queries = 0, colliding = 0, false_negative = 0, false_positive = 0;
};

void run(const std::vector<Vec3>& pts, double r_min, double r_max, double pr, Rng& rng, Counts& k) {
  const Capt capt(pts, r_min, r_max, pr, static_cast<int>(1 + rng.next() % 8));
  Vec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  auto check = [&](const Vec3& c, double r) {
    // The query is made in float: the brute force judges the same float centre.
    const Vec3 cf{{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])}};
    const float rf = static_cast<float>(r);
    const bool want = brute(pts, cf, rf, pr);
    const float x = static_cast<float>(c[0]), y = static_cast<float>(c[1]), z = static_cast<float>(c[2]);
    const bool got = capt.collides(x, y, z, rf);
    // Every scan width gives the same answer (the kernels query at their own width).
    const CaptLayout t = capt.layout();
    EXPECT_EQ(capt_collides<1>(t, x, y, z, rf), got);
    EXPECT_EQ(capt_collides<4>(t, x, y, z, rf), got);
    EXPECT_EQ(capt_collides<8>(t, x, y, z, rf), got);
    EXPECT_EQ(capt_collides<16>(t, x, y, z, rf), got);
    ++k.queries;
    k.colliding += want;
    if (want && !got) ++k.false_negative;
    if (!want && got) ++k.false_positive;
  };
  for (int i = 0; i < 4000; ++i) {  // random spheres around the cloud
    Vec3 c;
    for (int d = 0; d < 3; ++d) c[d] = rng.uniform(lo[d] - r_max, hi[d] + r_max);
    check(c, rng.uniform(r_min, r_max));
  }
  for (int i = 0; i < 4000; ++i) {  // near contact with a random point: just inside, just outside
    const Vec3& p = pts[static_cast<std::size_t>(rng.next() % pts.size())];
    const double r = rng.uniform(r_min, r_max);
    const double eps = (i % 2 == 0 ? -1.0 : 1.0) * rng.uniform(1e-5, 1e-3);
    check(p + unit(rng) * (r + pr + eps), r);
  }
}

TEST(ArmCapt, MatchesBruteForceWithNoFalseNegatives) {
  Rng rng(21);
  Counts k;
  // A uniform random cloud, a clustered one, a surface cloud, and sizes that are not powers
  // of two; radius ranges like a robot's.
  for (int n : {1, 2, 3, 17, 300, 1000, 3600}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i)
      pts.push_back(Vec3{{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(0, 1)}});
    run(pts, 0.01, 0.08, 0.0, rng, k);
  }
  std::vector<Vec3> cluster;
  for (int i = 0; i < 2000; ++i)
    cluster.push_back(Vec3{{0.3, 0.1, 0.5}} + unit(rng) * rng.uniform(0.0, 0.05));
  run(cluster, 0.012, 0.08, 0.002, rng, k);
  Scene s;
  s.boxes.push_back(
      BoxObstacle{Vec3{{0.5, 0.0, 0.3}}, rotation_from_rpy(0.2, 0.1, 0.7), Vec3{{0.2, 0.3, 0.01}}});
  s.cylinders.push_back(CylinderObstacle{Vec3{{0.2, 0.3, 0.4}}, Vec3{{0, 0, 1}}, 0.15, 0.04});
  const auto surface =
      filter_point_cloud(sample_scene_surface(s, 0.005, rng), PointCloudFilter{0.02, {}, 0.0, 1e300});
  run(surface, 0.012, 0.08, 0.0, rng, k);
  EXPECT_EQ(k.false_negative, 0) << "of " << k.colliding << " colliding queries";
  EXPECT_GT(k.colliding, k.queries / 10);
  const double fp_rate = static_cast<double>(k.false_positive) / static_cast<double>(k.queries - k.colliding);
  ::testing::Test::RecordProperty("false_positive_rate", std::to_string(fp_rate));
  std::printf("CAPT: %ld queries, %ld colliding, %ld false negatives, %ld false positives (rate %.2e)\n",
              k.queries, k.colliding, k.false_negative, k.false_positive, fp_rate);
  // Exact up to float rounding: false positives only for queries within ~1e-6 of contact.
  EXPECT_LT(fp_rate, 1e-3);
}

// Queries at the contact distance of the nearest point, where only that point decides: the
// sets must keep it (or one as near) for every centre of the cell.
void run_contact(const std::vector<Vec3>& pts, double r_min, double r_max, double pr, Rng& rng, Counts& k) {
  const Capt capt(pts, r_min, r_max, pr);
  Vec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  for (int i = 0; i < 3000; ++i) {
    Vec3 c;
    for (int d = 0; d < 3; ++d)
      c[d] = static_cast<float>(rng.uniform(lo[d] - 0.5 * r_max, hi[d] + 0.5 * r_max));
    double near = 1e300;
    for (const auto& p : pts) near = std::min(near, distance(p, c));
    const double r = near - pr + (i % 2 == 0 ? -1.0 : 1.0) * rng.uniform(1e-5, 1e-3);
    if (r < r_min || r > r_max) continue;
    const float rf = static_cast<float>(r);
    const bool want = brute(pts, c, rf, pr);
    const bool got =
        capt.collides(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), rf);
    ++k.queries;
    k.colliding += want;
    if (want && !got) ++k.false_negative;
    if (!want && got) ++k.false_positive;
  }
}

TEST(ArmCapt, DenseCloudsMatchBruteForce) {
  // Dense clouds, where most points within reach of a cell are shadowed: lattices (exact
  // ties), random surfaces, repeated points, a plane, a line, one point many times.
  Rng rng(23);
  Counts k, contact;
  std::vector<std::vector<Vec3>> clouds(6);
  cover_surface(BoxObstacle{Vec3{{0.1, 0.0, 0.2}}, rotation_from_rpy(0.0, 0.0, 0.0), Vec3{{0.3, 0.2, 0.1}}},
                0.01, clouds[0]);
  cover_surface(CylinderObstacle{Vec3{{0.5, 0.0, 0.1}}, Vec3{{0, 0, 1}}, 0.1, 0.05}, 0.006, clouds[0]);
  Scene s;
  s.boxes.push_back(
      BoxObstacle{Vec3{{0.5, 0.0, 0.3}}, rotation_from_rpy(0.2, 0.1, 0.7), Vec3{{0.2, 0.3, 0.01}}});
  s.spheres.push_back(SphereObstacle{Vec3{{0.2, 0.3, 0.4}}, 0.07});
  clouds[1] = sample_scene_surface(s, 0.008, rng);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.0, 0.05)}};
    for (int copy = 0; copy < 3; ++copy) clouds[2].push_back(p);
  }
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 80; ++j) clouds[3].push_back(Vec3{{0.004 * i, 0.004 * j, 0.0}});
  for (int i = 0; i < 2000; ++i) clouds[4].push_back(Vec3{{0.001 * i, 0.0005 * i, 0.2}});
  clouds[5].assign(500, Vec3{{0.1, 0.2, 0.3}});
  for (const auto& pts : clouds) {
    run(pts, 0.012, 0.08, 0.0, rng, k);
    run(pts, 0.02, 0.1, 0.005, rng, k);
    run_contact(pts, 0.012, 0.08, 0.0, rng, contact);
    run_contact(pts, 0.02, 0.1, 0.005, rng, contact);
  }
  std::printf(
      "CAPT, dense clouds: %ld + %ld contact queries, %ld + %ld colliding, %ld + %ld false negatives\n",
      k.queries, contact.queries, k.colliding, contact.colliding, k.false_negative, contact.false_negative);
  EXPECT_EQ(k.false_negative, 0) << "of " << k.colliding << " colliding queries";
  EXPECT_EQ(contact.false_negative, 0) << "of " << contact.colliding << " colliding contact queries";
  EXPECT_GT(contact.colliding, contact.queries / 4);
  EXPECT_GT(contact.queries - contact.colliding, contact.queries / 4);
  EXPECT_LT(static_cast<double>(k.false_positive + contact.false_positive),
            1e-3 * static_cast<double>(k.queries));
}

TEST(ArmCapt, MemoryIsLinearInThePoints) {
  // The same scene at two densities, 4x the points apart. Stored without shadowing, a leaf
  // keeps every point within r_max of it, so bytes per point grow with the density (here
  // 188 and 567 entries per point, 2.2 and 6.8 kB); shadowed, a leaf keeps its own 4-8
  // points, the patch of surface it faces (a few times as many) and the padding to 16 lanes
  // (at most 2-4 entries per point): measured 9.4 and 10.4 entries. Deterministic (the cover
  // patterns and the build), so the bounds cannot flake.
  double per_point[2];
  std::size_t points[2];
  for (int i = 0; i < 2; ++i) {
    const CloudScene cloud =
        make_cloud_scene(testing_support::table_scene(), {.spacing = i == 0 ? 0.0072 : 0.0036});
    const Capt capt(cloud.scene.points, 0.012 + cloud.padding, 0.08 + cloud.padding);
    points[i] = capt.size();
    per_point[i] = static_cast<double>(capt.memory_bytes()) / static_cast<double>(capt.size());
    std::printf("CAPT: %zu points, %.1f entries and %.0f bytes per point\n", capt.size(),
                static_cast<double>(capt.afforded_total()) / static_cast<double>(capt.size()), per_point[i]);
  }
  EXPECT_GT(points[1], 150000u);
  EXPECT_GT(points[1], 3 * points[0]);
  // 16 entries of 12 bytes per point: the most a build keeps without shadowing, 1.5x the
  // measured 126 bytes, and 35x below the unshadowed 6.8 kB.
  EXPECT_LT(per_point[1], 192.0);
  // Linear: 4x the density costs at most 1.5x the bytes per point (not 4x).
  EXPECT_LT(per_point[1], 1.5 * per_point[0]);
}

TEST(ArmCapt, EmptyCloudAndBadParameters) {
  const Capt empty(std::vector<Vec3>{}, 0.01, 0.1);
  EXPECT_FALSE(empty.collides(0, 0, 0, 0.05f));
  EXPECT_THROW(Capt({Vec3{}}, 0.2, 0.1), Error);
  EXPECT_THROW(Capt({Vec3{}}, 0.01, 0.1, 0.0, 0), Error);
  EXPECT_THROW(Capt({Vec3{{0, 0, std::nan("")}}}, 0.01, 0.1), Error);
}

TEST(ArmPointCloudFilter, SpacingCoverageAndRange) {
  Rng rng(22);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3000; ++i)
    pts.push_back(Vec3{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}});
  PointCloudFilter f;
  f.min_spacing = 0.1;
  f.min_range = 0.2;
  f.max_range = 0.9;
  const auto kept = filter_point_cloud(pts, f);
  ASSERT_FALSE(kept.empty());
  EXPECT_LT(kept.size(), pts.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const double r = norm(kept[i]);
    EXPECT_GE(r, 0.2);
    EXPECT_LE(r, 0.9);
    for (std::size_t j = i + 1; j < kept.size(); ++j) EXPECT_GE(distance(kept[i], kept[j]), 0.1);
  }
  // Every in-range point lies within the spacing of a kept one.
  for (const auto& p : pts) {
    const double r = norm(p);
    if (r < 0.2 || r > 0.9) continue;
    double best = 1e300;
    for (const auto& k : kept) best = std::min(best, distance(p, k));
    EXPECT_LT(best, 0.1);
  }
  EXPECT_THROW(filter_point_cloud(pts, PointCloudFilter{-1.0, {}, 0.0, 1.0}), Error);
}

}  // namespace
}  // namespace replan
