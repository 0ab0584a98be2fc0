#pragma once
// Convex polygons that bound one sensed obstacle piece (rectangle ∩ disc) from inside and
// from outside. Only the arcs of the circle that lie inside the rectangle are curved; they get
// vertices every `step` radians (or less), the straight parts keep their two end points.
//   inner: vertices on the piece's boundary, so the polygon lies inside the piece;
//   outer: the arcs replaced by circumscribed tangent chains, computed for the piece grown by
//          `clearance` (rectangle grown by it on every side, radius + clearance), so every
//          point within `clearance` of the piece lies in the polygon.
// Polygons are counter-clockwise vertex lists without a repeated closing vertex; an empty list
// means the polygon has no area (a piece that is only a point or a segment).
#include <vector>

#include "replan/environments/sensed_view.hpp"

namespace replan::oracle {

using Polygon = std::vector<Vec2>;

// Angular step (radians) of the arcs' vertices that keeps the polygon-vs-circle distance of a
// disc of radius r at most `sagitta`: r (1 - cos(step / 2)) = sagitta.
double arc_step_for_sagitta(double radius, double sagitta);

void inner_polygon(const SensedView::Piece& piece, double step, Polygon& out);
void outer_polygon(const SensedView::Piece& piece, double step, double clearance, Polygon& out);

}  // namespace replan::oracle
