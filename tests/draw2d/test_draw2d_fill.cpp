// Tests of draw2d fills: the scanline fill against the reference crossing/winding tests, the
// pentagram and nested contours under even-odd and nonzero, adjacent polygons covering every
// pixel exactly once, agreement with the 3D rasterizer's top-left rule, area coverage, huge and
// NaN coordinates, a million-vertex polygon, the exact cell accumulation of convex rings against
// the clipped area and the sampled fill, and flood fill on a maze.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/fixed.h"
#include "draw2d/coverage_accumulate.h"
#include "draw2d/coverage_fill.h"
#include "draw2d/flood_fill.h"
#include "draw2d/polygon_clip.h"
#include "draw2d/polygon_fill.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::draw2d {
namespace {

// Per-pixel cover counts of the scanline fill over a w x h grid.
std::vector<int> coverage_counts(const std::vector<Polygon>& polys, FillRule rule, int w, int h) {
  std::vector<int> count(size_t(w) * h, 0);
  FillScratch s;
  for (const Polygon& p : polys)
    scanline_fill(p, rule, PixelRect{0, 0, w, h}, s, [&](int y, int x0, int x1) {
      ASSERT_LT(x0, x1);
      for (int x = x0; x < x1; ++x) ++count[size_t(y) * w + x];
    });
  return count;
}

Polygon pentagram(double cx, double cy, double r) {
  Ring ring;
  for (int k = 0; k < 5; ++k) {
    const double a = -3.14159265358979 / 2 + k * 4 * 3.14159265358979 / 5;
    ring.push_back({std::round((cx + r * std::cos(a)) * 256) / 256,
                    std::round((cy + r * std::sin(a)) * 256) / 256});
  }
  return {ring};
}

TEST(Draw2dFill, MatchesReferenceInsideTestsOnRandomSelfIntersectingPolygons) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> u(-5 * 256, 37 * 256);
  for (int trial = 0; trial < 200; ++trial) {
    Polygon p(2);
    for (Ring& r : p)
      for (int k = 0; k < 7; ++k) r.push_back({u(rng) / 256.0, u(rng) / 256.0});
    if (trial % 5 == 0) p[0][0] = {10.5, 12.5};  // vertices exactly on pixel centres
    for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
      const auto count = coverage_counts({p}, rule, 32, 32);
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          const Vec2d c{x + 0.5, y + 0.5};
          const bool want = rule == FillRule::EvenOdd ? crossing_number(c, p) % 2 == 1
                                                      : winding_number(c, p) != 0;
          ASSERT_EQ(count[size_t(y) * 32 + x], want ? 1 : 0)
              << "trial " << trial << " pixel " << x << "," << y;
        }
    }
  }
}

TEST(Draw2dFill, EvenOddAndNonZeroDifferExactlyOnPentagramCentreAndNestedContours) {
  const Polygon star = pentagram(32, 32, 30);
  const auto eo = coverage_counts({star}, FillRule::EvenOdd, 64, 64);
  const auto nz = coverage_counts({star}, FillRule::NonZero, 64, 64);
  int differ = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const size_t i = size_t(y) * 64 + x;
      EXPECT_GE(nz[i], eo[i]);  // nonzero covers everything even-odd does
      if (eo[i] != nz[i]) {
        ++differ;
        EXPECT_EQ(winding_number({x + 0.5, y + 0.5}, star) % 2,
                  0);  // the inner pentagon: winding 2
        EXPECT_NE(winding_number({x + 0.5, y + 0.5}, star), 0);
      }
    }
  EXPECT_GT(differ, 100);
  EXPECT_EQ(eo[32 * 64 + 32], 0);
  EXPECT_EQ(nz[32 * 64 + 32], 1);
  // Nested squares, same direction: nonzero fills the hole, even-odd does not; reversed inner
  // square: both leave the hole.
  const Ring outer{{4, 4}, {28, 4}, {28, 28}, {4, 28}},
      inner{{10, 10}, {20, 10}, {20, 20}, {10, 20}};
  const Ring inner_rev(inner.rbegin(), inner.rend());
  const auto same_eo = coverage_counts({{outer, inner}}, FillRule::EvenOdd, 32, 32);
  const auto same_nz = coverage_counts({{outer, inner}}, FillRule::NonZero, 32, 32);
  const auto rev_nz = coverage_counts({{outer, inner_rev}}, FillRule::NonZero, 32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const size_t i = size_t(y) * 32 + x;
      const bool in_outer = x >= 4 && x < 28 && y >= 4 && y < 28,
                 in_inner = x >= 10 && x < 20 && y >= 10 && y < 20;
      EXPECT_EQ(same_nz[i], in_outer ? 1 : 0);
      EXPECT_EQ(same_eo[i], in_outer && !in_inner ? 1 : 0);
      EXPECT_EQ(rev_nz[i], same_eo[i]);
    }
}

TEST(Draw2dFill, AdjacentPolygonsCoverEachPixelExactlyOnce) {
  // A jittered grid of vertices (on the 1/256 grid, some on pixel centres) cut into quads and
  // triangles of both orientations: every pixel inside the grid's hull is covered exactly once.
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> jitter(-300, 300);
  constexpr int kN = 9, kStep = 8;
  Vec2d v[kN + 1][kN + 1];
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      const bool border = i == 0 || j == 0 || i == kN || j == kN;
      const int dx = border ? 0 : jitter(rng), dy = border ? 0 : jitter(rng);
      v[j][i] = {(i * kStep * 256 + 128 * (i % 2) + dx) / 256.0,
                 (j * kStep * 256 + 128 * (j % 3 == 0) + dy) / 256.0};
    }
  std::vector<Polygon> pieces;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const Vec2d a = v[j][i], b = v[j][i + 1], c = v[j + 1][i + 1], d = v[j + 1][i];
      if ((i + j) % 3 == 0)
        pieces.push_back({{a, b, c, d}});
      else if ((i + j) % 3 == 1) {
        pieces.push_back({{a, b, c}});
        pieces.push_back({{c, d, a}});
      } else {
        pieces.push_back({{d, c, b}});
        pieces.push_back({{a, d, b}});
      }  // clockwise on screen
    }
  const int size = kN * kStep;
  for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
    const auto count = coverage_counts(pieces, rule, size, size);
    for (size_t i = 0; i < count.size(); ++i)
      ASSERT_EQ(count[i], 1) << "pixel " << i % size << "," << i / size;
  }
}

TEST(Draw2dFill, MatchesTheTriangleRasterizersTopLeftRule) {
  // The 3D rasterizer works y up; draw2d y down. Flip y (exact on the 1/256 grid) and compare.
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> u(0, 24 * 256);
  const int H = 24;
  for (int trial = 0; trial < 300; ++trial) {
    int32_t x[3], y[3];
    for (int k = 0; k < 3; ++k)
      x[k] = u(rng) & ~(trial % 2 ? 127 : 0), y[k] = u(rng) & ~(trial % 2 ? 127 : 0);
    const int64_t area =
        int64_t(x[1] - x[0]) * (y[2] - y[0]) - int64_t(x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0) continue;
    if (area < 0) {
      std::swap(x[1], x[2]);
      std::swap(y[1], y[2]);
    }  // counter-clockwise, y up
    raster::WindowVertex wv[3]{};
    for (int k = 0; k < 3; ++k) wv[k].x = x[k], wv[k].y = y[k];
    raster::TriangleSetup t;
    const bool any = raster::setup_triangle(wv[0], wv[1], wv[2], 0, raster::Viewport{24, H}, t);
    Polygon p{{}};
    for (int k = 0; k < 3; ++k) p[0].push_back({x[k] / 256.0, H - y[k] / 256.0});
    const auto count = coverage_counts({p}, FillRule::NonZero, 24, H);
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < 24; ++i) {
        const bool want = any && i >= t.min_x && i <= t.max_x && (H - 1 - j) >= t.min_y &&
                          (H - 1 - j) <= t.max_y && raster::covers(t, i, H - 1 - j);
        ASSERT_EQ(count[size_t(j) * 24 + i], want ? 1 : 0)
            << "trial " << trial << " pixel " << i << "," << j;
      }
  }
}

TEST(Draw2dCoverage, AreaIsExactForAxisAlignedAndCloseForSlanted) {
  CoverageScratch s;
  auto total = [&](const Polygon& p, FillRule rule) {
    double sum = 0;
    coverage_fill(p, rule, PixelRect{0, 0, 64, 64}, s, [&](int, int x0, int x1, const float* c) {
      for (int x = x0; x < x1; ++x) sum += c[x - x0];
    });
    return sum;
  };
  EXPECT_NEAR(total({{{1.25, 2.5}, {9.75, 2.5}, {9.75, 7.0}, {1.25, 7.0}}}, FillRule::NonZero),
              8.5 * 4.5, 1e-4);
  const Polygon tri{{{3.3, 4.1}, {50.7, 10.9}, {20.2, 60.6}}};
  EXPECT_NEAR(total(tri, FillRule::EvenOdd), std::fabs(signed_area(tri[0])), 0.05);
  const Polygon star = pentagram(32, 32, 30);
  EXPECT_LT(total(star, FillRule::EvenOdd), total(star, FillRule::NonZero) - 50);
}

TEST(Draw2dCoverage, HugeNanAndMillionVertexInputsAreSafe) {
  CoverageScratch s;
  double sum = 0;
  auto add = [&](int, int x0, int x1, const float* c) {
    for (int x = x0; x < x1; ++x) sum += c[x - x0];
  };
  const Polygon huge{{{-1e30, -1e30}, {1e30, -1e30}, {1e30, 1e30}, {-1e30, 1e30}}};
  EXPECT_EQ(coverage_fill(huge, FillRule::NonZero, PixelRect{0, 0, 16, 16}, s, add), 0u);
  EXPECT_NEAR(sum, 256, 1e-3);
  const Polygon bad{{{0, 0}, {std::nan(""), 5}, {5, 5}}, {{0, 0}, {1e300, 0}, {0, 1}}};
  EXPECT_EQ(coverage_fill(bad, FillRule::NonZero, PixelRect{0, 0, 16, 16}, s, add), 2u);
  Ring circle;
  constexpr int kVertices = 1000000;
  circle.reserve(kVertices);
  for (int k = 0; k < kVertices; ++k)
    circle.push_back({256 + 200 * std::cos(2 * 3.14159265358979 * k / kVertices),
                      256 + 200 * std::sin(2 * 3.14159265358979 * k / kVertices)});
  sum = 0;
  coverage_fill({circle}, FillRule::NonZero, PixelRect{0, 0, 512, 512}, s, add);
  EXPECT_NEAR(sum, 3.14159265358979 * 200 * 200, 20);
  FillScratch fs;
  size_t pixels = 0;
  scanline_fill({circle}, FillRule::EvenOdd, PixelRect{0, 0, 512, 512}, fs,
                [&](int, int x0, int x1) { pixels += x1 - x0; });
  EXPECT_NEAR(double(pixels), 3.14159265358979 * 200 * 200, 400);
}

TEST(Draw2dAccumulate, ConvexRingsAreExactAndAgreeWithTheSampledFill) {
  // Rotated rectangles partly outside an offset clip: the total is the exact clipped area, each
  // pixel is within the sampled fill's error of coverage_fill, and the row buffers end zeroed.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-10, 60), len(0.5, 40), ang(0, 6.283185307179586),
      wid(0.3, 6);
  const PixelRect clip{3, 2, 51, 42};
  CoverageScratch acc, ref;
  for (int t = 0; t < 200; ++t) {
    const Vec2d c{pos(rng), pos(rng)};
    const double l = len(rng), w = wid(rng), a = ang(rng);
    const Vec2d d{std::cos(a) * l * 0.5, std::sin(a) * l * 0.5},
        n{-std::sin(a) * w * 0.5, std::cos(a) * w * 0.5};
    const Ring r{c - d + n, c + d + n, c + d - n, c - d - n};
    std::vector<float> got(64 * 64, 0.0f), want(64 * 64, 0.0f);
    accumulate_fill(r.data(), r.size(), clip, acc, [&](int y, int x0, int x1, const float* k) {
      ASSERT_TRUE(y >= clip.y0 && y < clip.y1 && x0 >= clip.x0 && x1 <= clip.x1);
      for (int x = x0; x < x1; ++x) got[size_t(y) * 64 + x] = k[x - x0];
    });
    coverage_fill({r}, FillRule::NonZero, clip, ref, [&](int y, int x0, int x1, const float* k) {
      for (int x = x0; x < x1; ++x) want[size_t(y) * 64 + x] = k[x - x0];
    });
    double total = 0;
    for (size_t i = 0; i < got.size(); ++i) {
      total += got[i];
      EXPECT_NEAR(got[i], want[i], 0.1) << "case " << t << " pixel " << i;
    }
    const Ring inside = clip_polygon_rect(
        r, ClipRect{double(clip.x0), double(clip.y0), double(clip.x1), double(clip.y1)});
    EXPECT_NEAR(total, inside.size() >= 3 ? std::fabs(signed_area(inside)) : 0.0, 1e-3)
        << "case " << t;
    for (float v : acc.area) ASSERT_EQ(v, 0.0f);
    for (float v : acc.delta) ASSERT_EQ(v, 0.0f);
  }
  const Ring bad{{0, 0}, {std::nan(""), 5}, {5, 5}};
  accumulate_fill(bad.data(), bad.size(), clip, acc,
                  [](int, int, int, const float*) { ADD_FAILURE(); });
}

Grid32 maze_from(const std::vector<const char*>& rows) {
  Grid32 g{int(std::strlen(rows[0])), int(rows.size()), {}};
  for (const char* r : rows)
    for (const char* c = r; *c; ++c) g.cells.push_back(*c == '#' ? 1u : 0u);
  return g;
}

TEST(Draw2dFloodFill, MazeFourVersusEightConnected) {
  // Two corridors touching only diagonally at the '*' corner: 4-connected stays in the first.
  const std::vector<const char*> rows = {"#########", "#...#####", "#.#.#####", "#.#..####",
                                         "#####...#", "#####.#.#", "#####...#", "#########"};
  Grid32 g4 = maze_from(rows), g8 = maze_from(rows);
  EXPECT_EQ(flood_fill(g4, 1, 1, 7, Connectivity::Four), 8u);
  EXPECT_EQ(flood_fill(g8, 1, 1, 7, Connectivity::Eight), 8u + 8u);
  EXPECT_EQ(g4.at(5, 4), 0u);
  EXPECT_EQ(g8.at(5, 4), 7u);
  EXPECT_EQ(flood_fill(g4, 0, 0, 1, Connectivity::Four), 0u);   // already that value
  EXPECT_EQ(flood_fill(g4, -1, 3, 5, Connectivity::Four), 0u);  // outside
}

TEST(Draw2dFloodFill, LargePerfectMazeAndOpenAreaNeedNoRecursion) {
  // A perfect maze (iterative randomised depth-first carving) is one 4-connected region.
  constexpr int kCells = 200, kSize = 2 * kCells + 1;
  Grid32 g{kSize, kSize, std::vector<uint32_t>(size_t(kSize) * kSize, 1u)};
  std::mt19937 rng(37);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  g.at(1, 1) = 0;
  size_t open = 1;
  while (!stack.empty()) {
    auto [cx, cy] = stack.back();
    int options[4], n = 0;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + dx[k], ny = cy + dy[k];
      if (nx >= 0 && ny >= 0 && nx < kCells && ny < kCells && g.at(2 * nx + 1, 2 * ny + 1) == 1)
        options[n++] = k;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng() % n];
    g.at(2 * cx + 1 + dx[k], 2 * cy + 1 + dy[k]) = 0;
    g.at(2 * (cx + dx[k]) + 1, 2 * (cy + dy[k]) + 1) = 0;
    open += 2;
    stack.push_back({cx + dx[k], cy + dy[k]});
  }
  EXPECT_EQ(flood_fill(g, 1, 1, 2, Connectivity::Four), open);
  Grid32 big{2000, 2000, std::vector<uint32_t>(size_t(2000) * 2000, 0u)};
  EXPECT_EQ(flood_fill(big, 1000, 1000, 1, Connectivity::Eight), size_t(2000) * 2000);
}

}  // namespace
}  // namespace candela::draw2d
