#pragma once
// Bounds that tests put on time, stated per build type. The sanitizer build
// (the debug preset: -O0, ASan + UBSan) runs gooch's own code several times
// slower than the release build, while Mesa, OpenImageIO and assimp, not
// instrumented, run at their usual speed; a test binary and the gooch it
// runs are always built the same way. Bounds on memory are not scaled: they
// hold in both builds as stated (ASan's shadow and redzones stay small next
// to them), and docs/sanitizers.md gives the peaks measured in each.
namespace gooch::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif
#else
inline constexpr bool kSanitizerBuild = false;
#endif

// How much longer anything may take in this build than the release build's
// bound says: GOOCH_TEST_TIME_FACTOR (cmake/GoochTesting.cmake, which scales
// the CTest timeouts by the same), 4 under the sanitizers, 1 otherwise.
#ifndef GOOCH_TEST_TIME_FACTOR
#define GOOCH_TEST_TIME_FACTOR 1
#endif
inline constexpr unsigned kTimeFactor = GOOCH_TEST_TIME_FACTOR;

}  // namespace gooch::testing
