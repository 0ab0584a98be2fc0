#include "replan/environments/sensed_view.hpp"

#include <algorithm>
#include <limits>

namespace replan {

void SensedView::clear() {
  for (auto* v : {&lo_x_, &lo_y_, &hi_x_, &hi_y_, &rect_lo_x_, &rect_lo_y_, &rect_hi_x_,
                  &rect_hi_y_, &cx_, &cy_, &r2_})
    v->clear();
}

void SensedView::add(const Box2& rect, const Disc& disc) {
  if (!intersects(rect, disc)) return;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Already known whole: nothing to add.
  for (std::size_t i = 0; i < r2_.size(); ++i)
    if (r2_[i] == inf && rect_lo_x_[i] == rect.lo[0] && rect_lo_y_[i] == rect.lo[1] &&
        rect_hi_x_[i] == rect.hi[0] && rect_hi_y_[i] == rect.hi[1])
      return;
  const bool whole = covers(disc, rect);
  const Box2 tight = whole ? rect : intersection(rect, disc.bounds());
  lo_x_.push_back(tight.lo[0]);
  lo_y_.push_back(tight.lo[1]);
  hi_x_.push_back(tight.hi[0]);
  hi_y_.push_back(tight.hi[1]);
  rect_lo_x_.push_back(rect.lo[0]);
  rect_lo_y_.push_back(rect.lo[1]);
  rect_hi_x_.push_back(rect.hi[0]);
  rect_hi_y_.push_back(rect.hi[1]);
  cx_.push_back(disc.center[0]);
  cy_.push_back(disc.center[1]);
  r2_.push_back(whole ? inf : disc.radius * disc.radius);
}

void SensedView::sense(const std::vector<Box2>& rects, const Disc& disc) {
  for (const auto& r : rects) add(r, disc);
}

bool SensedView::state_valid(const Vec2& p) const {
  if (!bounds_.contains(p)) return false;
  const std::size_t n = r2_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p[0] < rect_lo_x_[i] || p[0] > rect_hi_x_[i] || p[1] < rect_lo_y_[i] ||
        p[1] > rect_hi_y_[i])
      continue;
    const double dx = p[0] - cx_[i], dy = p[1] - cy_[i];
    if (dx * dx + dy * dy <= r2_[i]) return false;
  }
  return true;
}

bool SensedView::motion_valid(const Vec2& a, const Vec2& b) const {
  if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
  const double sx0 = std::min(a[0], b[0]), sx1 = std::max(a[0], b[0]);
  const double sy0 = std::min(a[1], b[1]), sy1 = std::max(a[1], b[1]);
  const std::size_t n = r2_.size();
  for (std::size_t i = 0; i < n; ++i) {
    // Screening: the segment's box against the piece's tight box.
    if (hi_x_[i] < sx0 || lo_x_[i] > sx1 || hi_y_[i] < sy0 || lo_y_[i] > sy1) continue;
    const Box2 rect{{rect_lo_x_[i], rect_lo_y_[i]}, {rect_hi_x_[i], rect_hi_y_[i]}};
    double t0, t1;
    if (!clip_segment(a, b, rect, t0, t1)) continue;
    if (squared_distance_to_subsegment(a, b, t0, t1, {cx_[i], cy_[i]}) <= r2_[i]) return false;
  }
  return true;
}

}  // namespace replan
