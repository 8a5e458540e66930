// Fixed point (core/fixed.h): the snapping rule (nearest, ties to even, as llvmpipe's lrint)
// and the exact floor/ceil division the rasterizers share.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <random>

#include "core/fixed.h"

using namespace candela;

TEST(Snap, TiesGoToTheEvenSubpixel) {
  // x * 256 lands exactly half-way between two integers: the even one wins, on both sides of 0.
  constexpr double kHalf = 0.5 / kSubpixelOne;
  EXPECT_EQ(snap_to_fixed(kHalf), 0);
  EXPECT_EQ(snap_to_fixed(3 * kHalf), 2);
  EXPECT_EQ(snap_to_fixed(5 * kHalf), 2);
  EXPECT_EQ(snap_to_fixed(7 * kHalf), 4);
  EXPECT_EQ(snap_to_fixed(-kHalf), 0);
  EXPECT_EQ(snap_to_fixed(-3 * kHalf), -2);
  EXPECT_EQ(snap_to_fixed(-5 * kHalf), -2);
  // A window coordinate 1/512 pixel past pixel 100's left edge: lround would give 25601.
  EXPECT_EQ(snap_to_fixed(100 + kHalf), 100 * kSubpixelOne);
  EXPECT_EQ(snap_to_fixed(100 + 3 * kHalf), 100 * kSubpixelOne + 2);
}

TEST(Snap, NonTiesRoundToNearestAndGridPointsAreExact) {
  EXPECT_EQ(snap_to_fixed(0.49 / kSubpixelOne), 0);
  EXPECT_EQ(snap_to_fixed(0.51 / kSubpixelOne), 1);
  EXPECT_EQ(snap_to_fixed(-0.51 / kSubpixelOne), -1);
  EXPECT_EQ(snap_to_fixed(-0.49 / kSubpixelOne), 0);
  for (int k = -70000; k <= 70000; k += 7) EXPECT_EQ(snap_to_fixed(k / 256.0), k);
}

TEST(Snap, AgreesWithLrintInTheDefaultRoundingMode) {
  // llvmpipe snaps with lrint, which rounds to nearest-even in the default mode; ours must not
  // depend on the mode but must agree with it there, on ties and everywhere else.
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(-8 * kMaxImageSize * 512, 8 * kMaxImageSize * 512);
  std::uniform_real_distribution<double> any(-2.0 * kMaxImageSize, 2.0 * kMaxImageSize);
  for (int i = 0; i < 100000; ++i) {
    const double tie = grid(rng) / 512.0;  // every odd value is a tie
    EXPECT_EQ(snap_to_fixed(tie), std::lrint(tie * kSubpixelOne)) << tie;
    const double v = any(rng);
    EXPECT_EQ(snap_to_fixed(v), std::lrint(v * kSubpixelOne)) << v;
  }
  // A changed rounding mode changes lrint, not the snapping rule.
  std::fesetround(FE_UPWARD);
  EXPECT_EQ(snap_to_fixed(0.5 / kSubpixelOne), 0);
  EXPECT_EQ(snap_to_fixed(0.2 / kSubpixelOne), 0);
  std::fesetround(FE_TONEAREST);
}

TEST(FixedDivision, FloorAndCeilAreExactForEverySign) {
  // The defining property, exact in 64 bits for these sizes: floor(n/d) * d <= n < (floor(n/d) + 1)
  // * d, and ceil(n/d) * d >= n > (ceil(n/d) - 1) * d, for small values exhaustively and for values
  // of the size edge functions reach (48 bits) at random.
  const auto check = [](int64_t n, int64_t d) {
    const int64_t f = floor_div(n, d), c = ceil_div(n, d);
    EXPECT_TRUE(f * d <= n && n < (f + 1) * d) << n << " / " << d;
    EXPECT_TRUE(c * d >= n && n > (c - 1) * d) << n << " / " << d;
    EXPECT_EQ(c - f, n % d == 0 ? 0 : 1) << n << " / " << d;
  };
  for (int64_t n = -600; n <= 600; ++n)
    for (int64_t d = 1; d <= 40; ++d) check(n, d);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int64_t> big(-(int64_t{1} << 48), int64_t{1} << 48);
  std::uniform_int_distribution<int64_t> den(1, int64_t{1} << 30);
  for (int i = 0; i < 100000; ++i) check(big(rng), den(rng));
  EXPECT_EQ(floor_div(-1, 256), -1);
  EXPECT_EQ(ceil_div(-1, 256), 0);
  EXPECT_EQ(floor_div(-256, 256), -1);
  EXPECT_EQ(ceil_div(255, 256), 1);
}
