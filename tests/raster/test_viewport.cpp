// Tests of stage 5, the divide by w and the viewport map (raster/geometry/viewport.h): NDC
// corners on window corners, the pixel-centre convention in fixed point, depth, 1/w, and the
// vertices reported unusable.
#include <gtest/gtest.h>

#include <limits>

#include "core/fixed.h"
#include "raster/geometry/viewport.h"
#include "scene/camera.h"

namespace candela::raster {
namespace {

ClipVertex vertex(float x, float y, float z, float w = 1) {
  ClipVertex v{};
  v.pos = {x, y, z, w};
  return v;
}

constexpr Viewport kVp{640, 480};

TEST(ToWindow, NdcCornersMapToWindowCorners) {
  for (const float w : {1.0f, 2.0f, 0.125f, 3.0f}) {
    WindowVertex lo, hi;
    ASSERT_TRUE(to_window(vertex(-w, -w, -w, w), kVp, 0, lo));
    ASSERT_TRUE(to_window(vertex(w, w, w, w), kVp, 0, hi));
    EXPECT_EQ(lo.x, 0);
    EXPECT_EQ(lo.y, 0);
    EXPECT_EQ(lo.z, 0.0f);
    EXPECT_EQ(hi.x, 640 * kSubpixelOne);
    EXPECT_EQ(hi.y, 480 * kSubpixelOne);  // y up: NDC +1 is the top of the window
    EXPECT_EQ(hi.z, 1.0f);
    WindowVertex mid;
    ASSERT_TRUE(to_window(vertex(0, 0, 0, w), kVp, 0, mid));
    EXPECT_EQ(mid.x, 320 * kSubpixelOne);
    EXPECT_EQ(mid.y, 240 * kSubpixelOne);
    EXPECT_EQ(mid.z, 0.5f);
  }
}

TEST(ToWindow, PixelCentreConvention) {
  // The NDC point of window (0.5, 0.5), the lower-left pixel's centre, snaps to (128, 128).
  WindowVertex v;
  ASSERT_TRUE(to_window(vertex(1.0f / 640 - 1, 1.0f / 480 - 1, 0), kVp, 0, v));
  EXPECT_EQ(v.x, kSubpixelHalf);
  EXPECT_EQ(v.y, kSubpixelHalf);
  EXPECT_EQ(v.x, pixel_center_fixed(0));
  // Every pixel centre i + 0.5 snaps to pixel_center_fixed(i).
  for (int i = 0; i < 640; i += 37) {
    const float x_ndc = (2.0f * i + 1) / 640 - 1;
    ASSERT_TRUE(to_window(vertex(x_ndc, 0, 0), kVp, 0, v));
    EXPECT_EQ(v.x, pixel_center_fixed(i)) << i;
  }
}

TEST(ToWindow, DepthInverseWAndVaryings) {
  WindowVertex v;
  ClipVertex c = vertex(0.5f, -1, 1, 2);
  c.var[0] = 3.5f, c.var[1] = -7;
  ASSERT_TRUE(to_window(c, kVp, 2, v));
  EXPECT_EQ(v.inv_w, 0.5f);
  EXPECT_EQ(v.z, 0.75f);  // z_ndc 0.5
  EXPECT_EQ(v.x, 400 * kSubpixelOne);
  EXPECT_EQ(v.y, 120 * kSubpixelOne);
  EXPECT_EQ(v.var[0], 3.5f);  // carried unchanged, not divided by w
  EXPECT_EQ(v.var[1], -7.0f);

  // A perspective camera maps its near plane to depth 0 and far plane to depth 1.
  const Mat4 proj = scene::perspective(60, 4.0f / 3, 0.5f, 50);
  const auto depth = [&](float z_view) {
    const Vec4 p = proj * Vec4{0.1f, 0.2f, z_view, 1};
    WindowVertex out;
    EXPECT_TRUE(to_window(vertex(p.x, p.y, p.z, p.w), kVp, 0, out));
    return out.z;
  };
  EXPECT_NEAR(depth(-0.5f), 0.0f, 1e-6);
  EXPECT_NEAR(depth(-50), 1.0f, 1e-6);
  EXPECT_LT(depth(-1), depth(-2));  // increasing with distance
}

TEST(ToWindow, RoundOffJustOutsideIsFine) {
  // Clipped vertices can lie a few ulps outside; they map a hair outside the window.
  WindowVertex v;
  ASSERT_TRUE(to_window(vertex(1 + 1e-6f, -1 - 1e-6f, 1 + 1e-6f), kVp, 0, v));
  EXPECT_EQ(v.x, 640 * kSubpixelOne);
  EXPECT_EQ(v.y, 0);
  EXPECT_GE(v.z, 1.0f);
}

TEST(ToWindow, UnusableVertices) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  WindowVertex v;
  EXPECT_FALSE(to_window(vertex(0, 0, 0, 0), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, 0, 0, -1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, 0, 0, nan), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(nan, 0, 0, 1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, nan, 0, 1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, 0, nan, 1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(inf, 0, 0, 1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, 0, 0, inf), kVp, 0, v));     // 1/w would be 0: no depth order
  EXPECT_FALSE(to_window(vertex(0, 0, 0, 1e-40f), kVp, 0, v));  // 1/w overflows float
  // Far outside the window (only an unclipped vertex gets there): would overflow fixed point.
  EXPECT_FALSE(to_window(vertex(1e6f, 0, 0, 1), kVp, 0, v));
  EXPECT_FALSE(to_window(vertex(0, -1e6f, 0, 1), kVp, 0, v));
}

}  // namespace
}  // namespace candela::raster
