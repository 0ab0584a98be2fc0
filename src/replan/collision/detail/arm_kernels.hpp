#pragma once
// The table of one instruction set's arm-check kernels, one entry per compiled dimension: what
// ArmChecker<D> calls. Each kernel translation unit (collision/arm_kernels.cpp, compiled once
// per instruction set) defines one arm_kernels_<isa>() function.
#include <array>

#include "replan/collision/arm_check_data.hpp"
#include "replan/collision/arm_dims.hpp"
#include "replan/collision/simd_kernels.hpp"
#include "replan/geometry/vec.hpp"

namespace replan::detail {

template <int D>
struct ArmKernelTable {
  bool (*state_free)(const ArmCheckData&, const Vec<D>&);
  bool (*motion_free)(const ArmCheckData&, const Vec<D>&, const Vec<D>&);
  bool (*motion_free_at)(const ArmCheckData&, const Vec<D>&, const Vec<D>&, int);
  // Collision-free flags of n configurations (row-major, D values each), a block at a time.
  void (*states_free)(const ArmCheckData&, const double* q, std::size_t n, bool* free);
};

// Every kernel is compiled for the dimensions of REPLAN_ARM_DIMS (collision/arm_dims.hpp).

struct ArmKernelSet {
  SimdKernelInfo info;
  std::array<const void*, kMaxArmJoints + 1> tables{};  // tables[D]: ArmKernelTable<D>, or null

  template <int D>
  const ArmKernelTable<D>* table() const {
    return static_cast<const ArmKernelTable<D>*>(tables[D]);
  }
};

const ArmKernelSet& arm_kernels_sse2();
const ArmKernelSet& arm_kernels_avx();
const ArmKernelSet& arm_kernels_avx2();
const ArmKernelSet& arm_kernels_avx512();
const ArmKernelSet& arm_kernels_neon();
const ArmKernelSet& arm_kernels_generic();

// The kernel set named `name` (one of available_simd_kernels()); throws replan::Error otherwise.
const ArmKernelSet& arm_kernel_set(std::string_view name);
// default_simd_kernel()'s set.
const ArmKernelSet& default_arm_kernel_set();

}  // namespace replan::detail
