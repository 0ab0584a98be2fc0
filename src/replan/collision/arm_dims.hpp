#pragma once
// The joint counts the arm pipeline is compiled for: the checker's SIMD kernels, the arm
// planners, the MotionBenchMaker benchmark and the replanning loop are templates over the
// dimension D, instantiated once for each count listed here (the one place to add one).
// dispatch_arm_dim turns a loaded robot's joint count into that compile-time D.
#include <string>
#include <type_traits>

#include "replan/core/error.hpp"

// X(D) once per compiled joint count.
#define REPLAN_ARM_DIMS(X) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11) X(12) X(13) X(14)

namespace replan {

#define REPLAN_ARM_DIM_ENTRY(D) D,
inline constexpr int kArmDims[] = {REPLAN_ARM_DIMS(REPLAN_ARM_DIM_ENTRY)};
#undef REPLAN_ARM_DIM_ENTRY

inline constexpr bool arm_dim_compiled(int dof) {
  for (const int d : kArmDims)
    if (d == dof) return true;
  return false;
}

// "2, 3, ..., 14": for messages.
inline std::string compiled_arm_dims() {
  std::string s;
  for (const int d : kArmDims) s += (s.empty() ? "" : ", ") + std::to_string(d);
  return s;
}

// f(std::integral_constant<int, dof>{}) for a compiled dof; otherwise replan::Error saying
// `what` has `dof` joints and which counts are compiled. Every branch instantiates f, so f
// should call code that is instantiated elsewhere (the planners, run_mbm's per-dimension part).
template <class F>
decltype(auto) dispatch_arm_dim(int dof, const std::string& what, F&& f) {
  switch (dof) {
#define REPLAN_ARM_DIM_CASE(D) \
  case D:                      \
    return f(std::integral_constant<int, D>{});
    REPLAN_ARM_DIMS(REPLAN_ARM_DIM_CASE)
#undef REPLAN_ARM_DIM_CASE
    default:
      break;
  }
  throw Error(what + " has " + std::to_string(dof) + " movable joints; the arm pipeline is compiled for " +
              compiled_arm_dims() + " (REPLAN_ARM_DIMS in collision/arm_dims.hpp)");
}

}  // namespace replan
