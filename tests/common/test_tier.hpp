#pragma once
// Test tiers. CI runs the whole suite in Release, and again under the sanitizers, which slow the
// planner and the smoother 10-20x. The sanitizer stages set DQSD_TEST_TIER=fast: tests then use
// the small maps and smaller iteration budgets, and the large map is left to the Release stage,
// where it runs in full. The fast tier changes what is run, never what is asserted.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace dqsd::testing {

/// True when DQSD_TEST_TIER=fast (the sanitizer stages of .ci/run).
inline bool fast_tier() {
  const char* tier = std::getenv("DQSD_TEST_TIER");
  return tier != nullptr && std::string(tier) == "fast";
}

/// The iteration budget of a test: `full` in the full tier, `fast` in the fast one.
inline int tier_iterations(int full, int fast) {
  return fast_tier() ? fast : full;
}

}  // namespace dqsd::testing

/// Skips the current test in the fast tier (it runs in the Release stage), saying so.
#define DQSD_SKIP_IN_FAST_TIER(why)                                                        \
  do {                                                                                     \
    if (::dqsd::testing::fast_tier()) GTEST_SKIP() << "fast tier (sanitizers): " << (why); \
  } while (0)

/// Skips the current test in the fast tier when `cond` holds (a parameter the Release stage
/// covers).
#define DQSD_SKIP_IN_FAST_TIER_IF(cond, why)               \
  do {                                                     \
    if ((cond) && ::dqsd::testing::fast_tier())            \
      GTEST_SKIP() << "fast tier (sanitizers): " << (why); \
  } while (0)
