#include "replan/environments/free_space.hpp"

#include <algorithm>
#include <cstddef>

namespace replan {

bool point_in_boxes(const Vec2& p, const std::vector<Box2>& boxes) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Box2& b) { return b.contains(p); });
}

namespace {

// Sorted distinct grid coordinates on one axis: the bounds and every box edge inside them.
std::vector<double> grid_lines(const Box2& bounds, const std::vector<Box2>& boxes, int axis) {
  std::vector<double> v{bounds.lo[axis], bounds.hi[axis]};
  for (const auto& b : boxes)
    for (double c : {b.lo[axis], b.hi[axis]})
      if (c > bounds.lo[axis] && c < bounds.hi[axis]) v.push_back(c);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Index of the cell on one axis whose closed interval contains c (lines are sorted).
std::size_t cell_of(const std::vector<double>& lines, double c) {
  auto it = std::upper_bound(lines.begin(), lines.end(), c);
  std::size_t i = static_cast<std::size_t>(it - lines.begin());
  i = i == 0 ? 0 : i - 1;
  return std::min(i, lines.size() - 2);
}

}  // namespace

bool path_exists(const Box2& bounds, const std::vector<Box2>& boxes, const Vec2& start, const Vec2& goal) {
  if (!bounds.contains(start) || !bounds.contains(goal)) return false;
  if (point_in_boxes(start, boxes) || point_in_boxes(goal, boxes)) return false;
  const auto xs = grid_lines(bounds, boxes, 0);
  const auto ys = grid_lines(bounds, boxes, 1);
  const std::size_t nx = xs.size() - 1, ny = ys.size() - 1;
  if (nx == 0 || ny == 0) return false;  // degenerate bounds
  // A cell is free when its centre is outside every box (edges lie on grid lines).
  std::vector<char> free(nx * ny, 0);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      free[i * ny + j] = !point_in_boxes({0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1])}, boxes);
  // A free point lies in the closure of a free cell; pick the cell containing it (all cells
  // touching a free point are free, as the free set is open).
  const std::size_t s = cell_of(xs, start[0]) * ny + cell_of(ys, start[1]);
  const std::size_t g = cell_of(xs, goal[0]) * ny + cell_of(ys, goal[1]);
  if (!free[s] || !free[g]) return false;
  auto cell_centre = [&](std::size_t c) {
    const std::size_t i = c / ny, j = c % ny;
    return Vec2{0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1])};
  };
  // Midpoint of the edge between 4-neighbour cells c and n (the centres differ on one axis).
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
    // Join two free cells only when their shared edge is free too: a zero-thickness box
    // lies on a grid line and covers no cell centre, yet it separates the cells.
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

}  // namespace replan
