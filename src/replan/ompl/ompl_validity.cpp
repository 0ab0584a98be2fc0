#include "replan/ompl/internal/ompl_validity.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace replan::ompl_bridge {

using RealState = ompl::base::RealVectorStateSpace::StateType;

Vec2 to_vec(const ompl::base::State* s) {
  const auto* r = s->as<RealState>();
  return {r->values[0], r->values[1]};
}

void set_state(ompl::base::State* s, const Vec2& p) {
  auto* r = s->as<RealState>();
  r->values[0] = p[0];
  r->values[1] = p[1];
}

bool ViewMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  // OMPL's contract: s1 is valid; the motion includes s2.
  const bool ok = view_.motion_valid(to_vec(s1), to_vec(s2));
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool ViewMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                      std::pair<ompl::base::State*, double>& lastValid) const {
  const Vec2 a = to_vec(s1), b = to_vec(s2);
  if (view_.motion_valid(a, b)) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // Largest fraction t (to 1e-6 of the segment) with a valid motion a -> a + t (b - a).
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    (view_.motion_valid(a, lerp(a, b, mid)) ? lo : hi) = mid;
  }
  if (lastValid.first != nullptr) set_state(lastValid.first, lerp(a, b, lo));
  lastValid.second = lo;
  return false;
}

}  // namespace replan::ompl_bridge
