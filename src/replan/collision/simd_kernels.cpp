#include "replan/collision/simd_kernels.hpp"

#include <cstdlib>
#include <string>

#include "replan/collision/detail/arm_kernels.hpp"
#include "replan/core/error.hpp"
#include "replan/robots/simd.hpp"

namespace replan {

namespace {

struct Entry {
  const detail::ArmKernelSet& (*set)();
  bool (*cpu_runs)();
};

[[maybe_unused]] bool always() { return true; }

#if defined(REPLAN_PORTABLE_KERNELS) && (defined(__x86_64__) || defined(__i386__))
bool cpu_v3() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
         __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c") &&
         __builtin_cpu_supports("movbe") && __builtin_cpu_supports("popcnt") &&
         __builtin_cpu_supports("sse4.2");
}
bool cpu_v4() {
  return cpu_v3() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}
// Widest first.
const Entry kEntries[] = {{&detail::arm_kernels_avx512, &cpu_v4},
                          {&detail::arm_kernels_avx2, &cpu_v3},
                          {&detail::arm_kernels_sse2, &always}};
#else
// One kernel, for the compile target: the binary runs only where that target does.
const Entry kEntries[] = {{&detail::REPLAN_SIMD_CONCAT(arm_kernels_, REPLAN_SIMD_ISA), &always}};
#endif

std::string names(const std::vector<SimdKernelInfo>& ks) {
  std::string s;
  for (const SimdKernelInfo& k : ks) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

const detail::ArmKernelSet* find_available(std::string_view name) {
  for (const Entry& e : kEntries)
    if (e.set().info.name == name && e.cpu_runs()) return &e.set();
  return nullptr;
}

const detail::ArmKernelSet& choose_default() {
  const char* env = std::getenv("REPLAN_SIMD");
  if (env != nullptr && *env != '\0' && std::string_view(env) != "auto") {
    if (const detail::ArmKernelSet* s = find_available(env)) return *s;
    throw Error("REPLAN_SIMD=" + std::string(env) + ": no such SIMD kernel on this CPU (available: " +
                names(available_simd_kernels()) + "; compiled: " + names(compiled_simd_kernels()) + ")");
  }
  for (const Entry& e : kEntries)
    if (e.cpu_runs()) return e.set();
  return kEntries[0].set();  // unreachable: the last entry always runs
}

}  // namespace

std::vector<SimdKernelInfo> compiled_simd_kernels() {
  std::vector<SimdKernelInfo> out;
  for (const Entry& e : kEntries) out.push_back(e.set().info);
  return out;
}

std::vector<SimdKernelInfo> available_simd_kernels() {
  std::vector<SimdKernelInfo> out;
  for (const Entry& e : kEntries)
    if (e.cpu_runs()) out.push_back(e.set().info);
  return out;
}

SimdKernelInfo default_simd_kernel() { return detail::default_arm_kernel_set().info; }

std::string simd_kernel_summary() {
  const SimdKernelInfo k = default_simd_kernel();
#if defined(REPLAN_PORTABLE_KERNELS)
  const char* kind = "portable build, chosen at run time";
#else
  const char* kind = "built for one CPU";
#endif
  return std::string("simd kernel: ") + k.name + " (" + std::to_string(k.lanes) +
         " lanes; compiled: " + names(compiled_simd_kernels()) + "; " + kind + ")";
}

namespace detail {

const ArmKernelSet& arm_kernel_set(std::string_view name) {
  if (const ArmKernelSet* s = find_available(name)) return *s;
  throw Error("no SIMD kernel '" + std::string(name) +
              "' on this CPU (available: " + names(available_simd_kernels()) + ")");
}

const ArmKernelSet& default_arm_kernel_set() {
  // Chosen once (thread-safe); a bad REPLAN_SIMD throws again at every call.
  static const ArmKernelSet& chosen = choose_default();
  return chosen;
}

}  // namespace detail
}  // namespace replan
