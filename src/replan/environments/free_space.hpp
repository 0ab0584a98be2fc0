#pragma once
// Exact path existence among closed axis-aligned rectangles, by cell decomposition over the
// rectangles' edge coordinates: every cell of the grid is either wholly inside some rectangle
// or wholly free, and two free cells that share an edge are connected. Used to accept or
// reject worlds; never a sampling planner.
#include <vector>

#include "replan/geometry/box.hpp"

namespace replan {

// True when p lies in some closed box.
bool point_in_boxes(const Vec2& p, const std::vector<Box2>& boxes);

// True when a collision-free path joins start and goal inside `bounds` avoiding every closed
// box. Start and goal must be free and inside the bounds (otherwise returns false).
bool path_exists(const Box2& bounds, const std::vector<Box2>& boxes, const Vec2& start, const Vec2& goal);

}  // namespace replan
