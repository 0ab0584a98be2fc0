#pragma once
// Whether this test binary runs under AddressSanitizer: g++ defines __SANITIZE_ADDRESS__, clang
// answers __has_feature(address_sanitizer). Tests of time or memory scale or skip by it.
namespace replan::testing_support {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace replan::testing_support
