#include "replan/environments/sensed_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "replan/core/random.hpp"

namespace replan {
namespace {

// Independent reference, in long double and by a different method than the library (which
// clips, then takes the closest point to the centre): the parameter interval of the segment
// inside the rectangle (per-axis slabs) and the one inside the disc (roots of the quadratic
// |a + t (b - a) - c|^2 = r^2), both cut to [0, 1]; the segment meets rect ∩ disc iff the
// two closed intervals overlap.
using LD = long double;

struct Interval {
  LD lo, hi;  // empty when lo > hi
};

Interval rect_interval(const Vec2& a, const Vec2& b, const Box2& r) {
  Interval iv{0.0L, 1.0L};
  for (int i = 0; i < 2; ++i) {
    const LD ai = a[i], d = LD(b[i]) - LD(a[i]);
    if (d == 0.0L) {
      if (ai < r.lo[i] || ai > r.hi[i]) return {1.0L, 0.0L};
      continue;
    }
    LD t0 = (LD(r.lo[i]) - ai) / d, t1 = (LD(r.hi[i]) - ai) / d;
    if (t0 > t1) std::swap(t0, t1);
    iv.lo = std::max(iv.lo, t0);
    iv.hi = std::min(iv.hi, t1);
  }
  return iv;
}

Interval disc_interval(const Vec2& a, const Vec2& b, const Disc& disc) {
  const LD dx = LD(b[0]) - a[0], dy = LD(b[1]) - a[1];
  const LD ex = LD(a[0]) - disc.center[0], ey = LD(a[1]) - disc.center[1];
  const LD qa = dx * dx + dy * dy, qb = 2.0L * (dx * ex + dy * ey);
  const LD qc = ex * ex + ey * ey - LD(disc.radius) * disc.radius;
  if (qa == 0.0L) return qc <= 0.0L ? Interval{0.0L, 1.0L} : Interval{1.0L, 0.0L};
  const LD disc_ = qb * qb - 4.0L * qa * qc;
  if (disc_ < 0.0L) return {1.0L, 0.0L};
  const LD s = std::sqrt(disc_);
  return {std::max(0.0L, (-qb - s) / (2.0L * qa)), std::min(1.0L, (-qb + s) / (2.0L * qa))};
}

bool ref_meets(const Vec2& a, const Vec2& b, const Box2& r, const Disc& d) {
  const Interval x = rect_interval(a, b, r), y = disc_interval(a, b, d);
  return std::max(x.lo, y.lo) <= std::min(x.hi, y.hi);
}

bool ref_contains(const Vec2& p, const Box2& r, const Disc& d) {
  const LD dx = LD(p[0]) - d.center[0], dy = LD(p[1]) - d.center[1];
  return r.contains(p) && dx * dx + dy * dy <= LD(d.radius) * d.radius;
}

struct Piece {
  Box2 rect;
  Disc disc;
};

bool ref_meets_any(const Vec2& a, const Vec2& b, const std::vector<Piece>& pieces) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const Piece& p) { return ref_meets(a, b, p.rect, p.disc); });
}

Vec2 random_point(Rng& rng, double lo = -1.0, double hi = 1.0) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

Box2 random_rect(Rng& rng) {
  const Vec2 p = random_point(rng), q = random_point(rng);
  return {{std::min(p[0], q[0]), std::min(p[1], q[1])}, {std::max(p[0], q[0]), std::max(p[1], q[1])}};
}

Disc random_disc(Rng& rng) { return {random_point(rng), rng.uniform(0.0, 1.0)}; }

// Mostly general segments, plus axis-parallel and zero-length ones (the d == 0 branches).
std::pair<Vec2, Vec2> random_segment(Rng& rng) {
  const Vec2 a = random_point(rng);
  Vec2 b = random_point(rng);
  const double kind = rng.uniform01();
  if (kind < 0.05)
    b[0] = a[0];
  else if (kind < 0.10)
    b[1] = a[1];
  else if (kind < 0.12)
    b = a;
  return {a, b};
}

TEST(SensedView, SinglePieceAgreesWithReferenceOnRandomSegments) {
  Rng rng(20240611);
  int collisions = 0;
  constexpr int kCases = 120000;
  for (int k = 0; k < kCases; ++k) {
    const Box2 rect = random_rect(rng);
    const Disc disc = random_disc(rng);
    SensedView view;
    view.add(rect, disc);
    const auto [a, b] = random_segment(rng);
    const bool hit = ref_meets(a, b, rect, disc);
    collisions += hit;
    ASSERT_EQ(view.motion_valid(a, b), !hit)
        << "case " << k << " rect [" << rect.lo[0] << "," << rect.hi[0] << "]x[" << rect.lo[1] << ","
        << rect.hi[1] << "] disc (" << disc.center[0] << "," << disc.center[1] << ") r " << disc.radius
        << " seg (" << a[0] << "," << a[1] << ")-(" << b[0] << "," << b[1] << ")";
  }
  // The generator must exercise both outcomes, or the agreement says little.
  EXPECT_GT(collisions, kCases / 10);
  EXPECT_LT(collisions, kCases * 9 / 10);
}

TEST(SensedView, NearTangentToDiscInsideRectangle) {
  Rng rng(7);
  const SensedView empty({{-2.0, -2.0}, {2.0, 2.0}});
  for (int k = 0; k < 4000; ++k) {
    const Disc disc{random_point(rng, -0.5, 0.5), rng.uniform(0.1, 0.4)};
    const double th = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec2 n{std::cos(th), std::sin(th)}, u{-n[1], n[0]};
    // The tangent point lies well inside the rectangle, which also reaches outside the disc.
    const Vec2 p = disc.center + n * disc.radius;
    const Vec2 m{rng.uniform(0.05, 0.2), rng.uniform(0.05, 0.2)};
    const Box2 rect{p - m, p + m};
    SensedView view = empty;
    view.add(rect, disc);
    for (double delta : {-1e-9, 1e-9}) {
      const Vec2 q = disc.center + n * (disc.radius + delta);
      const Vec2 a = q - u * rng.uniform(0.01, 0.5), b = q + u * rng.uniform(0.01, 0.5);
      const bool hit = ref_meets(a, b, rect, disc);
      EXPECT_EQ(hit, delta < 0.0) << "reference, case " << k;
      EXPECT_EQ(view.motion_valid(a, b), !hit) << "case " << k << " delta " << delta;
    }
  }
}

TEST(SensedView, NearRectangleCorner) {
  Rng rng(8);
  for (int k = 0; k < 4000; ++k) {
    const Vec2 c = random_point(rng, -0.5, 0.5);
    const Vec2 half{rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3)};
    const Box2 rect{c - half, c + half};
    const double sx = rng.uniform01() < 0.5 ? -1.0 : 1.0, sy = rng.uniform01() < 0.5 ? -1.0 : 1.0;
    const Vec2 corner{sx > 0 ? rect.hi[0] : rect.lo[0], sy > 0 ? rect.hi[1] : rect.lo[1]};
    // Alternate a partial disc around the corner and one covering the whole rectangle.
    const Disc disc = k % 2 == 0 ? Disc{corner, rng.uniform(0.05, 0.3)} : Disc{c, norm(half) + 0.01};
    SensedView view({{-2.0, -2.0}, {2.0, 2.0}});
    view.add(rect, disc);
    // Outward normal of a supporting line through the corner, never axis-parallel.
    const double th = rng.uniform(0.2, std::numbers::pi / 2 - 0.2);
    const Vec2 n{sx * std::cos(th), sy * std::sin(th)}, u{-n[1], n[0]};
    for (double eps : {-1e-9, 1e-9}) {
      const Vec2 q = corner + n * eps;
      const Vec2 a = q - u * rng.uniform(0.1, 0.5), b = q + u * rng.uniform(0.1, 0.5);
      const bool hit = ref_meets(a, b, rect, disc);
      EXPECT_EQ(hit, eps < 0.0) << "reference, case " << k;
      EXPECT_EQ(view.motion_valid(a, b), !hit) << "case " << k << " eps " << eps;
    }
  }
}

// Dyadic coordinates: every quantity below is exact in double, so boundary contact is exact.
struct ExactCase {
  const char* what;
  Box2 rect;
  Disc disc;
  Vec2 a, b;
  bool collides;
};

TEST(SensedView, ExactBoundaryContacts) {
  const Box2 quarter{{0.0, 0.0}, {0.5, 0.5}};
  const Disc unit_half{{0.0, 0.0}, 0.5};  // does not cover `quarter`: (0.5, 0.5) is outside
  const Box2 all{{-1.0, -1.0}, {1.0, 1.0}};
  const ExactCase cases[] = {
      {"along the bottom edge inside the disc", quarter, unit_half, {-0.25, 0.0}, {0.25, 0.0}, true},
      {"along the left edge inside the disc", quarter, unit_half, {0.0, 0.125}, {0.0, 0.375}, true},
      {"ending on the bottom edge inside the disc", quarter, unit_half, {0.25, -0.5}, {0.25, 0.0}, true},
      {"ending just below the bottom edge", quarter, unit_half, {0.25, -0.5}, {0.25, -0.0078125}, false},
      {"along the right edge outside the disc", quarter, unit_half, {0.5, 0.0625}, {0.5, 0.5}, false},
      {"tangent to the arc inside the rectangle", all, unit_half, {-0.25, 0.5}, {0.25, 0.5}, true},
      {"tangent to the arc at an endpoint", all, unit_half, {0.0, 0.5}, {0.75, 0.5}, true},
      {"ending on the arc", all, unit_half, {0.0, 0.75}, {0.0, 0.5}, true},
      {"parallel to the tangent, just outside", all, unit_half, {-0.25, 0.5078125}, {0.25, 0.5078125}, false},
      // Touches the arc at (0, 0.5), left of the rectangle; crosses the rectangle outside the disc.
      {"touching the arc outside the rectangle",
       {{0.25, 0.0}, {1.0, 1.0}},
       unit_half,
       {-0.5, 0.5},
       {0.5, 0.5},
       false},
      {"through the rectangle corner inside the disc",
       quarter,
       {{0.5, 0.5}, 0.25},
       {0.25, 0.75},
       {0.75, 0.25},
       true},
      {"touching the corner with an endpoint", quarter, {{0.5, 0.5}, 0.25}, {0.5, 0.5}, {0.75, 0.75}, true},
      {"missing the corner by a dyadic step",
       quarter,
       {{0.5, 0.5}, 0.25},
       {0.25, 0.765625},
       {0.765625, 0.25},
       false},
  };
  for (const ExactCase& c : cases) {
    SensedView view;
    view.add(c.rect, c.disc);
    EXPECT_EQ(ref_meets(c.a, c.b, c.rect, c.disc), c.collides) << "reference: " << c.what;
    EXPECT_EQ(view.motion_valid(c.a, c.b), !c.collides) << c.what;
    EXPECT_EQ(view.motion_valid(c.b, c.a), !c.collides) << "reversed: " << c.what;
  }
}

TEST(SensedView, StateValidAgreesWithPointInPiece) {
  Rng rng(11);
  int inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const Box2 rect = random_rect(rng);
    const Disc disc = random_disc(rng);
    SensedView view;
    view.add(rect, disc);
    // Half the points inside the rectangle, so that both answers are common.
    const Vec2 p = k % 2 == 0
                       ? random_point(rng)
                       : Vec2{rng.uniform(rect.lo[0], rect.hi[0]), rng.uniform(rect.lo[1], rect.hi[1])};
    const bool in = ref_contains(p, rect, disc);
    inside += in;
    ASSERT_EQ(view.state_valid(p), !in) << "case " << k;
  }
  EXPECT_GT(inside, 2000);
  // Closed boundaries, exact: the rectangle's edge inside the disc and the arc inside the
  // rectangle are obstacle; points just beyond are free.
  SensedView view;
  view.add({{0.0, 0.0}, {0.5, 0.5}}, {{0.0, 0.0}, 0.5});
  EXPECT_FALSE(view.state_valid({0.25, 0.0}));
  EXPECT_FALSE(view.state_valid({0.0, 0.5}));
  EXPECT_FALSE(view.state_valid({0.0, 0.0}));
  EXPECT_TRUE(view.state_valid({0.25, -0.0078125}));
  EXPECT_TRUE(view.state_valid({0.0, 0.5078125}));
  EXPECT_TRUE(view.state_valid({0.5, 0.5}));  // rectangle corner outside the disc
}

TEST(SensedView, OutOfBoundsIsInvalid) {
  const SensedView empty;                       // [-1, 1]^2, no pieces
  EXPECT_TRUE(empty.state_valid({1.0, -1.0}));  // the bounds are closed
  EXPECT_FALSE(empty.state_valid({1.0000001, 0.0}));
  EXPECT_FALSE(empty.state_valid({0.0, -1.5}));
  EXPECT_TRUE(empty.motion_valid({-1.0, -1.0}, {1.0, 1.0}));
  EXPECT_FALSE(empty.motion_valid({0.0, 0.0}, {1.5, 0.0}));
  EXPECT_FALSE(empty.motion_valid({-1.5, 0.0}, {0.0, 0.0}));
  const SensedView shifted({{2.0, 3.0}, {4.0, 5.0}});
  EXPECT_TRUE(shifted.state_valid({3.0, 4.0}));
  EXPECT_FALSE(shifted.state_valid({0.0, 0.0}));
  EXPECT_TRUE(shifted.motion_valid({2.0, 3.0}, {4.0, 5.0}));
  EXPECT_FALSE(shifted.motion_valid({3.0, 4.0}, {3.0, 5.5}));
  EXPECT_EQ(shifted.bounds(), (Box2{{2.0, 3.0}, {4.0, 5.0}}));
}

TEST(SensedView, CoveredRectangleBehavesAsPlainRectangle) {
  const Box2 rect{{-0.25, -0.25}, {0.25, 0.25}};
  const Disc cover{{0.0, 0.0}, 0.5};  // corners at distance 0.354
  ASSERT_TRUE(covers(cover, rect));
  SensedView view;
  view.add(rect, cover);
  EXPECT_EQ(view.piece_count(), 1u);
  // More discs over the covered rectangle (covering, partial, tiny) add nothing.
  view.add(rect, {{0.1, 0.0}, 0.6});
  view.add(rect, {{0.25, 0.25}, 0.1});
  view.add(rect, {{-0.25, 0.0}, 0.01});
  view.sense({rect}, {{0.0, 0.0}, 0.3});
  EXPECT_EQ(view.piece_count(), 1u);
  // A disc that misses the rectangle adds nothing either.
  view.add({{0.5, 0.5}, {0.75, 0.75}}, {{-0.5, -0.5}, 0.25});
  EXPECT_EQ(view.piece_count(), 1u);

  // Behaves as the whole rectangle: a disc far larger than it stands in for "no disc".
  Rng rng(12);
  const Disc whole{{0.0, 0.0}, 100.0};
  for (int k = 0; k < 20000; ++k) {
    const auto [a, b] = random_segment(rng);
    ASSERT_EQ(view.motion_valid(a, b), !ref_meets(a, b, rect, whole)) << "case " << k;
    const Vec2 p = random_point(rng, -0.5, 0.5);
    ASSERT_EQ(view.state_valid(p), !rect.contains(p)) << "case " << k;
  }
  EXPECT_FALSE(view.motion_valid({0.25, 0.25}, {0.5, 0.5}));  // touches the corner

  // Partial pieces seen before the rectangle was covered stay; nothing is added after.
  SensedView later;
  later.add(rect, {{0.25, 0.25}, 0.1});
  later.add(rect, cover);
  EXPECT_EQ(later.piece_count(), 2u);
  later.add(rect, {{-0.25, -0.25}, 0.1});
  later.add(rect, cover);
  EXPECT_EQ(later.piece_count(), 2u);
  later.clear();
  EXPECT_EQ(later.piece_count(), 0u);
  EXPECT_TRUE(later.motion_valid({-0.5, 0.0}, {0.5, 0.0}));
}

TEST(SensedView, MultiPieceViewsAgreeWithReference) {
  Rng rng(13);
  int collisions = 0, total = 0;
  for (int v = 0; v < 200; ++v) {
    std::vector<Box2> rects;
    const int nr = 3 + static_cast<int>(rng.uniform01() * 6);
    for (int i = 0; i < nr; ++i) {
      const Vec2 lo = random_point(rng);
      rects.push_back({lo, lo + Vec2{rng.uniform(0.02, 0.5), rng.uniform(0.02, 0.5)}});
    }
    SensedView view({{-1.0, -1.0}, {1.5, 1.5}});
    std::vector<Piece> pieces;
    const int nd = 2 + static_cast<int>(rng.uniform01() * 4);
    for (int j = 0; j < nd; ++j) {
      const Disc d{random_point(rng), rng.uniform(0.05, 0.6)};
      view.sense(rects, d);
      for (const auto& r : rects) pieces.push_back({r, d});
    }
    for (int k = 0; k < 500; ++k) {
      const auto [a, b] = random_segment(rng);
      const bool hit = ref_meets_any(a, b, pieces);
      collisions += hit;
      ++total;
      ASSERT_EQ(view.motion_valid(a, b), !hit) << "view " << v << " segment " << k;
      const Vec2 p = random_point(rng);
      const bool in = std::any_of(pieces.begin(), pieces.end(),
                                  [&](const Piece& q) { return ref_contains(p, q.rect, q.disc); });
      ASSERT_EQ(view.state_valid(p), !in) << "view " << v << " point " << k;
    }
  }
  EXPECT_GT(collisions, total / 10);
  EXPECT_LT(collisions, total * 9 / 10);
}

}  // namespace
}  // namespace replan
