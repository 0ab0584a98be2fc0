#pragma once
// OMPL's view of replan's collision checker: a state validity checker and an exact motion
// validator over a SensedView, so OMPL's planners see exactly the obstacles replan's do.
// Included only by the bridge's sources (OMPL headers are not part of replan's interface).
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "replan/environments/sensed_view.hpp"

namespace replan::ompl_bridge {

// State <-> replan point, for OMPL's RealVectorStateSpace(2).
Vec2 to_vec(const ompl::base::State* s);
void set_state(ompl::base::State* s, const Vec2& p);

class ViewStateValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  ViewStateValidityChecker(const ompl::base::SpaceInformationPtr& si, const SensedView& view)
      : ompl::base::StateValidityChecker(si), view_(view) {}
  bool isValid(const ompl::base::State* s) const override { return view_.state_valid(to_vec(s)); }

 private:
  const SensedView& view_;
};

// The exact segment test (SensedView::motion_valid). The lastValid overload finds, by
// bisection on the segment, a point up to which the motion is valid (the exact test confirms
// the motion to it), as OMPL's contract asks: lastValid.second is its fraction of the way.
class ViewMotionValidator final : public ompl::base::MotionValidator {
 public:
  ViewMotionValidator(const ompl::base::SpaceInformationPtr& si, const SensedView& view)
      : ompl::base::MotionValidator(si), view_(view) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  const SensedView& view_;
};

}  // namespace replan::ompl_bridge
