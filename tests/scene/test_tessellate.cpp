// The tessellator (scene/tessellate.h): triangle areas against an independent area integral of
// the winding rule, orientation, vertex provenance, triangle counts of simple polygons, and
// bad input. Pixel coverage against draw2d's scanline fill is in tests/draw2d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "scene/tessellate.h"

namespace candela::scene {
namespace {

using Contours = std::vector<std::vector<Vec2d>>;
constexpr FillRule kRules[] = {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive,
                               FillRule::Negative, FillRule::AbsGeqTwo};

double triangle_area(const Tessellation& t) {
  double a = 0;
  for (const auto& tri : t.triangles)
    a += 0.5 * orient2d(t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]]);
  return a;
}

// The reference: the area of the region the rule keeps, integrated over horizontal slabs
// between every vertex and every pairwise edge crossing height (brute force). Inside a slab
// no edges cross, so the kept length along a row is linear in y and its value at the middle
// row times the slab's height is the slab's area. Winding: a contour running up (+y) has the
// inside on its left (-x side), so crossing it left to right lowers the winding by one.
double reference_area(const Contours& contours, FillRule rule) {
  struct E {
    Vec2d a, b;
  };
  std::vector<E> edges;
  std::vector<double> ys;
  for (const auto& c : contours)
    for (size_t k = 0; k < c.size(); ++k) {
      edges.push_back({c[k], c[(k + 1) % c.size()]});
      ys.push_back(c[k].y);
    }
  for (size_t i = 0; i < edges.size(); ++i)
    for (size_t j = i + 1; j < edges.size(); ++j) {
      const Vec2d d1 = edges[i].b - edges[i].a, d2 = edges[j].b - edges[j].a;
      const double den = cross(d1, d2);
      if (den == 0) continue;
      const double u = cross(edges[j].a - edges[i].a, d2) / den;
      const double v = cross(edges[j].a - edges[i].a, d1) / den;
      if (u > 0 && u < 1 && v > 0 && v < 1) ys.push_back(edges[i].a.y + d1.y * u);
    }
  std::sort(ys.begin(), ys.end());
  double area = 0;
  for (size_t s = 0; s + 1 < ys.size(); ++s) {
    const double h = ys[s + 1] - ys[s];
    if (h <= 0) continue;
    const double y = 0.5 * (ys[s] + ys[s + 1]);
    std::vector<std::pair<double, int>> xs;
    for (const E& e : edges) {
      if ((e.a.y < y) == (e.b.y < y)) continue;
      const double x = e.a.x + (y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
      xs.push_back({x, e.b.y > e.a.y ? -1 : 1});
    }
    std::sort(xs.begin(), xs.end());
    int w = 0;
    for (size_t k = 0; k + 1 < xs.size(); ++k) {
      w += xs[k].second;
      if (winding_inside(w, rule)) area += (xs[k + 1].first - xs[k].first) * h;
    }
  }
  return area;
}

Tessellation run(const Contours& c, FillRule rule) {
  auto t = tessellate(c, rule);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().to_string());
  return t.ok() ? std::move(*t) : Tessellation{};
}

void expect_counter_clockwise(const Tessellation& t) {
  for (const auto& tri : t.triangles)
    EXPECT_GT(orient2d(t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]]), 0);
}

const std::vector<Vec2d> kSquare = {{0, 0}, {8, 0}, {8, 8}, {0, 8}};  // winding +1 inside

TEST(Tessellate, WindingSignFollowsTheContourSense) {
  std::vector<Vec2d> reversed(kSquare.rbegin(), kSquare.rend());
  EXPECT_EQ(triangle_area(run({kSquare}, FillRule::Positive)), 64);
  EXPECT_TRUE(run({kSquare}, FillRule::Negative).triangles.empty());
  EXPECT_EQ(triangle_area(run({reversed}, FillRule::Negative)), 64);
  EXPECT_TRUE(run({reversed}, FillRule::Positive).triangles.empty());
  EXPECT_TRUE(run({kSquare}, FillRule::AbsGeqTwo).triangles.empty());
  EXPECT_EQ(run({kSquare}, FillRule::NonZero).triangles.size(), 2u);
}

TEST(Tessellate, HolesByEachRule) {
  const std::vector<Vec2d> hole = {{2, 2}, {6, 2}, {6, 6}, {2, 6}};  // same sense: winding 2
  const std::vector<Vec2d> hole_rev(hole.rbegin(), hole.rend());     // opposite: winding 0
  EXPECT_EQ(triangle_area(run({kSquare, hole}, FillRule::EvenOdd)), 48);
  EXPECT_EQ(triangle_area(run({kSquare, hole}, FillRule::NonZero)), 64);
  EXPECT_EQ(triangle_area(run({kSquare, hole}, FillRule::AbsGeqTwo)), 16);
  EXPECT_EQ(triangle_area(run({kSquare, hole_rev}, FillRule::NonZero)), 48);
  EXPECT_EQ(triangle_area(run({kSquare, hole_rev}, FillRule::Positive)), 48);
  // A hole uses its own four vertices and the square's: no vertex is made.
  const Tessellation t = run({kSquare, hole_rev}, FillRule::NonZero);
  EXPECT_EQ(t.crossings, 0u);
  EXPECT_EQ(t.triangles.size(), 8u);  // n + 2h - 2 for n = 8 vertices, h = 1 hole
  expect_counter_clockwise(t);
}

// The pentagram of tests/draw2d's coverage test: its crossings lie on the 1/256 grid, so every
// area is exact in double.
const std::vector<Vec2d> kStar = {{8, 28}, {52, 24}, {10, 48}, {28, 6}, {48, 58}};

TEST(Tessellate, PentagramAreasAreExact) {
  for (FillRule rule : kRules) {
    const Tessellation t = run({kStar}, rule);
    EXPECT_EQ(triangle_area(t), reference_area({kStar}, rule)) << int(rule);
    expect_counter_clockwise(t);
  }
  const double odd = triangle_area(run({kStar}, FillRule::EvenOdd));
  const double nonzero = triangle_area(run({kStar}, FillRule::NonZero));
  const double centre = triangle_area(run({kStar}, FillRule::AbsGeqTwo));
  EXPECT_GT(centre, 0);  // the inner pentagon winds twice
  EXPECT_EQ(odd + centre, nonzero);
  EXPECT_EQ(run({kStar}, FillRule::EvenOdd).crossings, 5u);
}

TEST(Tessellate, BowTieMakesOneVertexAtItsCrossing) {
  const Contours bow_tie = {{{0, 0}, {8, 8}, {8, 0}, {0, 8}}};
  const Tessellation t = run(bow_tie, FillRule::NonZero);
  EXPECT_EQ(t.crossings, 1u);
  EXPECT_EQ(t.triangles.size(), 2u);
  EXPECT_EQ(triangle_area(t), 32);
  ASSERT_EQ(t.vertices.size(), 5u);
  EXPECT_EQ(t.vertices[4], (Vec2d{4, 4}));
  EXPECT_EQ(t.source[4], -1);
  for (int64_t k = 0; k < 4; ++k) EXPECT_EQ(t.source[static_cast<size_t>(k)], k);
  // The lobes wind +1 and -1.
  EXPECT_EQ(triangle_area(run(bow_tie, FillRule::Positive)), 16);
  EXPECT_EQ(triangle_area(run(bow_tie, FillRule::Negative)), 16);
}

TEST(Tessellate, CollinearAndRepeatedPointsAddNothing) {
  // The square with points repeated and points in the middle of its sides; a spike that runs
  // out and back along one line encloses nothing.
  const std::vector<Vec2d> c = {{0, 0},  {0, 0}, {4, 0}, {8, 0}, {8, 3}, {8, 3}, {8, 8},
                                {12, 8}, {8, 8}, {4, 8}, {0, 8}, {0, 4}, {0, 0}};
  for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive}) {
    const Tessellation t = run({c}, rule);
    EXPECT_EQ(triangle_area(t), 64);
    EXPECT_EQ(t.crossings, 0u);
    expect_counter_clockwise(t);
    for (const auto& tri : t.triangles)
      for (uint32_t v : tri) EXPECT_GE(t.source[v], 0);
  }
  // Degenerate contours: a point, a segment there and back, everything on one line.
  const Contours degenerate = {std::vector<Vec2d>{Vec2d{1, 1}},
                               std::vector<Vec2d>{Vec2d{0, 0}, Vec2d{5, 5}},
                               std::vector<Vec2d>{Vec2d{0, 0}, Vec2d{1, 1}, Vec2d{3, 3}}};
  EXPECT_TRUE(run(degenerate, FillRule::NonZero).triangles.empty());
  EXPECT_TRUE(run({}, FillRule::NonZero).triangles.empty());
  // Two copies of one square overlap exactly: winding 2 over the square.
  EXPECT_EQ(triangle_area(run({kSquare, kSquare}, FillRule::AbsGeqTwo)), 64);
  EXPECT_TRUE(run({kSquare, kSquare}, FillRule::EvenOdd).triangles.empty());
}

TEST(Tessellate, SimplePolygonGivesNMinusTwoTrianglesOfItsOwnVertices) {
  // A comb: concave, with many split and merge vertices for the sweep.
  std::vector<Vec2d> comb = {{0, 0}, {40, 0}, {40, 30}};
  for (int k = 9; k >= 0; --k) {
    comb.push_back({4.0 * k + 3, 10});
    comb.push_back({4.0 * k + 1.5, 30});
    comb.push_back({4.0 * k, 10.0 + k % 3});
  }
  comb.push_back({-1, 5});
  for (const auto& poly : {comb, std::vector<Vec2d>(comb.rbegin(), comb.rend())}) {
    const Tessellation t = run({poly}, FillRule::NonZero);
    EXPECT_EQ(t.triangles.size(), poly.size() - 2);
    EXPECT_EQ(t.crossings, 0u);
    EXPECT_DOUBLE_EQ(triangle_area(t), reference_area({poly}, FillRule::NonZero));
  }
}

TEST(Tessellate, RandomPolygonsMatchTheAreaIntegral) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> coord(0, 64), count(3, 14), rings(1, 3);
  for (int trial = 0; trial < 300; ++trial) {
    Contours c(static_cast<size_t>(rings(rng)));
    for (auto& ring : c) {
      ring.resize(static_cast<size_t>(count(rng)));
      // Integer points, or off the grid (rotated) half of the time.
      const double angle = trial % 2 ? 0.3 : 0;
      for (auto& p : ring) {
        const double x = coord(rng), y = coord(rng);
        p = {x * std::cos(angle) - y * std::sin(angle), x * std::sin(angle) + y * std::cos(angle)};
      }
    }
    for (FillRule rule : kRules) {
      auto t = tessellate(c, rule);
      ASSERT_TRUE(t.ok()) << trial << ": " << t.error().to_string();
      const double want = reference_area(c, rule);
      // Rounding: of the crossings (relative 2^-52 each) and of the sums.
      EXPECT_NEAR(triangle_area(*t), want, 1e-9 * (1 + want)) << "trial " << trial;
      expect_counter_clockwise(*t);
    }
  }
}

TEST(Tessellate, BadInputIsDroppedOrRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto t = tessellate(Contours{kSquare,
                               {{1, 1}, {nan, 2}, {3, 3}},
                               {{0, 0}, {inf, 0}, {1, 1}},
                               {{0, 0}, {1e200, 0}, {0, 1}}},
                      FillRule::NonZero);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->contours_dropped, 3u);
  EXPECT_EQ(triangle_area(*t), 64);
  auto refused = tessellate(Contours{kSquare, kSquare}, FillRule::NonZero, 7);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("8 points"), std::string::npos);
}

}  // namespace
}  // namespace candela::scene
