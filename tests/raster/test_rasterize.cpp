// Tests of stage 6: triangle setup (edge functions, top-left bias, bounding box, planes), the
// tiled rasterizer (scan_tile) and the scanline reference (scanline_spans).
// Coverage properties are exact: both rasterizers must give precisely the pixel set of
// `covers`, triangles sharing an edge never cover a pixel twice and tessellations leave no gap.
// Random cases use std::mt19937 with fixed seeds, so failures replay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "core/fixed.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/scanline.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {
namespace {

// A window-space point in fixed point.
struct P {
  int32_t x, y;
};

// The centre of pixel (i, j), exactly.
P center(int i, int j) {
  return {static_cast<int32_t>(pixel_center_fixed(i)), static_cast<int32_t>(pixel_center_fixed(j))};
}
// A point in pixels, snapped.
P at(double x, double y) {
  return {snap_to_fixed(static_cast<float>(x)), snap_to_fixed(static_cast<float>(y))};
}

int64_t area2(P a, P b, P c) {
  return (int64_t{b.x} - a.x) * (int64_t{c.y} - a.y) - (int64_t{c.x} - a.x) * (int64_t{b.y} - a.y);
}

WindowVertex vertex(P p, float z = 0.5f, float inv_w = 1.0f) {
  WindowVertex v;
  v.x = p.x;
  v.y = p.y;
  v.z = z;
  v.inv_w = inv_w;
  std::fill(std::begin(v.var), std::end(v.var), 0.0f);
  return v;
}

// Sets up triangle (a, b, c) in whichever order is counter-clockwise. False for zero area or
// an empty bounding box.
bool setup_ccw(P a, P b, P c, Viewport vp, TriangleSetup& t) {
  const int64_t s = area2(a, b, c);
  if (s == 0) return false;
  if (s < 0) std::swap(b, c);
  return setup_triangle(vertex(a), vertex(b), vertex(c), 0, vp, t);
}

// Per-pixel counters over a viewport.
struct Coverage {
  Viewport vp;
  std::vector<int> count;
  explicit Coverage(Viewport v) : vp(v), count(static_cast<size_t>(v.width) * v.height, 0) {}
  int& operator()(int i, int j) { return count[static_cast<size_t>(j) * vp.width + i]; }
  int operator()(int i, int j) const { return count[static_cast<size_t>(j) * vp.width + i]; }
  void clear() { std::fill(count.begin(), count.end(), 0); }
};

// Brute force: every pixel of the bounding box against `covers` (expect_same_coverage checks
// that nothing outside the box is covered).
void add_brute(const TriangleSetup& t, Coverage& cov) {
  for (int j = t.min_y; j <= t.max_y; ++j) {
    for (int i = t.min_x; i <= t.max_x; ++i) cov(i, j) += covers(t, i, j) ? 1 : 0;
  }
}

// scan_tile over every tile of the viewport, checking the block contract on the way: blocks
// inside their tile, aligned, in the documented order, masks non-zero and inside the box.
void add_tiled(const TriangleSetup& t, Coverage& cov) {
  BlockMask blocks[kMaxBlocksPerTile];
  for (int ty = 0; ty < cov.vp.height; ty += kTileSize) {
    for (int tx = 0; tx < cov.vp.width; tx += kTileSize) {
      const int n = scan_tile(t, tx, ty, blocks);
      ASSERT_GE(n, 0);
      ASSERT_LE(n, kMaxBlocksPerTile);
      int prev_key = -1;
      for (int k = 0; k < n; ++k) {
        const BlockMask& b = blocks[k];
        ASSERT_NE(b.mask, 0);
        ASSERT_GE(b.x, tx);
        ASSERT_GE(b.y, ty);
        ASSERT_LT(b.x, tx + kTileSize);
        ASSERT_LT(b.y, ty + kTileSize);
        ASSERT_EQ((b.x - tx) % 4, 0);
        ASSERT_EQ((b.y - ty) % 4, 0);
        // Order: 16x16 block row, 16x16 block column, then 4x4 row and column inside it.
        const int lx = b.x - tx, ly = b.y - ty;
        const int key = (((ly / 16) * 4 + lx / 16) * 4 + (ly % 16) / 4) * 4 + (lx % 16) / 4;
        ASSERT_GT(key, prev_key) << "blocks out of order";
        prev_key = key;
        for (int bit = 0; bit < 16; ++bit) {
          if (!(b.mask >> bit & 1)) continue;
          const int i = b.x + bit % 4, j = b.y + bit / 4;
          ASSERT_TRUE(i >= t.min_x && i <= t.max_x && j >= t.min_y && j <= t.max_y)
              << "pixel outside the bounding box " << i << "," << j;
          cov(i, j) += 1;
        }
      }
    }
  }
}

// scanline_spans, checking rows increase, spans non-empty and inside the box.
void add_scanline(const TriangleSetup& t, Coverage& cov) {
  std::vector<Span> spans;
  scanline_spans(t, spans);
  int prev_y = -1;
  for (const Span& s : spans) {
    ASSERT_GT(s.y, prev_y);
    prev_y = s.y;
    ASSERT_LE(s.x_first, s.x_last);
    ASSERT_GE(s.x_first, t.min_x);
    ASSERT_LE(s.x_last, t.max_x);
    ASSERT_GE(s.y, t.min_y);
    ASSERT_LE(s.y, t.max_y);
    for (int i = s.x_first; i <= s.x_last; ++i) cov(i, s.y) += 1;
  }
}

// Which rasterizer a tessellation test runs.
enum class Raster { Brute, Tiled, Scanline };
constexpr Raster kAllRasters[] = {Raster::Brute, Raster::Tiled, Raster::Scanline};
const char* name(Raster r) {
  return r == Raster::Brute ? "brute" : r == Raster::Tiled ? "tiled" : "scanline";
}
void add(Raster r, const TriangleSetup& t, Coverage& cov) {
  switch (r) {
    case Raster::Brute:
      add_brute(t, cov);
      break;
    case Raster::Tiled:
      add_tiled(t, cov);
      break;
    case Raster::Scanline:
      add_scanline(t, cov);
      break;
  }
}

// Coverage of a convex counter-clockwise polygon by the same top-left rule, derived here
// independently of triangle_setup.cpp: a centre on an edge counts when the edge is top
// (horizontal, going left) or left (going down).
bool polygon_covers(const std::vector<P>& poly, int i, int j) {
  const int64_t X = pixel_center_fixed(i), Y = pixel_center_fixed(j);
  for (size_t k = 0; k < poly.size(); ++k) {
    const P p = poly[k], q = poly[(k + 1) % poly.size()];
    const int64_t dx = int64_t{q.x} - p.x, dy = int64_t{q.y} - p.y;
    const int64_t e = dx * (Y - p.y) - dy * (X - p.x);  // > 0 on the left, the inside
    const bool top_left = (dy == 0 && dx < 0) || dy < 0;
    if (e < 0 || (e == 0 && !top_left)) return false;
  }
  return true;
}

// Every rasterizer covers exactly the polygon's pixels once each with the given triangles.
void expect_exact_union(const std::vector<std::vector<P>>& tris, const std::vector<P>& poly,
                        Viewport vp) {
  for (Raster r : kAllRasters) {
    Coverage cov(vp);
    for (const auto& tri : tris) {
      TriangleSetup t;
      if (setup_ccw(tri[0], tri[1], tri[2], vp, t)) add(r, t, cov);
    }
    int mismatches = 0;
    for (int j = 0; j < vp.height; ++j) {
      for (int i = 0; i < vp.width; ++i) {
        const int want = polygon_covers(poly, i, j) ? 1 : 0;
        if (cov(i, j) != want && ++mismatches <= 5) {
          ADD_FAILURE() << name(r) << ": pixel " << i << "," << j << " covered " << cov(i, j)
                        << " times, want " << want;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << name(r);
  }
}

// ---------------------------------------------------------------------------------------------
// Setup

TEST(TriangleSetup, EdgeFunctionsPositiveInsideWithBias) {
  const Viewport vp{64, 64};
  // Mixed edge kinds: (0->1) bottom, (1->2) right, (2->0) left; then a triangle with a top edge.
  const P tris[][3] = {{at(2, 2), at(30, 2), at(10, 20)},
                       {at(5.3, 3.1), at(20.7, 30.2), at(1.1, 25.9)},
                       {at(10, 2), at(20, 20), at(3, 20)}};
  for (const auto& tri : tris) {
    TriangleSetup t;
    ASSERT_TRUE(setup_ccw(tri[0], tri[1], tri[2], vp, t));
    const int64_t a2 = area2({t.x[0], t.y[0]}, {t.x[1], t.y[1]}, {t.x[2], t.y[2]});
    ASSERT_GT(a2, 0);
    for (int k = 0; k < 3; ++k) {
      const EdgeFunction& e = t.edge[k];
      const int64_t dx = int64_t{t.x[(k + 1) % 3]} - t.x[k];
      const int64_t dy = int64_t{t.y[(k + 1) % 3]} - t.y[k];
      EXPECT_EQ(e.a, -dy);
      EXPECT_EQ(e.b, dx);
      const int64_t bias = ((dy == 0 && dx < 0) || dy < 0) ? 0 : 1;
      // Zero (before the bias) on the edge's own vertices, twice the area at the opposite one.
      EXPECT_EQ(e.at(t.x[k], t.y[k]), -bias);
      EXPECT_EQ(e.at(t.x[(k + 1) % 3], t.y[(k + 1) % 3]), -bias);
      EXPECT_EQ(e.at(t.x[(k + 2) % 3], t.y[(k + 2) % 3]), a2 - bias);
      // 3 * E(centroid) = a * sum(x) + b * sum(y) + 3c = area2 - 3 * bias > 0.
      const int64_t sx = int64_t{t.x[0]} + t.x[1] + t.x[2], sy = int64_t{t.y[0]} + t.y[1] + t.y[2];
      EXPECT_EQ(e.a * sx + e.b * sy + 3 * e.c, a2 - 3 * bias);
      EXPECT_GT(e.a * sx + e.b * sy + 3 * e.c, 0);
    }
  }
}

TEST(TriangleSetup, RejectsOffscreenBoundingBoxes) {
  const Viewport vp{100, 80};
  TriangleSetup t;
  EXPECT_FALSE(setup_ccw(at(-30, 10), at(-1, 10), at(-10, 40), vp, t));   // left
  EXPECT_FALSE(setup_ccw(at(101, 10), at(130, 10), at(110, 40), vp, t));  // right
  EXPECT_FALSE(setup_ccw(at(10, -30), at(40, -30), at(20, -1), vp, t));   // below
  EXPECT_FALSE(setup_ccw(at(10, 81), at(40, 81), at(20, 99), vp, t));     // above
  // Touches the viewport but no column of pixel centres: x in [-5, 0.4].
  EXPECT_FALSE(setup_ccw(at(-5, 10), at(0.4, 10), at(-1, 40), vp, t));
  // Between two pixel-centre columns (10.5 and 11.5), inside the viewport.
  EXPECT_FALSE(setup_ccw(at(10.6, 10), at(11.4, 10), at(11, 40), vp, t));
  // Between two rows.
  EXPECT_FALSE(setup_ccw(at(10, 20.6), at(40, 20.6), at(20, 21.4), vp, t));
  // Partly on screen: the box is clamped.
  ASSERT_TRUE(setup_ccw(at(-50, -50), at(200, -50), at(50, 300), vp, t));
  EXPECT_EQ(t.min_x, 0);
  EXPECT_EQ(t.min_y, 0);
  EXPECT_EQ(t.max_x, 99);
  EXPECT_EQ(t.max_y, 79);
}

TEST(TriangleSetup, BoundingBoxIsTightOnPixelCentres) {
  const Viewport vp{120, 90};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> coord(-20 * 256, 140 * 256);
  int tested = 0;
  for (int n = 0; n < 2000; ++n) {
    const P a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)}, c{coord(rng), coord(rng)};
    TriangleSetup t;
    if (!setup_ccw(a, b, c, vp, t)) continue;
    ++tested;
    const int64_t xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
    const int64_t ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
    EXPECT_GE(pixel_center_fixed(t.min_x), xmin);
    EXPECT_LE(pixel_center_fixed(t.max_x), xmax);
    EXPECT_GE(pixel_center_fixed(t.min_y), ymin);
    EXPECT_LE(pixel_center_fixed(t.max_y), ymax);
    if (t.min_x > 0) {
      EXPECT_LT(pixel_center_fixed(t.min_x - 1), xmin);
    }
    if (t.max_x < vp.width - 1) {
      EXPECT_GT(pixel_center_fixed(t.max_x + 1), xmax);
    }
    if (t.min_y > 0) {
      EXPECT_LT(pixel_center_fixed(t.min_y - 1), ymin);
    }
    if (t.max_y < vp.height - 1) {
      EXPECT_GT(pixel_center_fixed(t.max_y + 1), ymax);
    }
  }
  EXPECT_GT(tested, 500);
}

// Plane value at an arbitrary point in pixels (the vertices are not at pixel centres).
float plane_at(const PlaneEq& p, const TriangleSetup& t, double x, double y) {
  return static_cast<float>(p.c + p.a * (x - t.plane_x0 - 0.5) + p.b * (y - t.plane_y0 - 0.5));
}

TEST(TriangleSetup, PlanesInterpolateExactlyAtVertices) {
  const Viewport vp{256, 256};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(0.0f, 256.0f), unit(0.0f, 1.0f), w(0.2f, 5.0f);
  int tested = 0;
  while (tested < 500) {
    WindowVertex v[3];
    for (auto& vert : v) {
      vert = vertex(at(pos(rng), pos(rng)), unit(rng), 1.0f / w(rng));
      for (int k = 0; k < 3; ++k) vert.var[k] = unit(rng) * 4.0f - 2.0f;
    }
    const int64_t s = area2({v[0].x, v[0].y}, {v[1].x, v[1].y}, {v[2].x, v[2].y});
    // At least 1000 square pixels: keeps the gradients, and so the float round-off of
    // c + a*dx + b*dy far from the vertex 0, small.
    if (std::llabs(s) < int64_t{2000} * 256 * 256) continue;
    if (s < 0) std::swap(v[1], v[2]);
    TriangleSetup t;
    if (!setup_triangle(v[0], v[1], v[2], 3, vp, t)) continue;
    ++tested;
    EXPECT_EQ(t.num_varyings, 3);
    EXPECT_FALSE(t.affine);
    EXPECT_EQ(t.draw, 0u);
    EXPECT_TRUE(t.front_facing);
    for (const auto& vert : v) {
      const double x = vert.x / 256.0, y = vert.y / 256.0;
      EXPECT_NEAR(plane_at(t.z, t, x, y), vert.z, 1e-5);
      const float iw = plane_at(t.inv_w, t, x, y);
      EXPECT_NEAR(iw, vert.inv_w, 1e-5);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(plane_at(t.var[k], t, x, y), vert.var[k] * vert.inv_w, 1e-5);
        EXPECT_NEAR(plane_at(t.var[k], t, x, y) / iw, vert.var[k], 1e-4);
      }
    }
  }
}

TEST(TriangleSetup, AffineWhenWIsEqual) {
  const Viewport vp{64, 64};
  WindowVertex v[3] = {vertex(at(2, 3), 0.1f, 0.5f), vertex(at(40, 5), 0.2f, 0.5f),
                       vertex(at(20, 50), 0.9f, 0.5f)};
  v[0].var[0] = 1.0f;
  v[1].var[0] = 3.0f;
  v[2].var[0] = -2.0f;
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle(v[0], v[1], v[2], 1, vp, t));
  EXPECT_TRUE(t.affine);
  // The plane holds the plain varying.
  for (const auto& vert : v) {
    EXPECT_NEAR(plane_at(t.var[0], t, vert.x / 256.0, vert.y / 256.0), vert.var[0], 1e-5);
  }
  // Linear in screen space: the value at the centroid is the mean.
  const double cx = (v[0].x + v[1].x + v[2].x) / 768.0, cy = (v[0].y + v[1].y + v[2].y) / 768.0;
  EXPECT_NEAR(plane_at(t.var[0], t, cx, cy), (1.0 + 3.0 - 2.0) / 3.0, 1e-5);
  v[2].inv_w = 0.25f;
  ASSERT_TRUE(setup_triangle(v[0], v[1], v[2], 1, vp, t));
  EXPECT_FALSE(t.affine);
}

// A triangle in view space seen by a pinhole camera: the perspective-correct value of an
// attribute linear in view space (here the view-space x and z) at a pixel centre equals the
// attribute at the point where that pixel's ray meets the triangle's plane.
TEST(TriangleSetup, PerspectiveCorrectMatchesRayIntersection) {
  const Viewport vp{256, 256};
  const double f = 1.5;  // focal length: x_ndc = f * X / -Z
  auto to_window = [&](double X, double Y, double Z) {
    const double w = -Z;
    return at((f * X / w + 1.0) * 0.5 * vp.width, (f * Y / w + 1.0) * 0.5 * vp.height);
  };
  // View-space vertex from a snapped window position and its depth (so the 3D triangle is
  // exactly the snapped one).
  struct V3 {
    double X, Y, Z;
  };
  auto unproject = [&](P p, double w) {
    const double xn = p.x / 256.0 / vp.width * 2.0 - 1.0, yn = p.y / 256.0 / vp.height * 2.0 - 1.0;
    return V3{xn * w / f, yn * w / f, -w};
  };
  const V3 src[3] = {{-1.0, -0.8, -2.0}, {1.5, -0.5, -6.0}, {0.2, 1.2, -3.5}};
  WindowVertex v[3];
  V3 view[3];
  for (int k = 0; k < 3; ++k) {
    const P p = to_window(src[k].X, src[k].Y, src[k].Z);
    view[k] = unproject(p, -src[k].Z);
    v[k] = vertex(p, 0.5f, static_cast<float>(1.0 / -view[k].Z));
    v[k].var[0] = static_cast<float>(view[k].X);
    v[k].var[1] = static_cast<float>(view[k].Z);
  }
  ASSERT_GT(area2({v[0].x, v[0].y}, {v[1].x, v[1].y}, {v[2].x, v[2].y}), 0);
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle(v[0], v[1], v[2], 2, vp, t));
  EXPECT_FALSE(t.affine);
  // Plane of the view-space triangle: n . P = d.
  const V3 e1{view[1].X - view[0].X, view[1].Y - view[0].Y, view[1].Z - view[0].Z};
  const V3 e2{view[2].X - view[0].X, view[2].Y - view[0].Y, view[2].Z - view[0].Z};
  const V3 n{e1.Y * e2.Z - e1.Z * e2.Y, e1.Z * e2.X - e1.X * e2.Z, e1.X * e2.Y - e1.Y * e2.X};
  const double d = n.X * view[0].X + n.Y * view[0].Y + n.Z * view[0].Z;
  int checked = 0;
  for (int j = t.min_y; j <= t.max_y; j += 3) {
    for (int i = t.min_x; i <= t.max_x; i += 3) {
      if (!covers(t, i, j)) continue;
      // Ray through the pixel centre: direction (xn / f, yn / f, -1).
      const double xn = (i + 0.5) / vp.width * 2.0 - 1.0, yn = (j + 0.5) / vp.height * 2.0 - 1.0;
      const V3 dir{xn / f, yn / f, -1.0};
      const double s = d / (n.X * dir.X + n.Y * dir.Y + n.Z * dir.Z);
      const float iw = eval_plane(t.inv_w, t, i, j);
      EXPECT_NEAR(eval_plane(t.var[0], t, i, j) / iw, s * dir.X, 1e-4) << i << "," << j;
      EXPECT_NEAR(eval_plane(t.var[1], t, i, j) / iw, s * dir.Z, 1e-4) << i << "," << j;
      EXPECT_NEAR(iw, 1.0 / s, 1e-5) << i << "," << j;  // 1/w = 1/-Z
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// ---------------------------------------------------------------------------------------------
// The fill rule, case by case. Vertices at pixel centres, so edges run through rows or columns
// of centres.

TEST(FillRule, SharedDiagonalGoesToTheTriangleOnItsLeftEdgeSide) {
  const Viewport vp{16, 16};
  // Square with corners at the centres of pixels (2,2) and (10,10), split along the diagonal.
  const P p00 = center(2, 2), p10 = center(10, 2), p11 = center(10, 10), p01 = center(2, 10);
  TriangleSetup lower, upper;
  ASSERT_TRUE(setup_ccw(p00, p10, p11, vp, lower));  // below the diagonal, the diagonal on its left
  ASSERT_TRUE(setup_ccw(p00, p11, p01, vp, upper));  // above it, the diagonal on its right
  for (int k = 3; k <= 9; ++k) {
    EXPECT_TRUE(covers(lower, k, k)) << k;
    EXPECT_FALSE(covers(upper, k, k)) << k;
  }
  // The square's own edges: left (x = 2.5) and top (y = 10.5) in, bottom and right out.
  expect_exact_union({{p00, p10, p11}, {p00, p11, p01}}, {p00, p10, p11, p01}, vp);
  Coverage cov(vp);
  add_brute(lower, cov);
  add_brute(upper, cov);
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      EXPECT_EQ(cov(i, j), (i >= 2 && i <= 9 && j >= 3 && j <= 10) ? 1 : 0) << i << "," << j;
    }
  }
}

TEST(FillRule, SharedHorizontalEdgeGoesToTheTriangleBelow) {
  const Viewport vp{16, 16};
  const P l = center(2, 5), r = center(10, 5), top = center(6, 9), bottom = center(6, 1);
  TriangleSetup above, below;
  ASSERT_TRUE(setup_ccw(l, r, top, vp, above));     // the shared edge is its bottom edge
  ASSERT_TRUE(setup_ccw(l, bottom, r, vp, below));  // the shared edge is its top edge
  for (int i = 3; i <= 9; ++i) {
    EXPECT_TRUE(covers(below, i, 5)) << i;
    EXPECT_FALSE(covers(above, i, 5)) << i;
  }
  // The left vertex lies on two top-left edges of `below`; the right one on none.
  EXPECT_TRUE(covers(below, 2, 5));
  EXPECT_FALSE(covers(below, 10, 5));
  EXPECT_FALSE(covers(above, 2, 5));
  EXPECT_FALSE(covers(above, 10, 5));
  expect_exact_union({{l, r, top}, {l, bottom, r}}, {l, bottom, r, top}, vp);
}

TEST(FillRule, SharedVerticalEdgeGoesToTheTriangleOnTheRight) {
  const Viewport vp{16, 16};
  const P lo = center(6, 1), hi = center(6, 9), left = center(2, 5), right = center(10, 5);
  TriangleSetup west, east;
  ASSERT_TRUE(setup_ccw(lo, hi, left, vp, west));   // the shared edge is its right edge
  ASSERT_TRUE(setup_ccw(hi, lo, right, vp, east));  // the shared edge is its left edge
  for (int j = 2; j <= 8; ++j) {
    EXPECT_TRUE(covers(east, 6, j)) << j;
    EXPECT_FALSE(covers(west, 6, j)) << j;
  }
  expect_exact_union({{lo, hi, left}, {hi, lo, right}}, {lo, right, hi, left}, vp);
}

TEST(FillRule, TopEdgeInBottomEdgeOut) {
  const Viewport vp{16, 16};
  TriangleSetup t;
  // Horizontal bottom edge on row 2 (y = 2.5): excluded.
  ASSERT_TRUE(setup_ccw(center(2, 2), center(10, 2), center(6, 8), vp, t));
  for (int i = 0; i < 16; ++i) EXPECT_FALSE(covers(t, i, 2)) << i;
  EXPECT_TRUE(covers(t, 6, 3));
  // Horizontal top edge on row 8 (y = 8.5): included, from the left vertex (on a left edge too)
  // up to but not including the right vertex (on a right edge).
  ASSERT_TRUE(setup_ccw(center(6, 2), center(10, 8), center(2, 8), vp, t));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(covers(t, i, 8), i >= 2 && i <= 9) << i;
  for (int i = 0; i < 16; ++i) EXPECT_FALSE(covers(t, i, 9)) << i;
}

TEST(FillRule, LeftEdgeInRightEdgeOut) {
  const Viewport vp{16, 16};
  TriangleSetup t;
  // Vertical left edge on column 2 (x = 2.5), going down: included. Its end points also lie on
  // the two other edges, which both go up (right edges), so the vertex pixels are excluded.
  ASSERT_TRUE(setup_ccw(center(2, 10), center(2, 2), center(10, 6), vp, t));
  for (int j = 3; j <= 9; ++j) EXPECT_TRUE(covers(t, 2, j)) << j;
  EXPECT_FALSE(covers(t, 2, 10));
  EXPECT_FALSE(covers(t, 2, 2));
  for (int j = 0; j < 16; ++j) EXPECT_FALSE(covers(t, 1, j)) << j;
  // Vertical right edge on column 10 (x = 10.5), going up: excluded.
  ASSERT_TRUE(setup_ccw(center(10, 2), center(10, 10), center(2, 6), vp, t));
  for (int j = 0; j < 16; ++j) EXPECT_FALSE(covers(t, 10, j)) << j;
  for (int j = 3; j <= 9; ++j) EXPECT_TRUE(covers(t, 9, j)) << j;
}

TEST(FillRule, PixelCentreOnASharedVertexIsCoveredOnce) {
  // Fans around a vertex exactly at a pixel centre, with spokes through rows, columns and
  // diagonals of centres: the centre pixel goes to exactly one triangle.
  const Viewport vp{48, 48};
  const P c = center(20, 20);
  for (int n : {4, 6, 8, 12}) {
    std::vector<P> ring;
    for (int k = 0; k < n; ++k) {
      const double ang = 2.0 * std::numbers::pi * k / n;
      ring.push_back(center(20 + static_cast<int>(std::lround(12 * std::cos(ang))),
                            20 + static_cast<int>(std::lround(12 * std::sin(ang)))));
    }
    std::vector<std::vector<P>> tris;
    for (int k = 0; k < n; ++k) tris.push_back({c, ring[k], ring[(k + 1) % n]});
    expect_exact_union(tris, ring, vp);
    int owners = 0;
    for (const auto& tri : tris) {
      TriangleSetup t;
      ASSERT_TRUE(setup_ccw(tri[0], tri[1], tri[2], vp, t));
      owners += covers(t, 20, 20) ? 1 : 0;
    }
    EXPECT_EQ(owners, 1) << n;
  }
}

// ---------------------------------------------------------------------------------------------
// The rasterizers against `covers`.

// Checks that brute force, scan_tile and scanline_spans agree on t over the whole viewport and
// that nothing outside the box is covered; returns the number of pixels covered.
int expect_same_coverage(const TriangleSetup& t, Coverage& brute, Coverage& tiled, Coverage& scan,
                         int& failures) {
  brute.clear();
  tiled.clear();
  scan.clear();
  add_brute(t, brute);
  add_tiled(t, tiled);
  add_scanline(t, scan);
  int covered = 0;
  for (int j = 0; j < brute.vp.height; ++j) {
    for (int i = 0; i < brute.vp.width; ++i) {
      const int b = brute(i, j);
      covered += b;
      const bool in_box = i >= t.min_x && i <= t.max_x && j >= t.min_y && j <= t.max_y;
      if ((!in_box && covers(t, i, j)) || tiled(i, j) != b || scan(i, j) != b) {
        if (++failures <= 10) {
          ADD_FAILURE() << "pixel " << i << "," << j << ": covers " << b << " tiled " << tiled(i, j)
                        << " scanline " << scan(i, j) << " in_box " << in_box << " triangle ("
                        << t.x[0] << "," << t.y[0] << ") (" << t.x[1] << "," << t.y[1] << ") ("
                        << t.x[2] << "," << t.y[2] << ")";
        }
      }
    }
  }
  return covered;
}

TEST(Rasterize, RandomTrianglesMatchBruteForce) {
  const Viewport vp{203, 157};  // not a multiple of the tile size
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> frac_kind(0, 3);
  // A coordinate in pixels snapped to fixed point, its sub-pixel part sometimes exactly a pixel
  // centre or a pixel edge.
  auto coord = [&](double v) {
    const int32_t whole = static_cast<int32_t>(std::floor(v));
    switch (frac_kind(rng)) {
      case 0:
        return whole * kSubpixelOne + kSubpixelHalf;
      case 1:
        return whole * kSubpixelOne;
      default:
        return static_cast<int32_t>(std::lround(v * kSubpixelOne));
    }
  };
  Coverage brute(vp), tiled(vp), scan(vp);
  int tested = 0, failures = 0;
  long covered = 0;
  int kinds[5] = {};
  for (int n = 0; tested < 6000 && n < 100000; ++n) {
    const int kind = n % 5;
    P p[3];
    const double cx = u(rng) * (vp.width + 40) - 20, cy = u(rng) * (vp.height + 40) - 20;
    if (kind == 3) {
      // Sliver: two far vertices, the third within a pixel of the line between them.
      const double len = 20 + u(rng) * 250, ang = u(rng) * 2 * std::numbers::pi,
                   off = (u(rng) - 0.5) * 2;
      const double dx = std::cos(ang), dy = std::sin(ang), t = u(rng);
      p[0] = {coord(cx), coord(cy)};
      p[1] = {coord(cx + len * dx), coord(cy + len * dy)};
      p[2] = {coord(cx + t * len * dx - off * dy), coord(cy + t * len * dy + off * dx)};
    } else {
      // 0: sub-pixel to a few pixels, 1: up to ~20, 2: larger than a tile, 4: anything.
      const double size = kind == 0 ? 0.3 + u(rng) * 3 : kind == 1 ? 20 : kind == 2 ? 150 : 400;
      for (auto& q : p) q = {coord(cx + (u(rng) - 0.5) * size), coord(cy + (u(rng) - 0.5) * size)};
    }
    TriangleSetup t;
    if (!setup_ccw(p[0], p[1], p[2], vp, t)) continue;
    ++tested;
    ++kinds[kind];
    covered += expect_same_coverage(t, brute, tiled, scan, failures);
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GE(tested, 5000);
  for (int k = 0; k < 5; ++k) EXPECT_GT(kinds[k], 500) << k;
  EXPECT_GT(covered, 1000000);  // the sample really includes large triangles
}

TEST(Rasterize, LongThinSlivers) {
  const Viewport vp{256, 192};
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Coverage brute(vp), tiled(vp), scan(vp);
  int failures = 0, tested = 0;
  for (int n = 0; n < 600; ++n) {
    // A thin quad split along its long diagonal; nearly axis-aligned ones every third time.
    const double ang = n % 3 == 0 ? (n % 2) * std::numbers::pi / 2 + (u(rng) - 0.5) * 0.01
                                  : u(rng) * std::numbers::pi;
    const double len = 60 + u(rng) * 200, width = 0.01 + u(rng) * (n % 2 ? 0.3 : 2.0);
    const double cx = 128 + (u(rng) - 0.5) * 60, cy = 96 + (u(rng) - 0.5) * 60;
    const double dx = std::cos(ang) * len / 2, dy = std::sin(ang) * len / 2;
    const double nx = -std::sin(ang) * width / 2, ny = std::cos(ang) * width / 2;
    const P a = at(cx - dx - nx, cy - dy - ny), b = at(cx + dx - nx, cy + dy - ny);
    const P c = at(cx + dx + nx, cy + dy + ny), d = at(cx - dx + nx, cy - dy + ny);
    if (area2(a, b, c) <= 0 || area2(a, c, d) <= 0 || area2(b, c, d) <= 0 || area2(a, b, d) <= 0) {
      continue;  // snapping made the quad degenerate or non-convex
    }
    for (const auto& tri : {std::vector<P>{a, b, c}, std::vector<P>{a, c, d}}) {
      TriangleSetup t;
      if (!setup_ccw(tri[0], tri[1], tri[2], vp, t)) continue;
      ++tested;
      expect_same_coverage(t, brute, tiled, scan, failures);
    }
    expect_exact_union({{a, b, c}, {a, c, d}}, {a, b, c, d}, vp);
    if (HasFailure()) break;
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(tested, 800);
}

// Convex hull (counter-clockwise, no collinear points) by Andrew's monotone chain.
std::vector<P> convex_hull(std::vector<P> pts) {
  std::sort(pts.begin(), pts.end(), [](P a, P b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  pts.erase(std::unique(pts.begin(), pts.end(), [](P a, P b) { return a.x == b.x && a.y == b.y; }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<P> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && area2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && area2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

TEST(Rasterize, SharedEdgeFansCoverThePolygonOnce) {
  const Viewport vp{160, 128};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int fans = 0;
  for (int n = 0; n < 120 && !HasFailure(); ++n) {
    const int count = 5 + static_cast<int>(u(rng) * 40);
    const double radius = n % 4 == 0 ? 1.5 + u(rng) * 4 : 5 + u(rng) * 90;
    const bool on_centres = n % 3 == 0;
    P c = at(u(rng) * vp.width, u(rng) * vp.height);
    if (on_centres) c = center(c.x / 256, c.y / 256);
    std::vector<P> ring;
    const double phase = u(rng) * 2 * std::numbers::pi;
    for (int k = 0; k < count; ++k) {
      // Evenly spaced with jitter below half a step: no gap reaches pi, so c stays inside.
      const double ang = phase + 2 * std::numbers::pi * (k + (u(rng) - 0.5) * 0.9) / count;
      const double x = c.x / 256.0 + radius * std::cos(ang),
                   y = c.y / 256.0 + radius * std::sin(ang);
      ring.push_back(on_centres
                         ? center(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)))
                         : at(x, y));
    }
    const std::vector<P> hull = convex_hull(ring);
    if (hull.size() < 3) continue;
    bool inside = true;
    for (size_t k = 0; k < hull.size(); ++k)
      inside &= area2(hull[k], hull[(k + 1) % hull.size()], c) > 0;
    if (!inside) continue;
    std::vector<std::vector<P>> tris;
    for (size_t k = 0; k < hull.size(); ++k)
      tris.push_back({c, hull[k], hull[(k + 1) % hull.size()]});
    expect_exact_union(tris, hull, vp);
    ++fans;
  }
  EXPECT_GT(fans, 80);
}

// ---------------------------------------------------------------------------------------------
// Watertightness of whole tessellations.

// Grid vertex coordinate: cell k of size `cell` (fixed point), jittered by up to a fifth of a
// cell (which keeps every cell convex), or else moved to the nearest pixel centre so that many
// edges run exactly through pixel centres. The screen's border stays put.
int32_t grid_coord(int k, int cells, double cell, bool on_centres, double jitter) {
  if (k == 0 || k == cells) return static_cast<int32_t>(std::lround(k * cell));
  if (on_centres) {
    return static_cast<int32_t>(std::floor(k * cell / kSubpixelOne)) * kSubpixelOne + kSubpixelHalf;
  }
  return static_cast<int32_t>(std::lround((k + jitter) * cell));
}

TEST(Watertight, JitteredGridCoversEveryPixelOnce) {
  for (const int variant : {0, 1, 2, 3}) {
    const bool on_centres = variant >= 2;
    const Viewport vp = variant % 2 ? Viewport{203, 157} : Viewport{200, 150};
    constexpr int kCols = 37, kRows = 23;
    std::mt19937 rng(3);
    const double cw = vp.width * 256.0 / kCols, ch = vp.height * 256.0 / kRows;
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::vector<P> grid((kCols + 1) * (kRows + 1));
    for (int j = 0; j <= kRows; ++j) {
      for (int i = 0; i <= kCols; ++i) {
        const double jx = jitter(rng), jy = jitter(rng);
        grid[j * (kCols + 1) + i] = {grid_coord(i, kCols, cw, on_centres, jx),
                                     grid_coord(j, kRows, ch, on_centres, jy)};
      }
    }
    std::uniform_int_distribution<int> coin(0, 1);
    std::vector<std::vector<P>> tris;
    for (int j = 0; j < kRows; ++j) {
      for (int i = 0; i < kCols; ++i) {
        const P a = grid[j * (kCols + 1) + i], b = grid[j * (kCols + 1) + i + 1];
        const P c = grid[(j + 1) * (kCols + 1) + i + 1], d = grid[(j + 1) * (kCols + 1) + i];
        if (coin(rng)) {
          tris.push_back({a, b, c});
          tris.push_back({a, c, d});
        } else {
          tris.push_back({a, b, d});
          tris.push_back({b, c, d});
        }
      }
    }
    const std::vector<P> screen = {
        {0, 0}, {vp.width * 256, 0}, {vp.width * 256, vp.height * 256}, {0, vp.height * 256}};
    expect_exact_union(tris, screen, vp);  // the screen polygon covers every pixel
    if (HasFailure()) break;
  }
}

TEST(Watertight, RotatedGridCoversEveryPixelOnce) {
  const Viewport vp{180, 130};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 7; ++trial) {
    // Trial 0: 45 degrees, no jitter, every vertex on a pixel centre and the edges through
    // diagonals of centres (the case where the bias decides). Then random angles with jitter.
    const bool exact = trial == 0;
    const double ang = exact ? std::numbers::pi / 4 : u(rng) * 2 * std::numbers::pi;
    const double cell = exact ? 4 * std::sqrt(2.0) : 3.0 + u(rng) * 9.0;
    const double jitter = exact ? 0.0 : 0.3 * cell;
    const double cx = vp.width / 2.0 + 0.5, cy = vp.height / 2.0 + 0.5;
    // A square grid reaching at least two cells past the screen's circumscribed circle, so
    // every pixel of the screen is well inside it whatever the rotation.
    const int half = static_cast<int>(std::ceil(std::hypot(cx, cy) / cell)) + 2;
    const double reach = half * cell;
    const int n = 2 * half;
    const double cs = std::cos(ang), sn = std::sin(ang);
    std::vector<P> grid((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const double lx = -reach + i * cell + (u(rng) - 0.5) * jitter;
        const double ly = -reach + j * cell + (u(rng) - 0.5) * jitter;
        grid[j * (n + 1) + i] = at(cx + cs * lx - sn * ly, cy + sn * lx + cs * ly);
      }
    }
    std::vector<std::vector<P>> tris;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const P a = grid[j * (n + 1) + i], b = grid[j * (n + 1) + i + 1];
        const P c = grid[(j + 1) * (n + 1) + i + 1], d = grid[(j + 1) * (n + 1) + i];
        if ((i + j + trial) % 2) {
          tris.push_back({a, b, c});
          tris.push_back({a, c, d});
        } else {
          tris.push_back({a, b, d});
          tris.push_back({b, c, d});
        }
      }
    }
    for (Raster r : kAllRasters) {
      Coverage cov(vp);
      for (const auto& tri : tris) {
        TriangleSetup t;
        if (setup_ccw(tri[0], tri[1], tri[2], vp, t)) add(r, t, cov);
      }
      int bad = 0;
      for (int j = 0; j < vp.height; ++j) {
        for (int i = 0; i < vp.width; ++i) {
          if (cov(i, j) != 1 && ++bad <= 5) {
            ADD_FAILURE() << name(r) << " trial " << trial << ": pixel " << i << "," << j
                          << " covered " << cov(i, j) << " times";
          }
        }
      }
      EXPECT_EQ(bad, 0) << name(r) << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace candela::raster
