// Limits, the memory budget and the checked conversions (core/limits.h, core/convert.h): sizes
// in text both ways, a budget that refuses the byte that passes it and names the input, and
// conversions that are defined for every double (values from files can be anything).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/convert.h"
#include "core/limits.h"

namespace candela {
namespace {

TEST(Limits, ParseBytesReadsUnitsAndRefusesNonsense) {
  EXPECT_EQ(parse_bytes("4G"), 4 * kGiB);
  EXPECT_EQ(parse_bytes("4GiB"), 4 * kGiB);
  EXPECT_EQ(parse_bytes("4gb"), 4 * kGiB);
  EXPECT_EQ(parse_bytes("512M"), 512 * kMiB);
  EXPECT_EQ(parse_bytes("64k"), 64 * kKiB);
  EXPECT_EQ(parse_bytes("1.5G"), 3 * kGiB / 2);
  EXPECT_EQ(parse_bytes("1000000"), 1000000u);
  EXPECT_EQ(parse_bytes("2T"), 2 * 1024 * kGiB);
  for (const char* bad : {"", "G", "-1G", "0", "4X", "1e9", "four", "99999999999T"})
    EXPECT_FALSE(parse_bytes(bad)) << bad;
}

TEST(Limits, FormatBytesIsReadable) {
  EXPECT_EQ(format_bytes(1), "1 byte");
  EXPECT_EQ(format_bytes(37), "37 bytes");
  EXPECT_EQ(format_bytes(3 * kKiB / 2), "1.5 KiB");
  EXPECT_EQ(format_bytes(512 * kMiB), "512 MiB");
  EXPECT_EQ(format_bytes(4 * kGiB), "4.0 GiB");
  EXPECT_EQ(format_bytes(UINT64_MAX), "more than 16 EiB");
}

TEST(Limits, BudgetRefusesThePassingByteAndNamesTheInput) {
  Budget b(Limits{.max_memory_bytes = 1000});
  EXPECT_TRUE(b.charge(600, "a.obj", "vertices"));
  EXPECT_TRUE(b.charge(400, "a.obj", "faces"));  // exactly the budget
  EXPECT_EQ(b.used(), 1000u);
  const Status over = b.charge(1, "tex.png", "texture of 2x2 pixels");
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().file, "tex.png");
  EXPECT_TRUE(over.error().limit);
  EXPECT_NE(over.error().message.find("texture of 2x2 pixels needs 1 byte"), std::string::npos)
      << over.error().message;
  EXPECT_NE(over.error().message.find("--max-memory"), std::string::npos);
  EXPECT_EQ(b.used(), 1000u);  // a refused charge is not counted
  // A count that overflowed on its way here is refused, not wrapped.
  EXPECT_FALSE(b.charge(saturating_mul(uint64_t{1} << 40, uint64_t{1} << 40), "x", "y"));
}

TEST(Limits, SaturatingArithmetic) {
  EXPECT_EQ(saturating_mul(uint64_t{1} << 32, uint64_t{1} << 32), UINT64_MAX);
  EXPECT_EQ(saturating_mul(0, UINT64_MAX), 0u);
  EXPECT_EQ(saturating_mul(3, 5), 15u);
  EXPECT_EQ(saturating_add(UINT64_MAX - 1, 5), UINT64_MAX);
  EXPECT_EQ(saturating_add(2, 3), 5u);
}

TEST(Convert, ToFloatSaturatesInsteadOfUndefinedBehaviour) {
  EXPECT_EQ(to_float(1e300), std::numeric_limits<float>::infinity());
  EXPECT_EQ(to_float(-1e300), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(to_float(0.5), 0.5f);
  EXPECT_TRUE(std::isnan(to_float(std::nan(""))));
}

TEST(Convert, IntegersFromAnyDouble) {
  EXPECT_EQ(clamp_to_int(1e300, 0, 100), 100);
  EXPECT_EQ(clamp_to_int(-1e300, 0, 100), 0);
  EXPECT_EQ(clamp_to_int(std::nan(""), -5, 5), -5);
  EXPECT_EQ(clamp_to_int(41.9, 0, 100), 41);
  EXPECT_EQ(exact_int<int>(7.0), 7);
  EXPECT_FALSE(exact_int<int>(7.5));
  EXPECT_FALSE(exact_int<int>(2147483648.0));
  EXPECT_EQ(exact_int<int>(-2147483648.0), INT32_MIN);
  EXPECT_FALSE(exact_int<int64_t>(9223372036854775808.0));  // 2^63
  EXPECT_FALSE(exact_int<uint32_t>(-1.0));
  EXPECT_FALSE(exact_int<int>(std::nan("")));
}

}  // namespace
}  // namespace candela
