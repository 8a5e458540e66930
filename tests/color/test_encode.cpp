// The one output encoder (color/encode.h): rows come out top first, each channel is the nearest
// 8-bit sRGB code of the exact transfer function, alpha is linear.
#include <gtest/gtest.h>

#include <cmath>

#include "color/encode.h"

using namespace candela;

TEST(Encode, NearestSrgbCodeRowsTopFirst) {
  const int w = 64, h = 3;
  const Image8 img = color::encode_srgb8(w, h, [](int x, int y) {
    const float v = (x + 0.5f) / w;
    return Color{v, y == 0 ? 1.0f : 0.0f, -1.0f};
  });
  ASSERT_EQ(img.channels, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &img.pixels[(size_t(y) * w + x) * 3];
      const float v = (x + 0.5f) / w;
      EXPECT_EQ(p[0], std::lround(255 * srgb_from_linear(v)));
      EXPECT_EQ(p[1], y == 0 ? 255 : 0);
      EXPECT_EQ(p[2], 0);  // clamped
    }
}

TEST(Encode, AlphaIsLinearAndColourStraight) {
  const Image8 img = color::encode_srgb8_alpha(2, 1, [](int x, int, float& a) {
    a = x == 0 ? 0.5f : 2.0f;
    return Color{0.5f, 0.5f, 0.5f};
  });
  ASSERT_EQ(img.channels, 4);
  EXPECT_EQ(img.pixels[3], 128);  // round(127.5)
  EXPECT_EQ(img.pixels[7], 255);
  EXPECT_EQ(img.pixels[0], std::lround(255 * srgb_from_linear(0.5f)));
}
