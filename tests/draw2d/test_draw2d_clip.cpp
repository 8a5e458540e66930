// Tests of draw2d clipping: Cohen-Sutherland and Liang-Barsky agree on seeded random segments
// (2D rectangle and homogeneous view volume); Sutherland-Hodgman areas equal exact intersection
// areas of convex pairs; concave subjects and the rectangle scissor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "draw2d/line_clip.h"
#include "draw2d/polygon_clip.h"
#include "raster/geometry/clip.h"
#include "raster/geometry/clip_line.h"

namespace candela::draw2d {
namespace {

TEST(Draw2dLineClip, CohenSutherlandAndLiangBarskyAgree2d) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-50, 150);
  const ClipRect r{0, 0, 100, 60};
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec2d a{u(rng), u(rng)}, b{u(rng), u(rng)};
    if (i % 7 == 0) a.x = 0;  // on a boundary
    Vec2d a1 = a, b1 = b, a2 = a, b2 = b;
    const bool cs = clip_line_cohen_sutherland(a1, b1, r), lb = clip_line_liang_barsky(a2, b2, r);
    ASSERT_EQ(cs, lb) << a.x << "," << a.y << " " << b.x << "," << b.y;
    if (!cs) continue;
    ++accepted;
    EXPECT_NEAR(a1.x, a2.x, 1e-9);
    EXPECT_NEAR(a1.y, a2.y, 1e-9);
    EXPECT_NEAR(b1.x, b2.x, 1e-9);
    EXPECT_NEAR(b1.y, b2.y, 1e-9);
    EXPECT_EQ(outcode_2d(a2, {-1e-9, -1e-9, 100 + 1e-9, 60 + 1e-9}), 0);
  }
  EXPECT_GT(accepted, 3000);
}

TEST(Draw2dLineClip, HomogeneousAgreeAndStayInside) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-3, 3), w(-0.5f, 3);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec4 a{u(rng), u(rng), u(rng), w(rng)}, b{u(rng), u(rng), u(rng), w(rng)};
    Vec4 a1 = a, b1 = b, a2 = a, b2 = b;
    const bool cs = raster::clip_line_homogeneous_cohen_sutherland(a1, b1);
    const bool lb = raster::clip_line_homogeneous_liang_barsky(a2, b2);
    if (cs != lb) {
      // Only a grazing segment (touching the volume within float rounding) may differ.
      const Vec4& p = cs ? a1 : a2;
      const Vec4& q = cs ? b1 : b2;
      EXPECT_LT(std::fabs(p.x - q.x) + std::fabs(p.y - q.y) + std::fabs(p.z - q.z), 1e-3f);
      continue;
    }
    if (!cs) continue;
    ++accepted;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(a1[k], a2[k], 1e-4f);
      EXPECT_NEAR(b1[k], b2[k], 1e-4f);
    }
    for (int plane = 0; plane < 6; ++plane) EXPECT_GE(raster::clip_distance(a2, plane), -1e-5f);
  }
  EXPECT_GT(accepted, 1000);
}

Ring convex_hull(std::vector<Vec2d> p) {
  std::sort(p.begin(), p.end(),
            [](Vec2d a, Vec2d b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  Ring h;
  for (int pass = 0; pass < 2; ++pass) {
    const size_t base = h.size();
    for (const Vec2d& v : p) {
      while (h.size() >= base + 2 &&
             scene::cross(h[h.size() - 1] - h[h.size() - 2], v - h[h.size() - 2]) <= 0)
        h.pop_back();
      h.push_back(v);
    }
    h.pop_back();
    std::reverse(p.begin(), p.end());
  }
  return h;
}

bool inside_convex(Vec2d p, const Ring& c) {
  for (size_t i = 0; i < c.size(); ++i)
    if (scene::cross(c[(i + 1) % c.size()] - c[i], p - c[i]) < 0) return false;
  return true;
}

// Exact reference: the hull of the vertices of each inside the other and all edge crossings.
double intersection_area(const Ring& a, const Ring& b) {
  std::vector<Vec2d> pts;
  for (const Vec2d& v : a)
    if (inside_convex(v, b)) pts.push_back(v);
  for (const Vec2d& v : b)
    if (inside_convex(v, a)) pts.push_back(v);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      const Vec2d p = a[i], r = a[(i + 1) % a.size()] - p, q = b[j], s = b[(j + 1) % b.size()] - q;
      const double den = scene::cross(r, s);
      if (den == 0) continue;
      const double t = scene::cross(q - p, s) / den, u = scene::cross(q - p, r) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) pts.push_back(p + r * t);
    }
  if (pts.size() < 3) return 0;
  return std::fabs(signed_area(convex_hull(pts)));
}

TEST(Draw2dPolygonClip, SutherlandHodgmanAreaEqualsExactIntersection) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 10);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec2d> pa, pb;
    for (int k = 0; k < 8; ++k) pa.push_back({u(rng), u(rng)});
    for (int k = 0; k < 6; ++k) pb.push_back({u(rng) + 3, u(rng) - 2});
    const Ring a = convex_hull(pa), b = convex_hull(pb);
    Ring b_cw(b.rbegin(), b.rend());
    const double want = intersection_area(a, b);
    EXPECT_NEAR(std::fabs(signed_area(clip_polygon_convex(a, b))), want, 1e-9 * (1 + want));
    EXPECT_NEAR(std::fabs(signed_area(clip_polygon_convex(a, b_cw))), want, 1e-9 * (1 + want));
  }
}

TEST(Draw2dPolygonClip, ConcaveSubjectKeepsAreaAndRectangleScissor) {
  // A U shape clipped by a band across both arms: two pieces joined by zero-area edges.
  const Ring u_shape{{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {3, 3}, {3, 10}, {0, 10}};
  const Ring clipped = clip_polygon_rect(u_shape, {-1, 5, 11, 8});
  EXPECT_NEAR(std::fabs(signed_area(clipped)), 2 * 3 * 3, 1e-12);
  const Ring square{{-1e30, -1e30}, {1e30, -1e30}, {1e30, 1e30}, {-1e30, 1e30}};
  EXPECT_NEAR(signed_area(clip_polygon_rect(square, {0, 0, 4, 5})), 20, 1e-9);
}

}  // namespace
}  // namespace candela::draw2d
