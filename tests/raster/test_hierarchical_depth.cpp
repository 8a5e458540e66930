// Tests of the hierarchical depth (fragment/hierarchical_depth.h): the corner test is exact
// (a rectangle is behind the bound precisely when every pixel of it fails the depth test, as
// eval_plane evaluates them), the tile bound is the tile's farthest depth, and a frame that
// rejects whole tiles by it gives the same pixels and counters as the scanline reference, which
// tests every pixel. Random cases use std::mt19937 with fixed seeds, so failures replay.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/fixed.h"
#include "raster/fragment/hierarchical_depth.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {
namespace {

WindowVertex corner(double x, double y, float z) {
  WindowVertex v;
  v.x = snap_to_fixed(x);
  v.y = snap_to_fixed(y);
  v.z = z;
  v.inv_w = 1;
  std::fill(std::begin(v.var), std::end(v.var), 0.0f);
  return v;
}

bool fails(float z, float stored, DepthFunc f) {
  return f == DepthFunc::Less ? !(z < stored) : !(z <= stored);
}

// Against every pixel of random rectangles: behind() is true exactly when all of them fail.
TEST(HierarchicalDepth, CornerTestAgreesWithEveryPixel) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> pos(-40, 200);
  std::uniform_real_distribution<float> depth(0, 1);
  std::uniform_int_distribution<int> px(0, 127), size(0, 40);
  const Viewport vp{256, 256};
  int behind_cases = 0, visible_cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    WindowVertex a = corner(pos(rng), pos(rng), depth(rng));
    WindowVertex b = corner(pos(rng), pos(rng), depth(rng));
    const WindowVertex c = corner(pos(rng), pos(rng), depth(rng));
    const int64_t area = int64_t{b.x - a.x} * (c.y - a.y) - int64_t{c.x - a.x} * (b.y - a.y);
    if (area == 0) continue;
    if (area < 0) std::swap(a, b);
    TriangleSetup t;
    if (!setup_triangle(a, b, c, 0, vp, t)) continue;
    const int x0 = px(rng), y0 = px(rng);
    const int x1 = x0 + size(rng), y1 = y0 + size(rng);
    // A bound near the plane's values over the rectangle, so both outcomes occur.
    const float z_max = eval_plane(t.z, t, px(rng), px(rng)) + (depth(rng) - 0.5f) * 0.05f;
    for (DepthFunc f : {DepthFunc::Less, DepthFunc::LessEqual}) {
      bool all_fail = true;
      for (int j = y0; j <= y1 && all_fail; ++j)
        for (int i = x0; i <= x1 && all_fail; ++i)
          all_fail = fails(eval_plane(t.z, t, i, j), z_max, f);
      ASSERT_EQ(behind(t, x0, y0, x1, y1, z_max, f), all_fail)
          << "trial " << trial << " rectangle " << x0 << "," << y0 << " - " << x1 << "," << y1;
      ++(all_fail ? behind_cases : visible_cases);
    }
  }
  EXPECT_GT(behind_cases, 500);
  EXPECT_GT(visible_cases, 500);
}

// Equal to the bound fails "less" but passes "less or equal".
TEST(HierarchicalDepth, EqualDepthFailsLessAndPassesLessEqual) {
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle(corner(0, 0, 0.5f), corner(100, 0, 0.5f), corner(0, 100, 0.5f), 0,
                             {128, 128}, t));
  EXPECT_TRUE(behind(t, 2, 2, 20, 20, 0.5f, DepthFunc::Less));
  EXPECT_FALSE(behind(t, 2, 2, 20, 20, 0.5f, DepthFunc::LessEqual));
  EXPECT_TRUE(behind(t, 2, 2, 20, 20, 0.25f, DepthFunc::LessEqual));
}

TEST(HierarchicalDepth, TileBoundIsTheFarthestDepth) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> depth(0, 1);
  std::vector<float> d(kTilePixels);
  for (float& z : d) z = depth(rng) * 0.5f;
  d[kTilePixels - 1] = 0.75f;
  EXPECT_EQ(tile_max_depth(d.data()), 0.75f);
  d[17] = 0.875f;
  EXPECT_EQ(tile_max_depth(d.data()), 0.875f);
}

// Sixteen tilted full-screen layers at distinct depths, nearest first (the case the bound is
// for), as one mesh each: every pixel is shaded once and fails the other fifteen times, with
// the same pixels and counters as the scanline reference and for any thread count.
TEST(HierarchicalDepth, FrontToBackLayersMatchTheScanlineReference) {
  constexpr int kW = 301, kH = 203, kLayers = 16;
  scene::Scene sc;
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  sc.materials = {m};
  for (int l = 0; l < kLayers; ++l) {
    scene::Mesh mesh;
    const float z = -0.1f * float(l);
    // Slopes of 0.02 across the view: the layers never cross, the depth planes are not flat.
    mesh.positions = {{-3, -3, z - 0.06f}, {3, -3, z}, {3, 3, z + 0.06f}, {-3, 3, z}};
    const float t = float(l) / kLayers;
    mesh.colors = {{1, t, 0}, {0, 1, t}, {t, 0, 1}, {1, 1, t}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    sc.meshes.push_back(std::move(mesh));
    sc.nodes.push_back({"layer", {}, static_cast<scene::MeshId>(l), 0, {}});
    sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
  }
  sc.camera.eye = {0, 0, 2};
  const auto render_with = [&](RasterSettings rs, RasterStats& stats) {
    auto fb = make_framebuffer(kW, kH, false);
    EXPECT_TRUE(fb.ok());
    auto st = render(sc, rs, *fb);
    EXPECT_TRUE(st.ok());
    if (st.ok()) stats = *st;
    return std::move(fb).value();
  };
  RasterSettings rs;
  rs.rasterizer = RasterizerKind::Scanline;
  RasterStats ref_stats;
  const Framebuffer ref = render_with(rs, ref_stats);
  const size_t pixels = size_t(kW) * kH;
  EXPECT_EQ(ref_stats.fragments_shaded, pixels);
  EXPECT_EQ(ref_stats.depth_failures, (kLayers - 1) * pixels);
  rs.rasterizer = RasterizerKind::Tiled;
  for (DepthFunc f : {DepthFunc::Less, DepthFunc::LessEqual}) {
    rs.depth_func = f;
    for (int threads : {1, 2, 3}) {
      rs.threads = threads;
      RasterStats stats;
      const Framebuffer fb = render_with(rs, stats);
      EXPECT_TRUE(fb.r == ref.r && fb.g == ref.g && fb.b == ref.b && fb.depth == ref.depth)
          << threads << " threads";
      EXPECT_EQ(stats.fragments_covered, ref_stats.fragments_covered);
      EXPECT_EQ(stats.fragments_shaded, ref_stats.fragments_shaded);
      EXPECT_EQ(stats.depth_failures, ref_stats.depth_failures);
    }
  }
}

}  // namespace
}  // namespace candela::raster
