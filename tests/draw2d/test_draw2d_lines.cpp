// Tests of draw2d lines: Bresenham against brute-force nearest pixels in all eight octants, the
// sub-pixel DDA's stated convention against brute force, Wu and area lines' intensity, and the
// 3D clip-space line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "draw2d/canvas.h"
#include "draw2d/line_area.h"
#include "draw2d/line_bresenham.h"
#include "draw2d/line_subpixel.h"
#include "draw2d/line_wu.h"
#include "raster/line_3d.h"

namespace candela::draw2d {
namespace {

// For every major coordinate from one end to the other, the minor coordinate whose distance to
// the ideal line (measured along the minor axis) is smallest, ties to the smaller one.
std::vector<PixelXY> brute_force(int x0, int y0, int x1, int y1) {
  const bool steep = std::abs(y1 - y0) > std::abs(x1 - x0);
  int a0 = steep ? y0 : x0, b0 = steep ? x0 : y0, a1 = steep ? y1 : x1, b1 = steep ? x1 : y1;
  if (a0 > a1) {
    std::swap(a0, a1);
    std::swap(b0, b1);
  }
  std::vector<PixelXY> out;
  const int64_t da = a1 - a0, db = b1 - b0;
  for (int a = a0; a <= a1; ++a) {
    // ideal minor = b0 + (a - a0) db / da; compare 2*da*b with 2*(b0*da + (a-a0)*db) exactly.
    const int64_t target = 2 * (int64_t{b0} * std::max<int64_t>(da, 1) + (a - a0) * db);
    int best = 0;
    int64_t best_err = -1;
    for (int b = std::min(b0, b1) - 1; b <= std::max(b0, b1) + 1; ++b) {
      const int64_t err = std::llabs(2 * std::max<int64_t>(da, 1) * b - target);
      if (best_err < 0 || err < best_err) {
        best = b;
        best_err = err;
      }
    }
    out.push_back(steep ? PixelXY{best, a} : PixelXY{a, best});
  }
  return out;
}

TEST(Draw2dBresenham, MatchesBruteForceInAllEightOctants) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> d(-40, 40);
  int octants_seen = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int x0 = d(rng), y0 = d(rng), x1 = d(rng), y1 = d(rng);
    const int dx = x1 - x0, dy = y1 - y0;
    const int octant = (dx < 0) * 4 + (dy < 0) * 2 + (std::abs(dy) > std::abs(dx));
    octants_seen |= 1 << octant;
    auto got = bresenham_pixels(x0, y0, x1, y1);
    auto want = brute_force(x0, y0, x1, y1);
    std::sort(got.begin(), got.end(),
              [](PixelXY a, PixelXY b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    std::sort(want.begin(), want.end(),
              [](PixelXY a, PixelXY b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    ASSERT_EQ(got, want) << x0 << "," << y0 << " -> " << x1 << "," << y1;
  }
  EXPECT_EQ(octants_seen, 0xff);
}

TEST(Draw2dBresenham, SymmetricInDirectionAndExactOnDiagonals) {
  // Pixels come in order of increasing major coordinate, whichever end the line starts from.
  EXPECT_EQ(bresenham_pixels(0, 0, 7, 3), bresenham_pixels(7, 3, 0, 0));
  const auto diag = bresenham_pixels(0, 0, -5, 5);
  ASSERT_EQ(diag.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(diag[i], (PixelXY{i - 5, 5 - i}));
  EXPECT_EQ(bresenham_pixels(3, 3, 3, 3).size(), 1u);
}

// The stated sub-pixel convention, evaluated directly in doubles on 1/256-grid endpoints.
std::vector<PixelXY> subpixel_reference(Vec2d a, Vec2d b, int w, int h) {
  std::vector<PixelXY> out;
  const bool steep = std::fabs(b.y - a.y) > std::fabs(b.x - a.x);
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  if (a.x > b.x) std::swap(a, b);
  if (a.x == b.x) return out;
  for (int i = -2; i < 80; ++i) {
    const double c = i + 0.5;
    if (!(c >= a.x && c < b.x)) continue;
    const double y = a.y + (c - a.x) * (b.y - a.y) / (b.x - a.x);
    const int j = static_cast<int>(std::ceil(y - 1));  // nearest centre, ties down
    const PixelXY p = steep ? PixelXY{j, i} : PixelXY{i, j};
    if (p.x >= 0 && p.y >= 0 && p.x < w && p.y < h) out.push_back(p);
  }
  return out;
}

TEST(Draw2dSubpixelLine, FollowsTheStatedConvention) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-2 * 256, 66 * 256);
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2d a{d(rng) / 256.0, d(rng) / 256.0}, b{d(rng) / 256.0, d(rng) / 256.0};
    std::vector<PixelXY> got;
    subpixel_line(a, b, PixelRect{0, 0, 64, 64}, [&](int x, int y) { got.push_back({x, y}); });
    auto want = subpixel_reference(a, b, 64, 64);
    auto key = [](PixelXY p, PixelXY q) { return p.x != q.x ? p.x < q.x : p.y < q.y; };
    std::sort(got.begin(), got.end(), key);
    std::sort(want.begin(), want.end(), key);
    ASSERT_EQ(got, want) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
  }
}

TEST(Draw2dSubpixelLine, PolylineLightsSharedVertexOnceAndHugeOrNanIsSafe) {
  int count = 0;
  const PixelRect r{0, 0, 32, 32};
  subpixel_line({0.5, 0.5}, {10.5, 0.5}, r, [&](int, int) { ++count; });
  subpixel_line({10.5, 0.5}, {20.5, 0.5}, r, [&](int, int) { ++count; });
  EXPECT_EQ(count, 20);
  count = 0;
  subpixel_line({-1e30, 5.5}, {1e30, 5.5}, r, [&](int, int y) {
    EXPECT_EQ(y, 5);
    ++count;
  });
  EXPECT_EQ(count, 32);
  subpixel_line({std::nan(""), 1}, {5, 5}, r, [&](int, int) { ADD_FAILURE(); });
}

TEST(Draw2dAaLines, WuSumsToOnePerColumnAndAreaLineToItsArea) {
  float wu_total = 0;
  wu_line({2.5, 3.2}, {42.5, 17.9}, PixelRect{0, 0, 64, 64},
          [&](int, int, float c) { wu_total += c; });
  EXPECT_NEAR(wu_total, 40.0, 1e-3);
  auto c = make_canvas(64, 64);
  ASSERT_TRUE(c.ok());
  CoverageScratch scratch;
  const Vec2d a{5.25, 7.5}, b{50.75, 40.125};
  draw_line_area(*c, a, b, 1.0, CanvasRgba{1, 1, 1, 1}, scratch);
  double total = 0;
  for (const auto& p : c->pixels) total += p.a;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  EXPECT_NEAR(total, len * 1.0, 0.01 * len);
}

TEST(Draw2dAaLines, WuClipsLikeTheUnclippedLineAndAreaLinesSurviveHugeEnds) {
  // Wu: the pixels inside a small clip are those of the same line drawn with a large clip.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-20, 84);
  const PixelRect small{10, 12, 40, 50}, large{-100, -100, 200, 200};
  for (int t = 0; t < 200; ++t) {
    const Vec2d a{u(rng), u(rng)}, b{u(rng), u(rng)};
    std::vector<float> full(300 * 300, 0.0f), part(300 * 300, 0.0f);
    wu_line(a, b, large,
            [&](int x, int y, float k) { full[size_t(y + 100) * 300 + x + 100] += k; });
    wu_line(a, b, small, [&](int x, int y, float k) {
      EXPECT_TRUE(x >= small.x0 && x < small.x1 && y >= small.y0 && y < small.y1);
      part[size_t(y + 100) * 300 + x + 100] += k;
    });
    for (int y = small.y0; y < small.y1; ++y)
      for (int x = small.x0; x < small.x1; ++x)
        EXPECT_NEAR(part[size_t(y + 100) * 300 + x + 100], full[size_t(y + 100) * 300 + x + 100],
                    1e-4)
            << t;
  }
  // Area line: a horizontal 1-wide line exactly covering row 10, with ends at +-1e30.
  auto c = make_canvas(32, 32);
  ASSERT_TRUE(c.ok());
  CoverageScratch scratch;
  draw_line_area(*c, {-1e30, 10.5}, {1e30, 10.5}, 1.0, CanvasRgba{1, 1, 1, 1}, scratch);
  double total = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      total += c->at(x, y).a;
      if (y == 10) {
        EXPECT_NEAR(c->at(x, y).a, 1.0, 1e-5);
      }
    }
  EXPECT_NEAR(total, 32.0, 1e-3);
  draw_line_area(*c, {std::nan(""), 1}, {5, 5}, 1.0, CanvasRgba{1, 0, 0, 1}, scratch);
  EXPECT_NEAR(c->at(3, 3).r, 0.0, 0.0);
}

TEST(Draw2dLine3d, ClipsToTheViewVolumeAndInterpolatesDepth) {
  for (raster::LineClip clip : {raster::LineClip::LiangBarsky, raster::LineClip::CohenSutherland}) {
    std::vector<double> zs;
    const bool drawn = raster::draw_clip_space_line(
        Vec4{-2, 0, -0.5f, 1}, Vec4{2, 0, 0.5f, 1}, 100, 50, clip, [&](int x, int y, double z) {
          EXPECT_TRUE(x >= 0 && x < 100 && (y == 24 || y == 25));
          zs.push_back(z);
        });
    EXPECT_TRUE(drawn);
    ASSERT_EQ(zs.size(), 100u);
    // z_ndc -0.25 at x_ndc -1, + 0.0025 at the first centre.
    EXPECT_NEAR(zs.front(), 0.37625, 1e-4);
    EXPECT_FALSE(raster::draw_clip_space_line(Vec4{0, 0, 0, -1}, Vec4{1, 0, 0, -1}, 10, 10, clip,
                                              [](int, int, double) {}));
  }
}

}  // namespace
}  // namespace candela::draw2d
