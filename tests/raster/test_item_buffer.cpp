// Tests of the item buffer (raster/item_buffer.h): its coverage is exactly the `covers` rule of
// triangle_setup.h for random triangles (seeded std::mt19937, so failures replay); a fan that
// tiles the viewport covers every pixel centre exactly once (no gap, no double cover); the
// nearer of two overlapping triangles wins in either submission order; a triangle crossing the
// near plane is clipped, not dropped.
#include <gtest/gtest.h>

#include <random>

#include "raster/geometry/viewport.h"
#include "raster/item_buffer.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {
namespace {

TEST(ItemBuffer, CoverageIsTheTopLeftRuleOfTriangleSetup) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f), depth(-0.9f, 0.9f);
  constexpr int kW = 37, kH = 23;
  ItemBuffer buf;
  for (int trial = 0; trial < 300; ++trial) {
    Vec4 p[3];
    for (Vec4& v : p) v = {coord(rng), coord(rng), depth(rng), 1};
    clear_item_buffer(buf, kW, kH);
    draw_item_triangle(buf, p[0], p[1], p[2], 5);
    // The reference: the same vertices through to_window, set up counter-clockwise, `covers`.
    ClipVertex cv[3];
    WindowVertex w[3];
    for (int k = 0; k < 3; ++k) {
      cv[k].pos = p[k];
      ASSERT_TRUE(to_window(cv[k], {kW, kH}, 0, w[k]));
    }
    const int64_t area =
        int64_t{w[1].x - w[0].x} * (w[2].y - w[0].y) - int64_t{w[2].x - w[0].x} * (w[1].y - w[0].y);
    TriangleSetup t;
    const bool any = area != 0 && setup_triangle(w[0], area > 0 ? w[1] : w[2],
                                                 area > 0 ? w[2] : w[1], 0, {kW, kH}, t);
    for (int j = 0; j < kH; ++j)
      for (int i = 0; i < kW; ++i) {
        const bool want =
            any && i >= t.min_x && i <= t.max_x && j >= t.min_y && j <= t.max_y && covers(t, i, j);
        ASSERT_EQ(buf.id[size_t(j) * kW + i] == 5, want)
            << "trial " << trial << " pixel " << i << "," << j;
      }
  }
}

TEST(ItemBuffer, AFanTilingTheViewportCoversEveryPixelOnce) {
  constexpr int kN = 40;
  ItemBuffer buf;
  clear_item_buffer(buf, 64, 48);
  const Vec4 centre{0.13f, -0.07f, 0, 1};
  // The square [-1, 1]^2 as a fan of kN triangles around an off-centre point.
  const auto boundary = [](int k) {
    const float t = 8.0f * float(k % kN) / kN;  // 0..8 around the square's perimeter
    const int side = int(t) / 2;
    const float s = t - 2.0f * float(side) - 1.0f;
    const Vec4 pts[4] = {{s, -1, 0, 1}, {1, s, 0, 1}, {-s, 1, 0, 1}, {-1, -s, 0, 1}};
    return pts[side];
  };
  for (int k = 0; k < kN; ++k)
    draw_item_triangle(buf, centre, boundary(k), boundary(k + 1), uint32_t(k + 1));
  EXPECT_EQ(buf.fragments, size_t(64) * 48);
  for (uint32_t id : buf.id) ASSERT_NE(id, 0u);
}

TEST(ItemBuffer, TheNearerTriangleWinsInEitherOrder) {
  const Vec4 a[3] = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {0, 1, 0.5f, 1}};
  const Vec4 b[3] = {{-1, 1, -0.5f, 1}, {1, 1, -0.5f, 1}, {0, -1, -0.5f, 1}};  // nearer
  for (int order = 0; order < 2; ++order) {
    ItemBuffer buf;
    clear_item_buffer(buf, 16, 16);
    if (order == 0) draw_item_triangle(buf, a[0], a[1], a[2], 1);
    draw_item_triangle(buf, b[0], b[1], b[2], 2);
    if (order == 1) draw_item_triangle(buf, a[0], a[1], a[2], 1);
    EXPECT_EQ(buf.id[size_t(8) * 16 + 8], 2u) << order;
    EXPECT_NEAR(buf.depth[size_t(8) * 16 + 8], 0.25f, 1e-5f);
  }
}

TEST(ItemBuffer, ATriangleCrossingTheNearPlaneIsClipped) {
  ItemBuffer buf;
  clear_item_buffer(buf, 16, 16);
  // A floor triangle y = -1 seen in perspective (near 0.1, far 10): two corners 2 ahead, one
  // 1 behind the eye. What is left lies below the horizon's y_ndc = -1/2 line.
  const float A = 10.1f / 9.9f, B = 2.0f / 9.9f;
  const auto clip = [&](float x, float y, float d) { return Vec4{x, y, A * d - B, d}; };
  draw_item_triangle(buf, clip(-1, -1, 2), clip(1, -1, 2), clip(0, -1, -1), 3);
  size_t n = 0;
  for (uint32_t id : buf.id) n += id == 3;
  EXPECT_GT(n, 0u);
  for (int j = 4; j < 16; ++j)  // rows above y_ndc = -1/2 stay empty
    for (int i = 0; i < 16; ++i) EXPECT_EQ(buf.id[size_t(j) * 16 + i], 0u) << i << "," << j;
}

}  // namespace
}  // namespace candela::raster
