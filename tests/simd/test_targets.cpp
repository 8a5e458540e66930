// The SIMD layer's target registry (src/simd/targets.h): at least one target runs, the list is
// best first, and forcing a target makes it the current one until the guard ends.
#include <gtest/gtest.h>

#include "simd/targets.h"

using namespace candela::simd;

TEST(SimdTargets, AtLeastOneTargetRunsAndForcingEachMakesItCurrent) {
  const std::vector<Target> all = available_targets();
  ASSERT_FALSE(all.empty());
  const Target best = current_target();
  EXPECT_EQ(best.bits, all.front().bits);
  for (const Target& t : all) {
    EXPECT_FALSE(t.name.empty());
    ScopedTarget force(t);
    EXPECT_EQ(current_target().bits, t.bits) << t.name;
  }
  EXPECT_EQ(current_target().bits, best.bits);
}
