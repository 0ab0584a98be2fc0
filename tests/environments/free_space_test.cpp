#include "replan/environments/free_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "replan/core/random.hpp"

namespace replan {
namespace {

const Box2 kBounds{{-1.0, -1.0}, {1.0, 1.0}};

TEST(PathExists, EmptyWorld) {
  EXPECT_TRUE(path_exists(kBounds, {}, {-0.9, -0.9}, {0.9, 0.9}));
  EXPECT_TRUE(path_exists(kBounds, {}, {-1.0, -1.0}, {1.0, 1.0}));  // closed bounds
  EXPECT_TRUE(path_exists(kBounds, {}, {0.3, 0.3}, {0.3, 0.3}));
}

TEST(PathExists, StartOrGoalOutsideBoundsOrDegenerateBounds) {
  EXPECT_FALSE(path_exists(kBounds, {}, {-1.5, 0.0}, {0.5, 0.0}));
  EXPECT_FALSE(path_exists(kBounds, {}, {-0.5, 0.0}, {0.5, 1.25}));
  const Box2 flat{{-1.0, 0.0}, {1.0, 0.0}};
  EXPECT_FALSE(path_exists(flat, {}, {-0.5, 0.0}, {0.5, 0.0}));
}

TEST(PathExists, FullHeightWallBlocks) {
  const Vec2 s{-0.5, 0.0}, g{0.5, 0.0};
  EXPECT_FALSE(path_exists(kBounds, {{{-0.1, -1.0}, {0.1, 1.0}}}, s, g));
  EXPECT_FALSE(path_exists(kBounds, {{{-0.1, -3.0}, {0.1, 3.0}}}, s, g));  // beyond the bounds
  // A wall that stops short of the top by a sliver leaves a passage.
  EXPECT_TRUE(path_exists(kBounds, {{{-0.1, -1.0}, {0.1, 0.999}}}, s, g));
  // The wall does not separate points on the same side.
  EXPECT_TRUE(path_exists(kBounds, {{{-0.1, -1.0}, {0.1, 1.0}}}, s, {-0.9, 0.9}));
}

// A zero-thickness wall covers no cell centre but still separates the two sides.
TEST(PathExists, ZeroThicknessWallBlocks) {
  const Box2 bounds{{-1.0, -1.0}, {1.0, 1.0}};
  EXPECT_FALSE(path_exists(bounds, {{{0.0, -1.0}, {0.0, 1.0}}}, {-0.5, 0.0}, {0.5, 0.0}));
  EXPECT_TRUE(path_exists(bounds, {{{0.0, -1.0}, {0.0, 0.5}}}, {-0.5, 0.0}, {0.5, 0.0}));
}

TEST(PathExists, WallWithGap) {
  const std::vector<Box2> wall{{{-0.1, -1.0}, {0.1, -0.05}}, {{-0.1, 0.05}, {0.1, 1.0}}};
  EXPECT_TRUE(path_exists(kBounds, wall, {-0.5, 0.7}, {0.5, 0.7}));
}

TEST(PathExists, RectanglesTouchingAlongAnEdgeFormAWall) {
  const std::vector<Box2> wall{{{-0.1, -1.0}, {0.1, 0.25}}, {{-0.1, 0.25}, {0.1, 1.0}}};
  EXPECT_FALSE(path_exists(kBounds, wall, {-0.5, 0.25}, {0.5, 0.25}));
  // Offset along x but still overlapping: still a wall.
  const std::vector<Box2> staggered{{{-0.1, -1.0}, {0.1, 0.25}}, {{0.05, 0.25}, {0.3, 1.0}}};
  EXPECT_FALSE(path_exists(kBounds, staggered, {-0.5, 0.0}, {0.5, 0.0}));
}

TEST(PathExists, CornerContactBlocks) {
  // Two quadrants touching at the origin: the corner point is obstacle, so no passage.
  const std::vector<Box2> quads{{{-1.0, -1.0}, {0.0, 0.0}}, {{0.0, 0.0}, {1.0, 1.0}}};
  EXPECT_FALSE(path_exists(kBounds, quads, {-0.5, 0.5}, {0.5, -0.5}));
  // A diagonal staircase of squares touching corner to corner from (-1,-1) to (1,1).
  std::vector<Box2> stairs;
  for (int k = 0; k < 8; ++k) {
    const double lo = -1.0 + 0.25 * k;
    stairs.push_back({{lo, lo}, {lo + 0.25, lo + 0.25}});
  }
  EXPECT_FALSE(path_exists(kBounds, stairs, {-0.5, 0.5}, {0.5, -0.5}));
  // Shrinking one square opens a gap at its corner.
  auto open = stairs;
  open[4].hi[0] = 0.2;
  EXPECT_TRUE(path_exists(kBounds, open, {-0.5, 0.5}, {0.5, -0.5}));
  // Removing one square also opens it.
  open = stairs;
  open.erase(open.begin() + 3);
  EXPECT_TRUE(path_exists(kBounds, open, {-0.5, 0.5}, {0.5, -0.5}));
}

TEST(PathExists, StartOrGoalInsideOrOnObstacle) {
  const std::vector<Box2> box{{{0.0, 0.0}, {0.5, 0.5}}};
  const Vec2 free{-0.5, -0.5};
  EXPECT_FALSE(path_exists(kBounds, box, {0.25, 0.25}, free));  // inside
  EXPECT_FALSE(path_exists(kBounds, box, {0.5, 0.25}, free));   // on an edge
  EXPECT_FALSE(path_exists(kBounds, box, {0.0, 0.0}, free));    // on a corner
  EXPECT_FALSE(path_exists(kBounds, box, free, {0.25, 0.5}));   // goal on an edge
  EXPECT_FALSE(path_exists(kBounds, {{{-2.0, -2.0}, {2.0, 2.0}}}, free, free));
}

TEST(PathExists, FreePointsOnGridLines) {
  // Points on the lines through another rectangle's edges, but outside it: the cell picked for
  // them must be a free one.
  const std::vector<Box2> box{{{0.0, 0.0}, {0.5, 0.5}}};
  const Vec2 far{-0.9, 0.9};
  for (const Vec2& p : {Vec2{0.5, 0.75}, Vec2{0.75, 0.5}, Vec2{0.0, -0.5}, Vec2{-0.5, 0.0}, Vec2{0.5, -0.25},
                        Vec2{1.0, 0.5}, Vec2{0.5, 1.0}, Vec2{1.0, 1.0}}) {
    EXPECT_TRUE(path_exists(kBounds, box, p, far)) << p[0] << "," << p[1];
    EXPECT_TRUE(path_exists(kBounds, box, far, p)) << p[0] << "," << p[1];
  }
  // Inside a closed ring, on grid lines of a small box outside it: still cut off.
  const std::vector<Box2> ring{{{-0.5, -0.5}, {0.5, -0.25}},
                               {{-0.5, 0.25}, {0.5, 0.5}},
                               {{-0.5, -0.25}, {-0.25, 0.25}},
                               {{0.25, -0.25}, {0.5, 0.25}},
                               {{0.75, 0.0}, {0.875, 0.125}}};
  EXPECT_FALSE(path_exists(kBounds, ring, {0.0, 0.125}, far));
  EXPECT_FALSE(path_exists(kBounds, ring, {-0.125, 0.0}, far));
  EXPECT_TRUE(path_exists(kBounds, ring, {0.0, 0.0}, {0.125, -0.125}));
  EXPECT_TRUE(path_exists(kBounds, ring, {0.5, 0.75}, far));
  EXPECT_TRUE(path_exists(kBounds, ring, {0.875, 0.25}, far));
}

// Brute-force reference on a uniform fine grid, in integer units of 1/128 (exact).
//
// Why it decides exactly: every rectangle edge is a multiple of 1/8, a multiple of the fine
// cell side 1/64. So each open fine cell lies wholly inside or wholly outside each closed
// rectangle, and its centre (an odd number of units) tells which. Rectangles are at least
// 1/8 wide, so a rectangle that touches the shared edge of two fine cells covers one of the two
// cells, and one that touches a cell vertex covers one of the four cells around it. Hence: two
// 4-adjacent free cells are joined through their free shared edge; a path of free space that
// crosses a vertex diagonally has all four cells around that vertex free, so 4-connectivity
// loses nothing; a free point lies in the closure of a free cell and is joined to its inside.
// The free space is therefore connected exactly as the free cells are. (On arbitrary
// coordinates a fine grid would only approximate, hence the coarse lattice for the worlds.)
constexpr int kUnits = 128;  // units per 1, so [-1, 1] is [-128, 128]
constexpr int kCells = 128;  // cells of 2 units = 1/64

struct IBox {
  int lo[2], hi[2];
};

bool ref_in(const IBox& b, int x, int y) {
  return b.lo[0] <= x && x <= b.hi[0] && b.lo[1] <= y && y <= b.hi[1];
}

bool ref_path_exists(const std::vector<IBox>& boxes, const std::array<int, 2>& s,
                     const std::array<int, 2>& g) {
  auto point_free = [&](int x, int y) {
    return std::none_of(boxes.begin(), boxes.end(), [&](const IBox& b) { return ref_in(b, x, y); });
  };
  if (!point_free(s[0], s[1]) || !point_free(g[0], g[1])) return false;
  std::vector<char> free(kCells * kCells);
  for (int i = 0; i < kCells; ++i)
    for (int j = 0; j < kCells; ++j) free[i * kCells + j] = point_free(2 * i - 127, 2 * j - 127);
  auto cell = [](const std::array<int, 2>& p) {
    return std::min((p[0] + kUnits) / 2, kCells - 1) * kCells + std::min((p[1] + kUnits) / 2, kCells - 1);
  };
  const int sc = cell(s), gc = cell(g);
  std::vector<char> seen(kCells * kCells, 0);
  std::vector<int> queue{sc};
  seen[sc] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q], i = c / kCells, j = c % kCells;
    if (c == gc) return true;
    const int next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[0] >= kCells || n[1] < 0 || n[1] >= kCells) continue;
      const int k = n[0] * kCells + n[1];
      if (free[k] && !seen[k]) {
        seen[k] = 1;
        queue.push_back(k);
      }
    }
  }
  return false;
}

int random_int(Rng& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(rng.next() % static_cast<std::uint64_t>(hi - lo + 1));
}

TEST(PathExists, AgreesWithFineGridFloodFillOnLatticeWorlds) {
  Rng rng(99);
  int reachable = 0, blocked_free_ends = 0;
  constexpr int kWorlds = 8000;
  for (int w = 0; w < kWorlds; ++w) {
    // Rectangles on the 1/8 lattice (16 units), sides 1/8 to 1, some reaching past the
    // bounds; many share edges or corners.
    std::vector<IBox> iboxes;
    std::vector<Box2> boxes;
    const int n = random_int(rng, 1, 14);
    for (int k = 0; k < n; ++k) {
      IBox b;
      for (int a = 0; a < 2; ++a) {
        b.lo[a] = 16 * random_int(rng, -9, 7);
        b.hi[a] = b.lo[a] + 16 * random_int(rng, 1, 8);
      }
      iboxes.push_back(b);
      boxes.push_back({{double(b.lo[0]) / kUnits, double(b.lo[1]) / kUnits},
                       {double(b.hi[0]) / kUnits, double(b.hi[1]) / kUnits}});
    }
    // Start and goal on the 1/16 lattice: often on rectangle edges or on their grid lines.
    const std::array<int, 2> s{8 * random_int(rng, -16, 16), 8 * random_int(rng, -16, 16)};
    const std::array<int, 2> g{8 * random_int(rng, -16, 16), 8 * random_int(rng, -16, 16)};
    const Vec2 start{double(s[0]) / kUnits, double(s[1]) / kUnits};
    const Vec2 goal{double(g[0]) / kUnits, double(g[1]) / kUnits};
    const bool expected = ref_path_exists(iboxes, s, g);
    reachable += expected;
    blocked_free_ends += !expected && !point_in_boxes(start, boxes) && !point_in_boxes(goal, boxes);
    ASSERT_EQ(path_exists(kBounds, boxes, start, goal), expected)
        << "world " << w << " start " << start[0] << "," << start[1] << " goal " << goal[0] << "," << goal[1];
  }
  // Both answers, and disconnection between free ends, must be well represented.
  EXPECT_GT(reachable, kWorlds / 10);
  EXPECT_GT(blocked_free_ends, kWorlds / 100);
}

}  // namespace
}  // namespace replan
