#include "replan/environments/free_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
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

// The cell decomposition path_exists used before its sweep (replan <= 685add5), kept as a
// reference: every cell of the grid over all rectangle edges is wholly inside a rectangle or
// wholly free, and two free 4-neighbour cells are joined when the midpoint of their shared
// edge is free. Cubic in the number of rectangles (1000 took 6.8 s): small worlds only.
namespace cells {

std::vector<double> grid_lines(const Box2& bounds, const std::vector<Box2>& boxes, int axis) {
  std::vector<double> v{bounds.lo[axis], bounds.hi[axis]};
  for (const auto& b : boxes)
    for (double c : {b.lo[axis], b.hi[axis]})
      if (c > bounds.lo[axis] && c < bounds.hi[axis]) v.push_back(c);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t cell_of(const std::vector<double>& lines, double c) {
  auto it = std::upper_bound(lines.begin(), lines.end(), c);
  std::size_t i = static_cast<std::size_t>(it - lines.begin());
  i = i == 0 ? 0 : i - 1;
  return std::min(i, lines.size() - 2);
}

bool path_exists(const Box2& bounds, const std::vector<Box2>& boxes, const Vec2& start, const Vec2& goal) {
  if (!bounds.contains(start) || !bounds.contains(goal)) return false;
  if (point_in_boxes(start, boxes) || point_in_boxes(goal, boxes)) return false;
  const auto xs = grid_lines(bounds, boxes, 0);
  const auto ys = grid_lines(bounds, boxes, 1);
  const std::size_t nx = xs.size() - 1, ny = ys.size() - 1;
  if (nx == 0 || ny == 0) return false;
  std::vector<char> free(nx * ny, 0);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      free[i * ny + j] = !point_in_boxes({0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1])}, boxes);
  const std::size_t s = cell_of(xs, start[0]) * ny + cell_of(ys, start[1]);
  const std::size_t g = cell_of(xs, goal[0]) * ny + cell_of(ys, goal[1]);
  if (!free[s] || !free[g]) return false;
  auto cell_centre = [&](std::size_t c) {
    const std::size_t i = c / ny, j = c % ny;
    return Vec2{0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1])};
  };
  auto shared_edge_midpoint = [&](std::size_t c, std::size_t n) {
    Vec2 m = cell_centre(c);
    const std::size_t i = c / ny, j = c % ny, ni = n / ny, nj = n % ny;
    if (ni != i) m[0] = xs[std::max(i, ni)];
    if (nj != j) m[1] = ys[std::max(j, nj)];
    return m;
  };
  std::vector<char> seen(nx * ny, 0);
  std::vector<std::size_t> stack{s};
  seen[s] = 1;
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    if (c == g) return true;
    const std::size_t i = c / ny, j = c % ny;
    auto visit = [&](std::size_t n) {
      if (free[n] && !seen[n] && !point_in_boxes(shared_edge_midpoint(c, n), boxes)) {
        seen[n] = 1;
        stack.push_back(n);
      }
    };
    if (i > 0) visit(c - ny);
    if (i + 1 < nx) visit(c + ny);
    if (j > 0) visit(c - 1);
    if (j + 1 < ny) visit(c + 1);
  }
  return false;
}

}  // namespace cells

// Coordinates from a small sorted random set, so boxes share edges, touch and leave gaps of
// zero width; sometimes anywhere.
double pick(Rng& rng, const std::vector<double>& values) {
  if (rng.uniform01() < 0.1) return rng.uniform(-1.3, 1.3);
  return values[rng.next() % values.size()];
}

// Worlds of every kind the sweep must get right: shared coordinates (touching edges and
// corners, zero-width gaps), zero-width and zero-height boxes, boxes reaching past the bounds
// or touching them from outside, empty (inverted) boxes; start and goal often on box edges
// and on the lines through them.
TEST(PathExists, SweepAgreesWithTheCellDecompositionOnRandomWorlds) {
  Rng rng(2024);
  int reachable = 0, blocked = 0;
  constexpr int kWorlds = 20000;
  for (int w = 0; w < kWorlds; ++w) {
    std::vector<double> values{-1.0, 1.0};  // the bounds themselves
    const int distinct = 3 + static_cast<int>(rng.next() % 14);
    for (int k = 0; k < distinct; ++k) values.push_back(rng.uniform(-1.2, 1.2));
    std::sort(values.begin(), values.end());
    std::vector<Box2> boxes;
    const int n = static_cast<int>(rng.next() % 40);
    for (int k = 0; k < n; ++k) {
      Box2 b;
      for (int a = 0; a < 2; ++a) {
        // From one value to one of the next three: small boxes, often sharing edges.
        const std::size_t i = rng.next() % values.size();
        const std::size_t j = std::min(values.size() - 1, i + rng.next() % 4);  // j = i: zero width
        b.lo[a] = rng.uniform01() < 0.1 ? pick(rng, values) : values[i];
        b.hi[a] = rng.uniform01() < 0.1 ? pick(rng, values) : values[j];
        if (rng.uniform01() < 0.03) std::swap(b.lo[a], b.hi[a]);  // inverted: empty
      }
      boxes.push_back(b);
    }
    const Box2 bounds = w % 7 == 0 ? Box2{{-0.8, -1.0}, {0.9, 0.6}} : kBounds;
    Vec2 ends[2];
    for (Vec2& p : ends)
      for (int a = 0; a < 2; ++a) {
        const double lo = bounds.lo[a], hi = bounds.hi[a];
        p[a] = rng.uniform01() < 0.5 ? std::clamp(pick(rng, values), lo, hi) : rng.uniform(lo, hi);
      }
    const bool expected = cells::path_exists(bounds, boxes, ends[0], ends[1]);
    reachable += expected;
    blocked += !expected && !point_in_boxes(ends[0], boxes) && !point_in_boxes(ends[1], boxes);
    ASSERT_EQ(path_exists(bounds, boxes, ends[0], ends[1]), expected)
        << "world " << w << " (" << n << " boxes) start " << ends[0][0] << "," << ends[0][1] << " goal "
        << ends[1][0] << "," << ends[1][1];
  }
  // Both answers, and disconnection between free ends, must be well represented.
  EXPECT_GT(reachable, kWorlds / 10);
  EXPECT_GT(blocked, kWorlds / 50);
  std::printf("%d of %d worlds connected, %d with free ends disconnected\n", reachable, kWorlds, blocked);
}

// n random rectangles of sides up to `side` in [-1, 1]^2, start and goal at free corners.
std::vector<Box2> random_boxes(Rng& rng, int n, double side) {
  std::vector<Box2> boxes;
  for (int k = 0; k < n; ++k) {
    const Vec2 c{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const Vec2 h{0.5 * side * rng.uniform01(), 0.5 * side * rng.uniform01()};
    boxes.push_back({c - h, c + h});
  }
  return boxes;
}

// Larger worlds (up to 300 rectangles: the reference takes a fraction of a second), where
// runs split and merge across many lines; then the sizes `replan world check` was too slow
// for (1000 took 6.8 s, 10,000 never finished): the times are printed, not asserted (the
// benchmark path_exists_bench.cpp measures them).
TEST(PathExists, SweepAgreesOnLargerWorldsAndScales) {
  Rng rng(7);
  const Vec2 s{-0.999, -0.999}, g{0.999, 0.999};
  int reachable = 0;
  for (int w = 0; w < 30; ++w) {
    const int n = 50 + 10 * w;
    const auto boxes = random_boxes(rng, n, 0.25);
    const bool expected = cells::path_exists(kBounds, boxes, s, g);
    reachable += expected;
    ASSERT_EQ(path_exists(kBounds, boxes, s, g), expected) << "world " << w;
  }
  EXPECT_GT(reachable, 0);
  EXPECT_LT(reachable, 30);
  for (const int n : {1000, 10000}) {
    const auto boxes = random_boxes(rng, n, 2.0 / std::sqrt(double(n)));
    const auto t0 = std::chrono::steady_clock::now();
    const bool exists = path_exists(kBounds, boxes, s, g);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("path_exists: %d rectangles: %s in %.3g s\n", n, exists ? "path" : "no path", seconds);
  }
}

// The sweep's worst case, many runs per slab: full-width bars cut the world into strips and a
// full-height wall crosses them all.
TEST(PathExists, LatticeOfCrossingBoxes) {
  std::vector<Box2> boxes;
  constexpr int kBars = 60;
  for (int k = 0; k < kBars; ++k) {
    const double y = -0.95 + 1.9 * k / kBars;
    boxes.push_back({{-1.0, y}, {1.0, y + 0.01}});
  }
  boxes.push_back({{-0.01, -1.0}, {0.01, 1.0}});
  const Vec2 left{-0.5, -0.97}, right{0.5, -0.97};
  EXPECT_FALSE(path_exists(kBounds, boxes, left, right));
  EXPECT_EQ(path_exists(kBounds, boxes, left, right), cells::path_exists(kBounds, boxes, left, right));
  // The wall stopping short of the bottom edge opens the bottom strip, below the first bar.
  boxes.back().lo[1] = -0.99;
  EXPECT_TRUE(path_exists(kBounds, boxes, left, right));
  // Points between two bars are cut off from the bottom strip by the full-width bars.
  EXPECT_FALSE(path_exists(kBounds, boxes, {-0.5, -0.9}, left));
  EXPECT_EQ(path_exists(kBounds, boxes, {-0.5, -0.9}, left),
            cells::path_exists(kBounds, boxes, {-0.5, -0.9}, left));
}

}  // namespace
}  // namespace replan
