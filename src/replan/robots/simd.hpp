#pragma once
// SIMD lanes for the arm's collision checking: gcc vector types (no library), one float per
// lane. Every width W works on every target (gcc splits or merges registers), so tests
// instantiate all of them; simd::kNativeLanes is the width that fits the compile target: 16
// with AVX-512, 8 with AVX/AVX2, 4 with SSE2 or NEON, 1 otherwise.
//
// Everything here, and every template over W built on it (FK, sphere tests, the checker
// kernel, CAPT scans), lives in an inline namespace named after the instruction set the
// translation unit is compiled for (replan::simd_avx2, ...). Code compiled for two instruction
// sets therefore never shares a symbol: the run-time dispatch of a portable build
// (collision/simd_kernels.hpp) links kernels built with different -m flags side by side, and a
// program compiled with other flags than the library gets its own copies instead of silently
// calling code its CPU may not run. Code outside these namespaces has one layout for every
// instruction set.
#include <cstdint>

// The instruction set: REPLAN_SIMD_LEVEL 0 generic, 1 SSE2, 2 AVX, 3 AVX2 + FMA (x86-64-v3),
// 4 AVX-512 (x86-64-v4), 5 NEON. It follows the compile flags, unless a kernel translation
// unit sets it together with a matching `#pragma GCC target` region
// (collision/arm_kernels.cpp): gcc does not redefine __AVX2__ and friends inside such a region.
#define REPLAN_SIMD_INCLUDED 1
#if !defined(REPLAN_SIMD_LEVEL)
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__)
#define REPLAN_SIMD_LEVEL 4
#elif defined(__AVX2__) && defined(__FMA__)
#define REPLAN_SIMD_LEVEL 3
#elif defined(__AVX__)
#define REPLAN_SIMD_LEVEL 2
#elif defined(__SSE2__)
#define REPLAN_SIMD_LEVEL 1
#elif defined(__ARM_NEON)
#define REPLAN_SIMD_LEVEL 5
#else
#define REPLAN_SIMD_LEVEL 0
#endif
#endif

#if REPLAN_SIMD_LEVEL >= 1 && REPLAN_SIMD_LEVEL <= 4
#include <immintrin.h>
#endif

#if REPLAN_SIMD_LEVEL == 4
#define REPLAN_SIMD_ISA avx512
#define REPLAN_SIMD_NATIVE_LANES 16
#elif REPLAN_SIMD_LEVEL == 3
#define REPLAN_SIMD_ISA avx2
#define REPLAN_SIMD_NATIVE_LANES 8
#elif REPLAN_SIMD_LEVEL == 2
#define REPLAN_SIMD_ISA avx
#define REPLAN_SIMD_NATIVE_LANES 8
#elif REPLAN_SIMD_LEVEL == 1
#define REPLAN_SIMD_ISA sse2
#define REPLAN_SIMD_NATIVE_LANES 4
#elif REPLAN_SIMD_LEVEL == 5
#define REPLAN_SIMD_ISA neon
#define REPLAN_SIMD_NATIVE_LANES 4
#else
#define REPLAN_SIMD_ISA generic
#define REPLAN_SIMD_NATIVE_LANES 1
#endif

#define REPLAN_SIMD_CONCAT_(a, b) a##b
#define REPLAN_SIMD_CONCAT(a, b) REPLAN_SIMD_CONCAT_(a, b)
#define REPLAN_SIMD_STRING_(a) #a
#define REPLAN_SIMD_STRING(a) REPLAN_SIMD_STRING_(a)
// Opens and closes the instruction-set namespace inside namespace replan.
#define REPLAN_SIMD_NAMESPACE_BEGIN inline namespace REPLAN_SIMD_CONCAT(simd_, REPLAN_SIMD_ISA) {
#define REPLAN_SIMD_NAMESPACE_END }

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN
namespace simd {

inline constexpr int kNativeLanes = REPLAN_SIMD_NATIVE_LANES;
inline constexpr const char* kIsaName = REPLAN_SIMD_STRING(REPLAN_SIMD_ISA);

// gcc drops vector_size on dependent aliases, so each width is spelled out.
template <int W>
struct Types;
template <>
struct Types<1> {
  typedef float F __attribute__((vector_size(4)));
  typedef std::int32_t I __attribute__((vector_size(4)));
};
template <>
struct Types<4> {
  typedef float F __attribute__((vector_size(16)));
  typedef std::int32_t I __attribute__((vector_size(16)));
};
template <>
struct Types<8> {
  typedef float F __attribute__((vector_size(32)));
  typedef std::int32_t I __attribute__((vector_size(32)));
};
template <>
struct Types<16> {
  typedef float F __attribute__((vector_size(64)));
  typedef std::int32_t I __attribute__((vector_size(64)));
};

template <int W>
using F = typename Types<W>::F;  // W floats
template <int W>
using M = typename Types<W>::I;  // W lane masks: -1 (true) or 0

template <int W>
inline F<W> broadcast(float v) {
  return F<W>{} + v;
}

// Lane index 0, 1, ..., W-1 as floats.
template <int W>
inline F<W> iota() {
  F<W> r{};
  for (int i = 0; i < W; ++i) r[i] = static_cast<float>(i);
  return r;
}

template <int W>
inline F<W> min(F<W> a, F<W> b) {
  return a < b ? a : b;
}
template <int W>
inline F<W> max(F<W> a, F<W> b) {
  return a > b ? a : b;
}

template <int W>
inline F<W> sqrt(F<W> v) {
#if REPLAN_SIMD_LEVEL == 4
  if constexpr (W == 16)
    return reinterpret_cast<F<W>>(
        _mm512_maskz_sqrt_ps(0xFFFF, reinterpret_cast<__m512>(v)));  // (maskz: no gcc 12 false warning)
#endif
#if REPLAN_SIMD_LEVEL >= 2 && REPLAN_SIMD_LEVEL <= 4
  if constexpr (W == 8) return reinterpret_cast<F<W>>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
#endif
#if REPLAN_SIMD_LEVEL >= 1 && REPLAN_SIMD_LEVEL <= 4
  if constexpr (W == 4) return reinterpret_cast<F<W>>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#endif
  F<W> r;
  for (int i = 0; i < W; ++i) r[i] = __builtin_sqrtf(v[i]);
  return r;
}

// One bit per lane that is set in m.
template <int W>
inline std::uint32_t bits(M<W> m) {
#if REPLAN_SIMD_LEVEL == 4
  if constexpr (W == 16) {
    const __m512i v = reinterpret_cast<__m512i>(m);
    return _mm512_test_epi32_mask(v, v);
  }
#endif
#if REPLAN_SIMD_LEVEL >= 2 && REPLAN_SIMD_LEVEL <= 4
  if constexpr (W == 8) return static_cast<std::uint32_t>(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#endif
#if REPLAN_SIMD_LEVEL >= 1 && REPLAN_SIMD_LEVEL <= 4
  if constexpr (W == 4) return static_cast<std::uint32_t>(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#endif
  std::uint32_t r = 0;
  for (int i = 0; i < W; ++i) r |= (m[i] != 0 ? 1u : 0u) << i;
  return r;
}

template <int W>
inline bool any(M<W> m) {
  return bits<W>(m) != 0;
}

template <int W>
inline constexpr std::uint32_t all_bits() {
  return W == 32 ? ~0u : (1u << W) - 1u;
}

// sin and cos of every lane, float accuracy (about 1e-7 absolute) for |x| < 1e5: Cody-Waite
// reduction by pi/2, minimax polynomials on [-pi/4, pi/4], quadrant fix-up by selects.
template <int W>
inline void sincos(F<W> x, F<W>& s_out, F<W>& c_out) {
  const F<W> magic = broadcast<W>(12582912.0f);  // 1.5 * 2^23: adding it rounds to an integer
  const F<W> jf = (x * 0.636619772367581343f + magic) - magic;
  const F<W> y = ((x - jf * 1.5703125f) - jf * 4.837512969970703125e-4f) - jf * 7.54978995489188216e-8f;
  const M<W> j = __builtin_convertvector(jf, M<W>);
  const F<W> z = y * y;
  const F<W> s = y + y * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
  const F<W> c = 1.0f - 0.5f * z +
                 z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
  const M<W> swap = (j & 1) != 0;
  F<W> sn = swap ? c : s;
  F<W> cs = swap ? s : c;
  sn = (j & 2) != 0 ? -sn : sn;
  cs = ((j + 1) & 2) != 0 ? -cs : cs;
  s_out = sn;
  c_out = cs;
}

}  // namespace simd
REPLAN_SIMD_NAMESPACE_END
}  // namespace replan
