#pragma once
// Which SIMD kernel the arm's checks run. A build for one CPU (-march=native, the default
// preset) compiles one kernel, for its compile target. A portable build (REPLAN_PORTABLE=ON,
// baseline x86-64 code) compiles one per x86-64 level: SSE2 (4 lanes), AVX2 + FMA (8 lanes,
// x86-64-v3) and AVX-512 (16 lanes, x86-64-v4), and picks the widest this CPU runs, once.
// The environment variable REPLAN_SIMD (a kernel name, or "auto") overrides the choice.
#include <string>
#include <string_view>
#include <vector>

namespace replan {

struct SimdKernelInfo {
  const char* name = "";  // instruction set: "sse2", "avx2", "avx512", "avx", "neon", "generic"
  int lanes = 1;          // configurations per block
};

// The kernels compiled into this build, widest first.
std::vector<SimdKernelInfo> compiled_simd_kernels();
// Those this CPU can run, widest first.
std::vector<SimdKernelInfo> available_simd_kernels();
// The kernel new checkers use: REPLAN_SIMD's, else the widest available (chosen once).
// Throws replan::Error when REPLAN_SIMD names no available kernel.
SimdKernelInfo default_simd_kernel();
// One line for `replan --version`: the kernel in use, those compiled, and the build kind.
std::string simd_kernel_summary();

}  // namespace replan
