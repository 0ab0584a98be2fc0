#pragma once
// The arm's motion validator: a robot (D movable joints) against a Scene, what the planners
// plan against. It satisfies MotionValidator<D> (planners/problem.hpp), allocates nothing per
// call, and has the same layout whatever the instruction set: each check goes through one
// indirect call to the SIMD kernel chosen when the checker is made (collision/simd_kernels.hpp;
// the kernel itself is arm_checker_kernel.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>

#include "replan/collision/arm_check_data.hpp"
#include "replan/collision/detail/arm_kernels.hpp"
#include "replan/collision/simd_kernels.hpp"
#include "replan/core/error.hpp"
#include "replan/geometry/vec.hpp"

namespace replan {

template <int D>
class ArmChecker {
 public:
  // Runs the default kernel (REPLAN_SIMD, else the widest this CPU runs).
  ArmChecker(const RobotModel& model, const Scene& scene, ArmCheckerParams params = {})
      : data_(model, scene, params, D) {
    select(detail::default_arm_kernel_set());
  }

  // Runs the kernel `name` (one of available_simd_kernels(); replan::Error otherwise).
  void use_kernel(std::string_view name) { select(detail::arm_kernel_set(name)); }
  const SimdKernelInfo& kernel() const { return info_; }

  // New obstacles (a new cloud each control cycle): the robot and parameters stay.
  void set_scene(const Scene& scene) { data_.set_scene(scene); }

  // Checks from now on pad the cloud by `padding`, in [cloud_padding_min, cloud_padding]: one
  // CAPT answers at several clearances (how far a replanning arm may evade).
  void set_cloud_padding(double padding);
  double cloud_padding() const { return data_.cloud_pad; }
  double min_cloud_padding() const { return data_.min_cloud_padding(); }

  const SphereRobot& robot() const { return data_.robot; }
  const CollisionEnvironment& environment() const { return data_.env; }
  const ArmCheckerParams& params() const { return data_.params; }
  const ArmCheckData& data() const { return data_; }  // what the kernels read

  bool in_limits(const Vec<D>& q) const {
    for (int j = 0; j < D; ++j)
      if (!(q[j] >= data_.robot.lower[static_cast<std::size_t>(j)] &&
            q[j] <= data_.robot.upper[static_cast<std::size_t>(j)]))
        return false;
    return true;
  }

  // Within the joint limits and free of collision.
  bool state_valid(const Vec<D>& q) const { return in_limits(q) && kernel_->state_free(data_, q); }

  // Both ends within the limits (so is the whole segment) and the motion free: certified,
  // every configuration on it, or discrete, every rake point with the motion padding
  // (ArmCheckerKernel::motion_free says how).
  bool motion_valid(const Vec<D>& a, const Vec<D>& b) const {
    return in_limits(a) && in_limits(b) && kernel_->motion_free(data_, a, b);
  }

  // The motion at k evenly spaced interior points t = i / (k + 1), i = 1..k (a sparse check
  // for EIT*: false means the motion certainly collides).
  bool motion_valid_at(const Vec<D>& a, const Vec<D>& b, int k) const {
    return in_limits(a) && in_limits(b) && kernel_->motion_free_at(data_, a, b, k);
  }

  // Collision-free flags of n configurations (row-major, D joint values each; limits not
  // checked), checked a SIMD block at a time.
  void states_free(const double* q, std::size_t n, bool* free) const {
    kernel_->states_free(data_, q, n, free);
  }

  // What a full motion check costs, in check points (EIT*'s effort heuristic): the certified
  // check's (ArmCheckData::certified_points) or the discrete rake's.
  double motion_effort(const Vec<D>& a, const Vec<D>& b) const {
    if (data_.params.certified) return data_.certified_points(a.x.data(), b.x.data(), info_.lanes);
    return std::max(1.0, std::ceil(distance(a, b) * data_.params.resolution)) + 1.0;
  }

 private:
  void select(const detail::ArmKernelSet& set) {
    const detail::ArmKernelTable<D>* t = set.template table<D>();
    if (t == nullptr)
      throw Error("arm checker: no SIMD kernel compiled for " + std::to_string(D) +
                  " joints (collision/detail/arm_kernels.hpp lists the dimensions)");
    kernel_ = t;
    info_ = set.info;
  }

  ArmCheckData data_;
  const detail::ArmKernelTable<D>* kernel_ = nullptr;
  SimdKernelInfo info_;
};

template <int D>
void ArmChecker<D>::set_cloud_padding(double padding) {
  if (!(padding >= data_.min_cloud_padding() - 1e-12 && padding <= data_.params.cloud_padding + 1e-12))
    throw Error("arm checker: cloud padding " + std::to_string(padding) +
                " is outside [cloud_padding_min, cloud_padding]");
  data_.cloud_pad = static_cast<float>(padding);
}

}  // namespace replan
