// Toon shading, image-space edges and hatching:
// - every lit pixel of a toon sphere takes one of the N band values exactly, and the band it
//   takes is the band of N.L on the analytic sphere at that pixel (away from a threshold by
//   more than the tessellation's normal error);
// - image-space edges are found along a depth step and on a surface's outline, never on a
//   plane, however tilted, nor across the flat faces of a rendered floor;
// - the tonal art map's tones nest (darker tones keep every stroke of lighter ones), darken
//   monotonically and keep their tone at every mip level.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "raster/npr/hatching.h"
#include "raster/npr/image_edges.h"
#include "raster/pipeline.h"
#include "scene/shapes.h"
#include "shading/toon.h"

namespace candela::raster::npr {
namespace {

// An orthographic view of a unit sphere at the origin, from +z, under one directional light.
constexpr int kSize = 200;
constexpr float kOrthoHeight = 2.4f;
const Vec3 kToLight = normalize(Vec3{0.5f, 0.6f, 0.62f});

scene::Scene toon_sphere(const scene::ToonModel& toon) {
  scene::Scene sc;
  scene::Material m;
  m.color = {1, 1, 1};
  m.model = toon;
  sc.materials = {m};
  sc.meshes = {scene::make_uv_sphere(1, 192, 96)};
  sc.nodes.push_back({"ball", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = kOrthoHeight;
  sc.camera.eye = {0, 0, 5};
  sc.ambient_light = {0, 0, 0};
  sc.image.background = {0.25f, 0.25f, 0.25f};
  sc.lights.push_back(scene::DirectionalLight{-kToLight, {1, 1, 1}, 1});
  return sc;
}

// Renders the toon sphere; for every pixel well inside the disk, its observed band against the
// band of the analytic N.L. Returns how many pixels each band has.
std::vector<size_t> check_bands(const scene::ToonModel& toon) {
  auto fb = make_framebuffer(kSize, kSize);
  auto st = render(toon_sphere(toon), RasterSettings{}, *fb);
  EXPECT_TRUE(st);
  // The interpolated normals of the tessellation stray from the sphere's by less than this in
  // N.L (192 x 96 segments: about 1/100 of a radian).
  constexpr float kNormalError = 0.01f;
  std::vector<size_t> per_band(size_t(toon.bands), 0);
  size_t checked = 0, mismatched = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float X = ((float(x) + 0.5f) / kSize * 2 - 1) * kOrthoHeight / 2;
      const float Y = ((float(y) + 0.5f) / kSize * 2 - 1) * kOrthoHeight / 2;
      const float r2 = X * X + Y * Y;
      if (r2 > 0.95f * 0.95f) continue;  // the outline: facets and the analytic disk differ
      const Color c = fb->color(x, y);
      // One of the band values, exactly (white surface, white light, no ambient).
      int band = -1;
      for (int k = 0; k < toon.bands; ++k)
        if (c.x == shading::toon_level(toon, k) && c.y == c.x && c.z == c.x) band = k;
      EXPECT_GE(band, 0) << "pixel " << x << "," << y << " = " << c.x;
      if (band < 0) return per_band;
      ++per_band[size_t(band)];
      const Vec3 n{X, Y, std::sqrt(1 - r2)};
      const float n_dot_l = dot(n, kToLight);
      bool near_threshold = std::abs(n_dot_l) < kNormalError;
      for (int k = 1; k < toon.bands; ++k)
        near_threshold |= std::abs(n_dot_l - shading::toon_threshold(toon, k)) < kNormalError;
      if (near_threshold) continue;
      ++checked;
      const int expected = n_dot_l <= 0 ? 0 : shading::toon_band(toon, n_dot_l);
      mismatched += band != expected;
    }
  EXPECT_GT(checked, size_t(kSize * kSize / 4));
  EXPECT_EQ(mismatched, 0u);
  return per_band;
}

TEST(Toon, EveryPixelTakesABandValueAndBoundariesFollowTheAnalyticSphere) {
  scene::ToonModel even;
  even.bands = 4;
  for (size_t n : check_bands(even)) EXPECT_GT(n, 200u);
  scene::ToonModel uneven;
  uneven.bands = 3;
  uneven.thresholds[0] = 0.2f, uneven.thresholds[1] = 0.9f;
  uneven.explicit_thresholds = true;
  for (size_t n : check_bands(uneven)) EXPECT_GT(n, 200u);
}

TEST(Toon, TheOptionTurnsPhongMaterialsIntoBands) {
  scene::Scene sc = toon_sphere({});
  sc.materials[0].model = scene::PhongModel{};
  RasterSettings rs;
  rs.npr.toon_bands = 5;
  auto fb = make_framebuffer(64, 64);
  ASSERT_TRUE(render(sc, rs, *fb));
  std::set<float> values;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (fb->depth[fb->index(x, y)] < 1) values.insert(fb->color(x, y).x);
  EXPECT_LE(values.size(), 5u);
  EXPECT_GE(values.size(), 4u);  // the darkest band may hide behind the limb
}

// A perspective projection's depth row (near 0.1, far 100), and a framebuffer whose window
// depth is that of the view depth given per pixel, normals all facing the eye.
constexpr float kNear = 0.1f, kFar = 100;
const DepthRow kRow{false, -(kFar + kNear) / (kFar - kNear), -2 * kFar* kNear / (kFar - kNear)};

Framebuffer depth_image(int w, int h, auto depth_at) {
  Framebuffer fb = *make_framebuffer(w, h, false, kAovNormalView);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = fb.index(x, y);
      const float z_ndc = kRow.p23 / depth_at(x, y) - kRow.p22;
      fb.depth[i] = (z_ndc + 1) / 2;
      fb.aov.normal_view[0][i] = 0, fb.aov.normal_view[1][i] = 0, fb.aov.normal_view[2][i] = 1;
    }
  return fb;
}

TEST(ImageEdges, FoundAlongADepthStepAndNotOnATiltedPlane) {
  // Left half at depth 2, right half at 3: the columns next to the step are edges, no other.
  const Framebuffer step = depth_image(48, 32, [](int x, int) { return x < 24 ? 2.0f : 3.0f; });
  const std::vector<uint8_t> m = detect_image_edges(step, kRow, 0.05f, 60);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x)
      EXPECT_EQ(m[step.index(x, y)] != 0, x == 23 || x == 24) << x << "," << y;
  // A plane seen in perspective: inverse depth affine in the pixel, a steep slope.
  const Framebuffer plane = depth_image(
      48, 32, [](int x, int y) { return 1.0f / (0.9f - 0.015f * float(x) + 0.004f * float(y)); });
  for (uint8_t e : detect_image_edges(plane, kRow, 0.05f, 60)) EXPECT_EQ(e, 0);
}

TEST(ImageEdges, NormalsThatTurnPastTheCreaseAngleAreEdges) {
  Framebuffer fb = depth_image(16, 16, [](int, int) { return 2.0f; });
  for (int y = 0; y < 16; ++y)
    for (int x = 8; x < 16; ++x) {  // the right half faces sideways
      const size_t i = fb.index(x, y);
      fb.aov.normal_view[0][i] = 1, fb.aov.normal_view[2][i] = 0;
    }
  const std::vector<uint8_t> m = detect_image_edges(fb, kRow, 0.05f, 60);
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(m[fb.index(x, y)] != 0, x == 7) << x << "," << y;
}

TEST(ImageEdges, ARenderedFloorHasNoneAndABoxOnItHasItsOutline) {
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_plane(200, 200, 8), scene::make_cube(1)};
  sc.nodes.push_back({"floor", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0, 1.5f, 4};
  sc.camera.target = {0, 1.2f, 0};  // the floor fills the lower part of the view, tilted
  sc.lights.push_back(scene::DirectionalLight{});
  RasterSettings rs;
  rs.npr.image_edges = true;
  auto fb = make_framebuffer(160, 120);
  auto floor = render(sc, rs, *fb);
  ASSERT_TRUE(floor);
  // The floor reaches the horizon, where it meets the background: only that row is an edge.
  EXPECT_LE(floor->npr_image_edge_pixels, 2u * 160u);
  EXPECT_TRUE(fb->aov.normal_view[0].empty());  // the planes added for the pass are gone
  sc.nodes.push_back({"box", translate({0, 0.5f, 0}) * rotate_euler_xyz({0, 30, 0}), 1, 0, {}});
  sc.roots.push_back(1);
  auto with_box = render(sc, rs, *fb);
  ASSERT_TRUE(with_box);
  EXPECT_GT(with_box->npr_image_edge_pixels, floor->npr_image_edge_pixels + 100);
}

TEST(Hatching, TonesNestDarkenAndKeepTheirToneAtEveryMipLevel) {
  const TonalArtMap tam = make_tonal_art_map();
  for (int t = 0; t < kTamTones; ++t)
    for (int level = 0; level < kTamLevels; ++level) {
      const float c = ink_coverage(tam, t, level);
      // Each level reaches the tone's coverage and overshoots by at most one stroke there.
      const int size = kTamSize >> level;
      const float one_stroke = std::ceil(0.7f * float(size)) / float(size * size);
      EXPECT_GE(c, kTamCoverage[size_t(t)]) << t << "/" << level;
      EXPECT_LE(c, kTamCoverage[size_t(t)] + one_stroke + 1e-6f) << t << "/" << level;
      if (t == 0) continue;
      const std::vector<float>& lighter = tam.texels[size_t(t - 1)][size_t(level)];
      const std::vector<float>& darker = tam.texels[size_t(t)][size_t(level)];
      for (size_t i = 0; i < darker.size(); ++i)
        if (lighter[i] == 0) {
          ASSERT_EQ(darker[i], 0) << t << "/" << level << " texel " << i;
        }
    }
  // White stays paper, black is the darkest map's coverage, tones between in order.
  double previous = 2;
  for (float tone : {1.0f, 0.8f, 0.6f, 0.4f, 0.2f, 0.0f}) {
    double mean = 0;
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) mean += hatch(tam, tone, x, y, 1);
    mean /= 128.0 * 128.0;
    EXPECT_LT(mean, previous);
    previous = mean;
  }
  EXPECT_EQ(hatch(tam, 1, 5, 7, 1), 1.0f);
}

}  // namespace
}  // namespace candela::raster::npr
