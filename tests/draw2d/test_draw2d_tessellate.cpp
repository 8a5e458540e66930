// The tessellator (scene/tessellate.h) against the scanline polygon fill (draw2d/polygon_fill.h)
// under the same winding rule: the triangles, each filled alone with the same top-left coverage
// rule, cover every pixel the polygon fill covers exactly once and no other pixel (so they
// neither overlap nor leave gaps), on a pentagram, squares with holes, a self-intersecting
// bow-tie, collinear and repeated points, and random polygons. The shapes' crossings are on the
// 1/256 pixel grid the fill snaps to, so the crossing vertices the tessellator makes are exact
// and the comparison is pixel for pixel; the random polygons (crossings off the grid) are held
// to no overlap and to differences only within a snapping step of a crossing vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "draw2d/polygon_fill.h"
#include "scene/tessellate.h"

namespace candela::draw2d {
namespace {

constexpr FillRule kRules[] = {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive,
                               FillRule::Negative, FillRule::AbsGeqTwo};
constexpr int kSize = 256;

std::vector<int> fill_counts(const Polygon& polygon, FillRule rule) {
  std::vector<int> count(size_t(kSize) * kSize, 0);
  FillScratch s;
  scanline_fill(polygon, rule, PixelRect{0, 0, kSize, kSize}, s, [&](int y, int x0, int x1) {
    for (int x = x0; x < x1; ++x) ++count[size_t(y) * kSize + x];
  });
  return count;
}

std::vector<int> triangle_counts(const scene::Tessellation& t) {
  std::vector<int> count(size_t(kSize) * kSize, 0);
  FillScratch s;
  for (const auto& tri : t.triangles) {
    const Polygon one = {{t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]]}};
    scanline_fill(one, FillRule::NonZero, PixelRect{0, 0, kSize, kSize}, s,
                  [&](int y, int x0, int x1) {
                    for (int x = x0; x < x1; ++x) ++count[size_t(y) * kSize + x];
                  });
  }
  return count;
}

double distance_to_segment(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  const Vec2d q = a + d * t - p;
  return std::sqrt(dot(q, q));
}

double distance_to_crossing_edges(const scene::Tessellation& t, Vec2d p) {
  double nearest = 1e300;
  for (const auto& tri : t.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (t.source[a] < 0 || t.source[b] < 0)
        nearest = std::min(nearest, distance_to_segment(p, t.vertices[a], t.vertices[b]));
    }
  return nearest;
}

Polygon scaled(const Polygon& p, double s) {
  Polygon out = p;
  for (auto& ring : out)
    for (auto& v : ring) v = v * s;
  return out;
}

void expect_same_coverage(const Polygon& polygon, const char* name) {
  for (FillRule rule : kRules) {
    auto t = scene::tessellate(polygon, rule);
    ASSERT_TRUE(t.ok()) << name << ": " << t.error().to_string();
    const auto want = fill_counts(polygon, rule), got = triangle_counts(*t);
    size_t wrong = 0, covered = 0;
    for (size_t i = 0; i < want.size(); ++i) {
      wrong += want[i] != got[i];
      covered += want[i];
    }
    EXPECT_EQ(wrong, 0u) << name << " rule " << int(rule) << ": " << covered << " pixels covered";
  }
}

TEST(Draw2dTessellate, PentagramCoverageEqualsTheFillUnderEveryRule) {
  // Crossings at multiples of 1/256 (found by search; scaling by 4 keeps them on the grid).
  const Polygon star = {{{8, 28}, {52, 24}, {10, 48}, {28, 6}, {48, 58}}};
  expect_same_coverage(scaled(star, 4), "pentagram");
  // Odd and nonzero differ exactly by the inner pentagon, which abs >= 2 keeps.
  const Polygon big = scaled(star, 4);
  const auto odd = fill_counts(big, FillRule::EvenOdd),
             nonzero = fill_counts(big, FillRule::NonZero),
             two = fill_counts(big, FillRule::AbsGeqTwo);
  size_t centre = 0;
  for (size_t i = 0; i < odd.size(); ++i) {
    EXPECT_EQ(odd[i] + two[i], nonzero[i]);
    centre += two[i];
  }
  EXPECT_GT(centre, 500u);
}

TEST(Draw2dTessellate, SquaresWithHolesBowTiesAndCollinearPoints) {
  const Ring outer = {{10, 10}, {240, 10}, {240, 240}, {10, 240}};
  const Ring hole = {{60, 60}, {180, 60}, {180, 200}, {60, 200}};
  const Ring hole_rev(hole.rbegin(), hole.rend());
  const Ring island = {{100, 100}, {140, 100}, {140, 140}, {100, 140}};
  expect_same_coverage({outer, hole}, "square, hole of the same sense");
  expect_same_coverage({outer, hole_rev, island}, "square, reversed hole, island");
  // A hole touching the outer boundary at a vertex, and one sharing part of an edge.
  expect_same_coverage({outer, {{10, 10}, {50, 90}, {90, 50}}}, "hole touching a corner");
  expect_same_coverage({outer, {{10, 100}, {60, 150}, {10, 200}}}, "hole on an edge");
  expect_same_coverage({{{16, 16}, {240, 200}, {240, 16}, {16, 200}}}, "bow-tie");
  expect_same_coverage({{{16, 16}, {240, 240}, {240, 16}, {128, 128}, {16, 240}}},
                       "bow-tie through a vertex");
  const Ring collinear = {{20, 20},  {20, 20},   {80, 20},   {130, 20},  {230, 20}, {230, 90},
                          {230, 90}, {230, 230}, {250, 230}, {230, 230}, {20, 230}, {20, 120}};
  expect_same_coverage({collinear}, "collinear and repeated points");
  // Overlapping squares sharing edges: windings 1 and 2 side by side.
  expect_same_coverage({{{20, 20}, {200, 20}, {200, 200}, {20, 200}},
                        {{100, 20}, {240, 20}, {240, 200}, {100, 200}}},
                       "overlapping squares");
}

TEST(Draw2dTessellate, RandomPolygonsNeverOverlapAndDifferOnlyAtCrossings) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(0, kSize), count(3, 9);
  for (int trial = 0; trial < 60; ++trial) {
    Polygon p(2);
    for (auto& ring : p) {
      ring.resize(size_t(count(rng)));
      for (auto& v : ring) v = {double(coord(rng)), double(coord(rng))};
    }
    for (FillRule rule : kRules) {
      auto t = scene::tessellate(p, rule);
      ASSERT_TRUE(t.ok()) << t.error().to_string();
      const auto want = fill_counts(p, rule), got = triangle_counts(*t);
      for (size_t i = 0; i < want.size(); ++i) {
        ASSERT_LE(got[i], 1) << "trial " << trial << " pixel " << i;
        if (want[i] == got[i]) continue;
        // A pixel may differ only when its centre lies within a snapping step of a triangle
        // edge ending at a crossing vertex (the fill sees the crossing unrounded).
        const Vec2d c{double(i % kSize) + 0.5, double(i / kSize) + 0.5};
        EXPECT_LT(distance_to_crossing_edges(*t, c), 1.0 / 128)
            << "trial " << trial << " rule " << int(rule) << " pixel " << i;
      }
    }
  }
}

TEST(Draw2dTessellate, FillRulesBeyondSvgsMatchTheReferenceWinding) {
  // The fill's positive, negative and abs >= 2 rules against winding_number at pixel centres.
  const Polygon p = {{{10, 10}, {200, 30}, {40, 220}, {230, 200}},
                     {{120, 20}, {60, 240}, {250, 120}},
                     {{5, 100}, {250, 110}, {240, 100}, {5, 110}}};
  for (FillRule rule : {FillRule::Positive, FillRule::Negative, FillRule::AbsGeqTwo}) {
    const auto got = fill_counts(p, rule);
    size_t covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const int w = winding_number({x + 0.5, y + 0.5}, p);
        EXPECT_EQ(got[size_t(y) * kSize + x], scene::winding_inside(w, rule) ? 1 : 0);
        covered += got[size_t(y) * kSize + x];
      }
    EXPECT_GT(covered, 100u) << int(rule);
  }
  // The sign: +1 inside a ring of positive signed_area.
  const Polygon square = {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  EXPECT_GT(signed_area(square[0]), 0);
  EXPECT_EQ(winding_number({2, 2}, square), 1);
}

}  // namespace
}  // namespace candela::draw2d
