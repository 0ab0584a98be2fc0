#pragma once
// What the robot knows: the obstacles intersected with the union of its sensed discs. Each
// known obstacle piece is (rectangle, disc) = rectangle ∩ disc; a segment collides iff it
// meets some piece. This is the motion validator every 2D planner calls, millions of times a
// run, so the pieces are stored structure-of-arrays and screened by their tight bounding box
// before the exact test. Unsensed space is free; everything outside the bounds is invalid.
//
// Boundary rule: obstacles are closed. A segment that touches a piece's boundary (a rectangle
// edge inside a disc, or the disc's arc inside a rectangle) collides.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "replan/geometry/segment.hpp"

namespace replan {

class SensedView {
 public:
  explicit SensedView(Box2 bounds = {{-1.0, -1.0}, {1.0, 1.0}}) : bounds_(bounds) {}

  void clear();
  // Adds rect ∩ disc when it is non-empty. A rectangle that one disc covers entirely becomes a
  // plain rectangle piece, and later pieces of an already covered rectangle are dropped.
  void add(const Box2& rect, const Disc& disc);
  // Senses every rectangle in `rects` with `disc`.
  void sense(const std::vector<Box2>& rects, const Disc& disc);

  const Box2& bounds() const { return bounds_; }
  std::size_t piece_count() const { return count_; }

  // One known obstacle piece: rect ∩ disc, or the whole rectangle when `whole` (then the
  // disc's radius is +inf). For planners and oracles that need the geometry itself.
  struct Piece {
    Box2 rect;
    Disc disc;
    bool whole;
  };
  Piece piece(std::size_t i) const;

  bool state_valid(const Vec2& p) const;
  bool motion_valid(const Vec2& a, const Vec2& b) const;

 private:
  // Pieces are screened kBlock at a time: the bounding-box tests of a block compile to SIMD
  // compares with no branches; only the pieces whose box meets the segment's get the exact
  // test. The screening arrays are padded to a multiple of kBlock with empty boxes.
  static constexpr std::size_t kBlock = 8;
  void exact_piece(std::size_t i, Box2& rect, Vec2& centre) const;
  // Bit j set when the tight box of piece base + j meets the box [x0, x1] x [y0, y1].
  std::uint32_t screen_block(std::size_t base, double x0, double x1, double y0, double y1) const;

  Box2 bounds_;
  std::size_t count_ = 0;
  // Tight bounding box of each piece (rectangle ∩ disc's box): the screening test.
  std::vector<double> lo_x_, lo_y_, hi_x_, hi_y_;
  // The piece itself: rectangle and disc (radius^2 = +inf for a fully covered rectangle).
  std::vector<double> rect_lo_x_, rect_lo_y_, rect_hi_x_, rect_hi_y_;
  std::vector<double> cx_, cy_, r2_;
};

}  // namespace replan
