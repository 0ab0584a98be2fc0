#include "replan/environments/builtin_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "replan/core/error.hpp"
#include "replan/environments/free_space.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/geometry/segment.hpp"

namespace replan {
namespace {

// Side lengths are differences of rounded coordinates: allow a few ulps around [0.1, 0.2].
constexpr double kUlps = 1e-12;

bool segment_free(const World& w, const Vec2& a, const Vec2& b) {
  return std::none_of(w.obstacles.begin(), w.obstacles.end(),
                      [&](const Obstacle& o) { return segment_meets_box(a, b, o.box); });
}

TEST(RandomRectangles, ShapeAndValidity) {
  const Box2 unit{{-1.0, -1.0}, {1.0, 1.0}};
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const World w = random_rectangles(seed);
    EXPECT_EQ(w.name, "random-rectangles");
    EXPECT_EQ(w.seed, seed);
    EXPECT_EQ(w.bounds, unit);
    EXPECT_EQ(w.start, (Vec2{-0.1, -0.1}));
    EXPECT_EQ(w.goal, (Vec2{0.4, 0.4}));
    EXPECT_EQ(w.sensor_range, 0.1);
    ASSERT_EQ(w.obstacles.size(), 20u);
    for (const Obstacle& o : w.obstacles) {
      EXPECT_TRUE(o.is_static());
      EXPECT_TRUE(unit.contains(o.box.lo) && unit.contains(o.box.hi));
      for (int a = 0; a < 2; ++a) {
        const double side = o.box.hi[a] - o.box.lo[a];
        EXPECT_GE(side, 0.1 - kUlps);
        EXPECT_LE(side, 0.2 + kUlps);
      }
      EXPECT_FALSE(o.box.contains(w.start));
      EXPECT_FALSE(o.box.contains(w.goal));
    }
    EXPECT_TRUE(path_exists(w.bounds, w.boxes_at(0.0), w.start, w.goal));
    EXPECT_NO_THROW(validate_world(w, "seed"));
  }
}

TEST(RandomRectangles, SeedIdentifiesTheWorld) {
  std::vector<std::vector<Box2>> worlds;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const World w = random_rectangles(seed);
    EXPECT_EQ(random_rectangles(seed).boxes_at(0.0), w.boxes_at(0.0)) << "seed " << seed;
    worlds.push_back(w.boxes_at(0.0));
  }
  for (std::size_t i = 0; i < worlds.size(); ++i)
    for (std::size_t j = i + 1; j < worlds.size(); ++j)
      EXPECT_NE(worlds[i], worlds[j]) << "seeds " << i + 1 << " and " << j + 1;
}

TEST(WallGap, Geometry) {
  const World w = wall_gap();
  EXPECT_EQ(w.name, "wall-gap");
  EXPECT_EQ(w.sensor_range, 0.075);
  ASSERT_EQ(w.obstacles.size(), 2u);
  const Box2 lower = std::min(w.obstacles[0].box, w.obstacles[1].box,
                              [](const Box2& a, const Box2& b) { return a.lo[1] < b.lo[1]; });
  const Box2 upper = lower == w.obstacles[0].box ? w.obstacles[1].box : w.obstacles[0].box;
  // Same x extent, full height of X apart from one gap of 0.04 centred at y = 0.
  EXPECT_EQ(lower.lo[0], upper.lo[0]);
  EXPECT_EQ(lower.hi[0], upper.hi[0]);
  EXPECT_EQ(lower.lo[1], w.bounds.lo[1]);
  EXPECT_EQ(upper.hi[1], w.bounds.hi[1]);
  EXPECT_DOUBLE_EQ(upper.lo[1] - lower.hi[1], 0.04);
  EXPECT_EQ(upper.lo[1], -lower.hi[1]);
  // Start and goal on opposite sides, and the straight line hits the wall.
  EXPECT_LT(w.start[0], lower.lo[0]);
  EXPECT_GT(w.goal[0], lower.hi[0]);
  EXPECT_TRUE(segment_meets_box(w.start, w.goal, lower) || segment_meets_box(w.start, w.goal, upper));
  EXPECT_TRUE(path_exists(w.bounds, w.boxes_at(0.0), w.start, w.goal));
  // Straight through the gap centre is free.
  EXPECT_TRUE(segment_free(w, {w.start[0], 0.0}, {w.goal[0], 0.0}));
  EXPECT_NO_THROW(validate_world(w, "wall-gap"));
}

TEST(DoubleEnclosure, Geometry) {
  const World w = double_enclosure();
  EXPECT_EQ(w.name, "double-enclosure");
  EXPECT_EQ(w.start, (Vec2{-0.2, 0.0}));
  EXPECT_EQ(w.goal, (Vec2{0.2, 0.0}));
  EXPECT_EQ(w.sensor_range, 0.05);
  ASSERT_EQ(w.obstacles.size(), 6u);
  EXPECT_FALSE(segment_free(w, w.start, w.goal));
  EXPECT_TRUE(path_exists(w.bounds, w.boxes_at(0.0), w.start, w.goal));
  EXPECT_NO_THROW(validate_world(w, "double-enclosure"));

  // Each enclosure: the three walls around its centre span a 0.25 square, each 0.025 thick.
  for (const Vec2& c : {w.start, w.goal}) {
    SCOPED_TRACE(c[0]);
    std::vector<Box2> walls;
    for (const auto& o : w.obstacles)
      if (std::abs(o.box.center()[0] - c[0]) < 0.2) walls.push_back(o.box);
    ASSERT_EQ(walls.size(), 3u);
    Box2 outer = walls[0];
    for (const auto& b : walls) {
      outer = {{std::min(outer.lo[0], b.lo[0]), std::min(outer.lo[1], b.lo[1])},
               {std::max(outer.hi[0], b.hi[0]), std::max(outer.hi[1], b.hi[1])}};
      EXPECT_NEAR(std::min(b.size()[0], b.size()[1]), 0.025, 1e-12);
    }
    EXPECT_NEAR(outer.size()[0], 0.25, 1e-12);
    EXPECT_NEAR(outer.size()[1], 0.25, 1e-12);
    EXPECT_NEAR(outer.center()[0], c[0], 1e-12);
    EXPECT_NEAR(outer.center()[1], c[1], 1e-12);
  }
  // Open away from the other enclosure, closed towards it, above and below.
  EXPECT_TRUE(segment_free(w, w.start, {-0.5, 0.0}));
  EXPECT_FALSE(segment_free(w, w.start, {0.0, 0.0}));
  EXPECT_TRUE(segment_free(w, w.goal, {0.5, 0.0}));
  EXPECT_FALSE(segment_free(w, w.goal, {0.0, 0.0}));
  for (const Vec2& c : {w.start, w.goal}) {
    EXPECT_FALSE(segment_free(w, c, {c[0], 0.5}));
    EXPECT_FALSE(segment_free(w, c, {c[0], -0.5}));
  }
}

TEST(BuiltinWorlds, ByName) {
  EXPECT_EQ(builtin_world_names().size(), 3u);
  for (const auto& name : builtin_world_names()) {
    EXPECT_TRUE(is_builtin_world(name));
    const World w = make_builtin_world(name, 5);
    EXPECT_EQ(w.name, name);
    EXPECT_NO_THROW(validate_world(w, name));
  }
  EXPECT_EQ(make_builtin_world("random-rectangles", 5).boxes_at(0.0), random_rectangles(5).boxes_at(0.0));
  EXPECT_FALSE(is_builtin_world("wall_gap"));
  EXPECT_THROW(make_builtin_world("no-such-world", 1), Error);
}

}  // namespace
}  // namespace replan
