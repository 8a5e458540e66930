// The 3D checker (shading/checker.h) on ordinary and extreme inputs: the parity of
// floor(x) + floor(y) + floor(z) as before for coordinates an integer holds, and a defined
// answer (no integer overflow; the sanitizer build checks) for huge coordinates, tiny cells,
// infinities and NaN.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "shading/checker.h"

namespace candela::shading {
namespace {

scene::Material checkered(float size) {
  scene::Material m;
  m.color = {1, 1, 1};
  m.checker_color = {0, 0, 0};
  m.checker_size = size;
  return m;
}

bool dark(const scene::Material& m, Vec3 p) {
  return checker_color(m, p).x == 0;
}

TEST(Checker, ParityOfTheCellSum) {
  const scene::Material m = checkered(0.5f);
  EXPECT_FALSE(dark(m, {0.1f, 0.1f, 0.1f}));    // cell (0, 0, 0)
  EXPECT_TRUE(dark(m, {0.6f, 0.1f, 0.1f}));     // (1, 0, 0)
  EXPECT_FALSE(dark(m, {0.6f, 0.6f, 0.1f}));    // (1, 1, 0)
  EXPECT_TRUE(dark(m, {-0.1f, 0.1f, 0.1f}));    // (-1, 0, 0)
  EXPECT_FALSE(dark(m, {-0.1f, -0.1f, 0.1f}));  // (-1, -1, 0)
  EXPECT_TRUE(dark(m, {-0.6f, -0.1f, 0.1f}));   // (-2, -1, 0)
  EXPECT_TRUE(dark(m, {3.2f, 5.7f, -9.9f}));    // (6, 11, -20): odd
}

TEST(Checker, ExtremeValuesHaveADefinedAnswer) {
  const float inf = std::numeric_limits<float>::infinity();
  const scene::Material tiny = checkered(FLT_MIN);
  // 1e38 / FLT_MIN overflows to infinity; cells beyond 2^24 are even; none of it is UB.
  EXPECT_FALSE(dark(tiny, {1e38f, 1e38f, -1e38f}));
  EXPECT_FALSE(dark(checkered(1), {FLT_MAX, -FLT_MAX, 0}));
  EXPECT_FALSE(dark(checkered(1), {inf, -inf, 0}));
  EXPECT_FALSE(dark(checkered(1), {std::nanf(""), 0, 0}));
  EXPECT_TRUE(dark(checkered(1), {16777215.0f, 0, 0}));  // 2^24 - 1: odd, still exact
  EXPECT_FALSE(dark(checkered(1), {16777216.0f, 0, 0}));
  EXPECT_EQ(checker_color(checkered(0), {1, 2, 3}).x, 1.0f);  // off
}

}  // namespace
}  // namespace candela::shading
