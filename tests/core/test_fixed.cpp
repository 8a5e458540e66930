// Fixed point (core/fixed.h): the exact floor/ceil division the rasterizers share.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "core/fixed.h"

using namespace candela;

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
