// The arm-check kernels of one instruction set. Built once with the library's own flags (a
// build for one CPU), or, in a portable build, once per x86-64 level with
// REPLAN_KERNEL_LEVEL set: 1 SSE2, 3 AVX2 + FMA (x86-64-v3), 4 AVX-512 (x86-64-v4).
//
// The level is raised by a `#pragma GCC target` region around replan's SIMD headers, not by
// -m flags on the whole file: the standard library's and replan's other inline functions are
// then compiled at the baseline here as everywhere else, so the linker's choice among their
// copies can never hand baseline code an AVX-512 instruction. The SIMD code itself lives in an
// instruction-set namespace (robots/simd.hpp) and shares no symbol with other levels.
#include <cstddef>
#include <cstdint>

#include "replan/collision/arm_check_data.hpp"
#include "replan/collision/detail/arm_kernels.hpp"
#include "replan/geometry/vec.hpp"

#if defined(REPLAN_SIMD_INCLUDED)
#error "robots/simd.hpp must first be included inside the kernel's target region"
#endif

#if defined(REPLAN_KERNEL_LEVEL)
#define REPLAN_SIMD_LEVEL REPLAN_KERNEL_LEVEL
#pragma GCC push_options
#if REPLAN_KERNEL_LEVEL == 3
#pragma GCC target("sse3,ssse3,sse4.1,sse4.2,popcnt,avx,avx2,bmi,bmi2,f16c,fma,lzcnt,movbe,xsave")
#elif REPLAN_KERNEL_LEVEL == 4
#pragma GCC target( \
    "sse3,ssse3,sse4.1,sse4.2,popcnt,avx,avx2,bmi,bmi2,f16c,fma,lzcnt,movbe,xsave,avx512f,avx512bw,avx512cd,avx512dq,avx512vl")
#elif REPLAN_KERNEL_LEVEL != 1
#error "REPLAN_KERNEL_LEVEL must be 1, 3 or 4"
#endif
#endif

#include "replan/collision/arm_checker_kernel.hpp"

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN
namespace {

constexpr int W = simd::kNativeLanes;

template <int D>
bool state_free(const ArmCheckData& d, const Vec<D>& q) {
  return ArmCheckerKernel<D, W>(d).state_free(q);
}
template <int D>
bool motion_free(const ArmCheckData& d, const Vec<D>& a, const Vec<D>& b) {
  return ArmCheckerKernel<D, W>(d).motion_free(a, b);
}
template <int D>
bool motion_free_at(const ArmCheckData& d, const Vec<D>& a, const Vec<D>& b, int k) {
  return ArmCheckerKernel<D, W>(d).motion_free_at(a, b, k);
}
template <int D>
void states_free(const ArmCheckData& d, const double* q, std::size_t n, bool* free) {
  const ArmCheckerKernel<D, W> kernel(d);
  for (std::size_t first = 0; first < n; first += W) {
    typename ArmCheckerKernel<D, W>::Block b;
    for (int lane = 0; lane < W; ++lane) {
      const std::size_t i =
          first + static_cast<std::size_t>(lane) < n ? first + static_cast<std::size_t>(lane) : n - 1;
      for (int j = 0; j < D; ++j) b.q[j][lane] = static_cast<float>(q[i * D + static_cast<std::size_t>(j)]);
    }
    const std::uint32_t hit = kernel.block_collision_mask(b);
    for (int lane = 0; lane < W && first + static_cast<std::size_t>(lane) < n; ++lane)
      free[first + static_cast<std::size_t>(lane)] = ((hit >> lane) & 1u) == 0;
  }
}

template <int D>
constexpr detail::ArmKernelTable<D> kTable{&state_free<D>, &motion_free<D>, &motion_free_at<D>,
                                           &states_free<D>};

}  // namespace
REPLAN_SIMD_NAMESPACE_END
}  // namespace replan

// The entry point is baseline code: the registry may call it on any CPU to learn its name.
#if defined(REPLAN_KERNEL_LEVEL)
#pragma GCC pop_options
#endif

namespace replan::detail {

const ArmKernelSet& REPLAN_SIMD_CONCAT(arm_kernels_, REPLAN_SIMD_ISA)() {
  static const ArmKernelSet set = [] {
    ArmKernelSet s;
    s.info = {simd::kIsaName, simd::kNativeLanes};
#define REPLAN_ARM_KERNEL_ENTRY(D) s.tables[D] = &kTable<D>;
    REPLAN_ARM_DIMS(REPLAN_ARM_KERNEL_ENTRY)
#undef REPLAN_ARM_KERNEL_ENTRY
    return s;
  }();
  return set;
}

}  // namespace replan::detail
