// Multisampling: the fill rule holds per sample (a jittered grid covers every sample of every
// pixel exactly once), edges approach the exact area coverage of a 16x16 supersampled
// reference, and labels (ids, depth) stay exactly those of the non-anti-aliased render.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/pipeline.h"
#include "raster/rasterize/multisample.h"
#include "scene/shapes.h"

namespace candela::raster {
namespace {

WindowVertex at(int32_t x, int32_t y) {
  WindowVertex v;
  v.x = x, v.y = y;
  return v;
}

TEST(Msaa, JitteredGridCoversEverySampleExactlyOnce) {
  const Viewport vp{150, 100};
  std::mt19937 rng(5);
  std::uniform_int_distribution<int32_t> jitter(-90, 90);
  constexpr int kNx = 13, kNy = 9;
  std::vector<WindowVertex> grid;
  for (int j = 0; j <= kNy; ++j)
    for (int i = 0; i <= kNx; ++i) {
      const bool edge = i == 0 || j == 0 || i == kNx || j == kNy;
      grid.push_back(at(i * vp.width * 256 / kNx + (edge ? 0 : jitter(rng)),
                        j * vp.height * 256 / kNy + (edge ? 0 : jitter(rng))));
    }
  for (int samples : {2, 4, 8}) {
    std::vector<int> count(size_t(vp.width) * vp.height * samples, 0);
    SampleMask pixels[kTileSize * kTileSize];
    const auto draw = [&](const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
      TriangleSetup t;
      if (!setup_triangle(a, b, c, 0, vp, t, 1)) return;
      for (int ty = 0; ty < vp.height; ty += kTileSize)
        for (int tx = 0; tx < vp.width; tx += kTileSize) {
          const int n = scan_tile_samples(t, samples, tx, ty, pixels);
          for (int p = 0; p < n; ++p)
            for (int s = 0; s < samples; ++s)
              if (pixels[p].mask & (1u << s))
                ++count[(size_t(pixels[p].y) * vp.width + pixels[p].x) * samples + s];
        }
    };
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const auto& a = grid[j * (kNx + 1) + i];
        const auto& b = grid[j * (kNx + 1) + i + 1];
        const auto& c = grid[(j + 1) * (kNx + 1) + i];
        const auto& d = grid[(j + 1) * (kNx + 1) + i + 1];
        draw(a, b, d);
        draw(a, d, c);
      }
    for (size_t k = 0; k < count.size(); ++k)
      ASSERT_EQ(count[k], 1) << samples << " samples, slot " << k;
  }
}

scene::Scene tilted_square() {
  scene::Scene sc;
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color = {1, 1, 1};
  sc.materials = {m};
  scene::Mesh q;
  q.positions = {{-0.6f, -0.6f, 0}, {0.6f, -0.6f, 0}, {0.6f, 0.6f, 0}, {-0.6f, 0.6f, 0}};
  q.indices = {0, 1, 2, 0, 2, 3};
  sc.meshes = {q};
  sc.nodes.push_back({"square", rotate_axis_angle({0, 0, 1}, 17), 0, 0, {}});
  sc.roots = {0};
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = 2;
  sc.image.background = {0, 0, 0};
  return sc;
}

// Mean absolute coverage error over the pixels the reference sees as partly covered.
double edge_error(int samples) {
  constexpr int kW = 64, kRef = 16;
  const scene::Scene sc = tilted_square();
  auto ref = make_framebuffer(kW * kRef, kW * kRef);
  EXPECT_TRUE(render(sc, RasterSettings{}, *ref));
  auto fb = make_framebuffer(kW, kW, false, 0, samples);
  EXPECT_TRUE(render(sc, RasterSettings{}, *fb));
  double sum = 0;
  int edge_pixels = 0;
  for (int y = 0; y < kW; ++y)
    for (int x = 0; x < kW; ++x) {
      double cover = 0;
      for (int j = 0; j < kRef; ++j)
        for (int i = 0; i < kRef; ++i) cover += ref->r[ref->index(x * kRef + i, y * kRef + j)];
      cover /= kRef * kRef;
      if (cover <= 0 || cover >= 1) continue;
      sum += std::fabs(fb->r[fb->index(x, y)] - cover);
      ++edge_pixels;
    }
  EXPECT_GT(edge_pixels, 100);
  return sum / edge_pixels;
}

TEST(Msaa, EdgesApproachTheSupersampledReference) {
  const double none = edge_error(1), two = edge_error(2), four = edge_error(4),
               eight = edge_error(8);
  // Without AA an edge pixel is all or nothing (mean error about 0.25); n samples quantise the
  // coverage to 1/n, so the error shrinks with n.
  EXPECT_GT(none, 0.18);
  EXPECT_LT(two, 0.2);
  EXPECT_LT(four, 0.1);
  EXPECT_LT(eight, 0.06);
  EXPECT_LT(eight, four);
}

TEST(Msaa, LabelsAndDepthAreThoseOfTheUnAntiAliasedRender) {
  scene::Scene sc = tilted_square();
  sc.meshes.push_back(scene::make_uv_sphere(0.5f, 24, 12));
  sc.nodes.push_back({"ball", translate({0.4f, 0.2f, 0.5f}), 1, 0, {}});
  sc.roots.push_back(1);
  const uint32_t aovs = kAovObjectId | kAovDepth;
  auto plain = make_framebuffer(96, 96, false, aovs);
  auto msaa = make_framebuffer(96, 96, false, aovs, 4);
  ASSERT_TRUE(render(sc, RasterSettings{}, *plain));
  ASSERT_TRUE(render(sc, RasterSettings{}, *msaa));
  size_t diff = 0, first = 0;
  for (size_t i = 0; i < plain->depth.size(); ++i)
    if (plain->depth[i] != msaa->depth[i] && diff++ == 0) first = i;
  EXPECT_EQ(diff, 0u) << "first at slot " << first << ": " << plain->depth[first] << " vs "
                      << msaa->depth[first];
  EXPECT_EQ(plain->aov.object_id, msaa->aov.object_id);
  EXPECT_EQ(plain->aov.depth, msaa->aov.depth);
  EXPECT_EQ(plain->depth, msaa->depth);
  EXPECT_NE(plain->r, msaa->r);  // the colour is anti-aliased
}

TEST(Msaa, UnsupportedSampleCountsAreRefused) {
  EXPECT_FALSE(make_framebuffer(8, 8, false, 0, 3));
  EXPECT_FALSE(make_framebuffer(8, 8, false, 0, 16));
}

}  // namespace
}  // namespace candela::raster
