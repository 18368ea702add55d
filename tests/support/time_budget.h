#pragma once

#include <chrono>

// Timing assertions ("Ctrl-C stops the work within 1 s") hold for a normal build; a sanitizer
// build runs the same code 2-5 times slower (ASan + UBSan + libFuzzer coverage, measured
// 2.04 s for the 1-s simulate cancel), so there the budget is scaled rather than the check
// dropped. Detected from the compiler's own macros, not a CMake definition, so that turning
// it on recompiles nothing but the tests that use it.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RIVAGE_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define RIVAGE_TEST_SANITIZED 1
#endif
#endif

namespace rivage::testing {

#ifdef RIVAGE_TEST_SANITIZED
inline constexpr bool kSanitized = true;
inline constexpr int kTimeBudgetScale = 5;
#else
inline constexpr bool kSanitized = false;
inline constexpr int kTimeBudgetScale = 1;
#endif

// `budget` in a normal build, kTimeBudgetScale times it under sanitizers.
template <typename Rep, typename Period>
constexpr std::chrono::milliseconds TimeBudget(std::chrono::duration<Rep, Period> budget) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(budget) * kTimeBudgetScale;
}

// The same in seconds, for assertions on a measured double.
constexpr double TimeBudgetSeconds(double seconds) { return seconds * kTimeBudgetScale; }

}  // namespace rivage::testing
