#include "replan/environments/sensed_view.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace replan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void SensedView::clear() {
  count_ = 0;
  for (auto* v :
       {&lo_x_, &lo_y_, &hi_x_, &hi_y_, &rect_lo_x_, &rect_lo_y_, &rect_hi_x_, &rect_hi_y_, &cx_, &cy_, &r2_})
    v->clear();
}

SensedView::Piece SensedView::piece(std::size_t i) const {
  const bool whole = r2_[i] == kInf;
  return {{{rect_lo_x_[i], rect_lo_y_[i]}, {rect_hi_x_[i], rect_hi_y_[i]}},
          {{cx_[i], cy_[i]}, whole ? kInf : std::sqrt(r2_[i])},
          whole};
}

void SensedView::add(const Box2& rect, const Disc& disc) {
  if (!intersects(rect, disc)) return;
  // Already known whole: nothing to add.
  for (std::size_t i = 0; i < count_; ++i)
    if (r2_[i] == kInf && rect_lo_x_[i] == rect.lo[0] && rect_lo_y_[i] == rect.lo[1] &&
        rect_hi_x_[i] == rect.hi[0] && rect_hi_y_[i] == rect.hi[1])
      return;
  if (count_ == lo_x_.size()) {
    // Grow by one block of empty boxes (lo = +inf > hi = -inf: never screened in).
    for (auto* v : {&lo_x_, &lo_y_}) v->resize(count_ + kBlock, kInf);
    for (auto* v : {&hi_x_, &hi_y_}) v->resize(count_ + kBlock, -kInf);
    for (auto* v : {&rect_lo_x_, &rect_lo_y_, &rect_hi_x_, &rect_hi_y_, &cx_, &cy_, &r2_})
      v->resize(count_ + kBlock, 0.0);
  }
  const bool whole = covers(disc, rect);
  const Box2 tight = whole ? rect : intersection(rect, disc.bounds());
  const std::size_t i = count_++;
  lo_x_[i] = tight.lo[0];
  lo_y_[i] = tight.lo[1];
  hi_x_[i] = tight.hi[0];
  hi_y_[i] = tight.hi[1];
  rect_lo_x_[i] = rect.lo[0];
  rect_lo_y_[i] = rect.lo[1];
  rect_hi_x_[i] = rect.hi[0];
  rect_hi_y_[i] = rect.hi[1];
  cx_[i] = disc.center[0];
  cy_[i] = disc.center[1];
  r2_[i] = whole ? kInf : disc.radius * disc.radius;
}

void SensedView::sense(const std::vector<Box2>& rects, const Disc& disc) {
  for (const auto& r : rects) add(r, disc);
}

void SensedView::exact_piece(std::size_t i, Box2& rect, Vec2& centre) const {
  rect = {{rect_lo_x_[i], rect_lo_y_[i]}, {rect_hi_x_[i], rect_hi_y_[i]}};
  centre = {cx_[i], cy_[i]};
}

bool SensedView::state_valid(const Vec2& p) const {
  if (!bounds_.contains(p)) return false;
  for (std::size_t i = 0; i < count_; ++i) {
    // The tight box lies inside the rectangle: inside it, only the disc remains to test.
    if (p[0] < lo_x_[i] || p[0] > hi_x_[i] || p[1] < lo_y_[i] || p[1] > hi_y_[i]) continue;
    const double dx = p[0] - cx_[i], dy = p[1] - cy_[i];
    if (dx * dx + dy * dy <= r2_[i]) return false;
  }
  return true;
}

std::uint32_t SensedView::screen_block(std::size_t base, double x0, double x1, double y0, double y1) const {
  // kBlock lanes at once with the compiler's vector types (AVX-512: one register per array;
  // AVX2: two), no branches; the result has bit j set when piece base + j may be hit.
  using Lanes = double __attribute__((vector_size(kBlock * sizeof(double))));
  Lanes lx, ly, hx, hy;
  std::memcpy(&lx, &lo_x_[base], sizeof lx);
  std::memcpy(&ly, &lo_y_[base], sizeof ly);
  std::memcpy(&hx, &hi_x_[base], sizeof hx);
  std::memcpy(&hy, &hi_y_[base], sizeof hy);
  const auto hit = (hx >= x0) & (lx <= x1) & (hy >= y0) & (ly <= y1);  // lanes: -1 or 0
  std::uint32_t mask = 0;
  for (std::size_t j = 0; j < kBlock; ++j) mask |= static_cast<std::uint32_t>(hit[j] & 1) << j;
  return mask;
}

bool SensedView::motion_valid(const Vec2& a, const Vec2& b) const {
  if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
  const double sx0 = std::min(a[0], b[0]), sx1 = std::max(a[0], b[0]);
  const double sy0 = std::min(a[1], b[1]), sy1 = std::max(a[1], b[1]);
  const std::size_t n = lo_x_.size();  // a multiple of kBlock
  for (std::size_t base = 0; base < n; base += kBlock) {
    const std::uint32_t mask = screen_block(base, sx0, sx1, sy0, sy1);
    for (std::uint32_t m = mask; m != 0; m &= m - 1) {
      const std::size_t i = base + static_cast<std::size_t>(std::countr_zero(m));
      Box2 rect;
      Vec2 c;
      exact_piece(i, rect, c);
      double t0, t1;
      if (clip_segment(a, b, rect, t0, t1) && squared_distance_to_subsegment(a, b, t0, t1, c) <= r2_[i])
        return false;
    }
  }
  return true;
}

}  // namespace replan
