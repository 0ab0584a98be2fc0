#pragma once
// Exact path existence among closed axis-aligned rectangles, by a sweep over the vertical slabs
// between the rectangles' edges: inside a slab the free space is the slab times free intervals
// of y, and the free intervals on each edge line join those of its two slabs (union-find).
// Only the intervals near the rectangles that start or end at a line are recomputed, so n
// scattered rectangles cost O(n log n) (10,000 random ones: 40 ms), O(n^2 log n) at worst
// (a lattice of crossing bars, whose free space has n^2/4 cells). Touching rectangles block; a gap of zero
// width is no gap. Used to accept or reject worlds; never a sampling planner.
#include <vector>

#include "replan/geometry/box.hpp"

namespace replan {

// True when p lies in some closed box.
bool point_in_boxes(const Vec2& p, const std::vector<Box2>& boxes);

// True when a collision-free path joins start and goal inside `bounds` avoiding every closed
// box. Start and goal must be free and inside the bounds (otherwise returns false).
bool path_exists(const Box2& bounds, const std::vector<Box2>& boxes, const Vec2& start, const Vec2& goal);

}  // namespace replan
