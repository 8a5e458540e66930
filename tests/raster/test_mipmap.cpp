// Mip level selection from screen-space uv derivatives: a checkerboard plane receding to the
// horizon turns to its mean grey in the distance with trilinear filtering, where point
// sampling of the full-resolution texture aliases into moire.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/pipeline.h"
#include "shading/texture.h"

namespace candela::raster {
namespace {

scene::Scene receding_checkerboard(scene::Filter filter) {
  scene::Scene sc;
  scene::Texture checker;
  constexpr int kSize = 256, kCell = 4;
  scene::MipLevel level{kSize, kSize, {}};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float v = ((x / kCell + y / kCell) & 1) ? 1.0f : 0.0f;
      level.texels.push_back({v, v, v, 1});
    }
  checker.levels.push_back(level);
  scene::build_mipmaps(checker);
  sc.textures = {checker};
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color = {1, 1, 1};
  m.color_texture.texture = 0;
  m.color_texture.filter = filter;
  m.color_texture.transform.scale = {8, 8};  // the texture repeats 8 times across the plane
  sc.materials = {m};
  scene::Mesh plane;
  const float s = 200;
  plane.positions = {{-s, 0, s}, {s, 0, s}, {s, 0, -s}, {-s, 0, -s}};
  plane.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  plane.indices = {0, 1, 2, 0, 2, 3};
  sc.meshes = {plane};
  sc.nodes.push_back({"floor", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0, 1, 0};
  sc.camera.target = {0, 0.8f, -10};
  sc.camera.far = 1000;
  return sc;
}

// Mean squared deviation from the texture's mean (0.5) in the band of rows just below the
// horizon, where many texels fall into each pixel: the energy of the aliased high frequencies.
double far_band_energy(scene::Filter filter) {
  const int w = 256, h = 192;
  auto fb = make_framebuffer(w, h);
  EXPECT_TRUE(render(receding_checkerboard(filter), RasterSettings{}, *fb));
  double sum = 0;
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (fb->depth[fb->index(x, y)] >= 1) continue;  // sky
      // Keep only distant ground: window depth close to 1 (view distance above ~60).
      if (fb->depth[fb->index(x, y)] < 0.9985f) continue;
      const double d = fb->r[fb->index(x, y)] - 0.5;
      sum += d * d;
      ++n;
    }
  EXPECT_GT(n, 500);
  return sum / n;
}

TEST(Mipmap, DistantCheckerboardTurnsGreyInsteadOfAliasing) {
  const double nearest = far_band_energy(scene::Filter::Nearest);
  const double trilinear = far_band_energy(scene::Filter::Trilinear);
  EXPECT_GT(nearest, 0.2);     // point sampling: pixels are black or white at random (0.25)
  EXPECT_LT(trilinear, 0.01);  // stated bound: within 0.1 of the mean grey on average
}

}  // namespace
}  // namespace candela::raster
