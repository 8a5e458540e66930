// Texturing and transparency in the rasterizer: texels land on the pixels they should
// (perspective-correct uv, nearest filtering), alpha blending is "over" in back-to-front order,
// and MASK materials discard below the cutoff without writing depth.
#include <gtest/gtest.h>

#include "raster/pipeline.h"

namespace candela::raster {
namespace {

// A 2x2 texture: red, green (bottom row), blue, white (top row).
scene::Texture four_texels() {
  scene::Texture t;
  t.name = "four";
  t.levels.push_back({2, 2, {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}});
  return t;
}

scene::Mesh quad(float z, float half = 1) {
  scene::Mesh q;
  q.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};
  return q;
}

scene::Scene ortho_scene() {
  scene::Scene sc;
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = 2;
  sc.camera.eye = {0, 0, 5};
  sc.image.background = {0, 0, 0};
  return sc;
}

Framebuffer draw(const scene::Scene& sc, int w = 64, int h = 64) {
  auto fb = make_framebuffer(w, h);
  EXPECT_TRUE(fb);
  auto st = render(sc, RasterSettings{}, *fb);
  EXPECT_TRUE(st) << (st ? "" : st.error().to_string());
  return std::move(fb).value();
}

TEST(RasterTexture, NearestTexelsCoverTheirQuadrants) {
  scene::Scene sc = ortho_scene();
  sc.textures.push_back(four_texels());
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color = {1, 1, 1};
  m.color_texture.texture = 0;
  m.color_texture.filter = scene::Filter::Nearest;
  sc.materials = {m};
  sc.meshes = {quad(0)};
  sc.nodes.push_back({"q", {}, 0, 0, {}});
  sc.roots = {0};
  const Framebuffer fb = draw(sc);
  EXPECT_EQ(fb.color(10, 10), (Color{1, 0, 0}));  // lower left
  EXPECT_EQ(fb.color(50, 10), (Color{0, 1, 0}));  // lower right
  EXPECT_EQ(fb.color(10, 50), (Color{0, 0, 1}));  // upper left
  EXPECT_EQ(fb.color(50, 50), (Color{1, 1, 1}));  // upper right
}

TEST(RasterTexture, PerspectiveCorrectUvOnAReceedingQuad) {
  // A quad tilted away from a perspective camera: with nearest filtering the boundary between
  // texel rows sits where the quad's midpoint (in 3D) projects, not at the screen midpoint.
  scene::Scene sc;
  sc.textures.push_back(four_texels());
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color_texture.texture = 0;
  m.color_texture.filter = scene::Filter::Nearest;
  m.two_sided = true;
  sc.materials = {m};
  scene::Mesh q;
  q.positions = {{-1, -1, 1}, {1, -1, 1}, {1, 1, -3}, {-1, 1, -3}};  // far edge at the top
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};
  sc.meshes = {q};
  sc.nodes.push_back({"q", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0, 0, 4};
  sc.camera.fov_y_deg = 60;
  m.color = {1, 1, 1};
  sc.materials = {m};
  const int h = 200;
  const Framebuffer fb = draw(sc, 200, h);
  // The quad's point at parameter v is (y, z) = (2v - 1, 1 - 4v), at view depth 3 + 4v. Its
  // middle (v = 0.5, the texel-row boundary) projects to ndc 0, the centre row; in screen space
  // the quad's middle lies lower, since the near half looks bigger. Column 90 has u < 0.5.
  const float t = 1.0f / std::tan(radians(30));
  const auto row_of = [&](float y, float z) { return (y * t / (4 - z) + 1) * 0.5f * h; };
  const int boundary = h / 2;
  const int screen_mid = static_cast<int>((row_of(-1, 1) + row_of(1, -3)) / 2);
  ASSERT_LT(screen_mid + 4, boundary);
  // Perspective-correct interpolation of the constant colour 1 is within float round-off of 1.
  const auto near = [](Color a, Color b) { return length(a - b) < 1e-5f; };
  EXPECT_TRUE(near(fb.color(90, boundary - 2), {1, 0, 0}));
  EXPECT_TRUE(near(fb.color(90, boundary + 1), {0, 0, 1}));
  // Between the two midpoints: still v < 0.5 (red); affine interpolation would give blue.
  EXPECT_TRUE(near(fb.color(90, (screen_mid + boundary) / 2 + 1), {1, 0, 0}));
}

TEST(RasterAlpha, BlendedQuadIsOverTheOpaqueOneWhateverTheSubmissionOrder) {
  scene::Scene sc = ortho_scene();
  scene::Material red, glass;
  red.shading = glass.shading = scene::ShadingMode::Unlit;
  red.color = {1, 0, 0};
  glass.color = {0, 0, 1};
  glass.opacity = 0.25f;
  glass.alpha_mode = scene::AlphaMode::Blend;
  sc.materials = {red, glass};
  sc.meshes = {quad(0)};
  // The glass (near) is submitted first; blending waits for the opaque pass.
  sc.nodes.push_back({"glass", translate({0, 0, 1}), 0, 1, {}});
  sc.nodes.push_back({"red", {}, 0, 0, {}});
  sc.roots = {0, 1};
  const Framebuffer fb = draw(sc);
  const Color c = fb.color(32, 32);
  EXPECT_FLOAT_EQ(c.x, 0.75f);
  EXPECT_FLOAT_EQ(c.y, 0.0f);
  EXPECT_FLOAT_EQ(c.z, 0.25f);
}

TEST(RasterAlpha, TwoBlendedLayersAreSortedBackToFront) {
  scene::Scene sc = ortho_scene();
  scene::Material a, b;
  a.shading = b.shading = scene::ShadingMode::Unlit;
  a.color = {1, 0, 0};
  b.color = {0, 1, 0};
  a.opacity = b.opacity = 0.5f;
  a.alpha_mode = b.alpha_mode = scene::AlphaMode::Blend;
  sc.materials = {a, b};
  sc.meshes = {quad(0)};
  sc.nodes.push_back({"near green", translate({0, 0, 1}), 0, 1, {}});
  sc.nodes.push_back({"far red", {}, 0, 0, {}});
  sc.roots = {0, 1};
  const Color c = draw(sc).color(32, 32);
  // Red over black, then green over that: (0.5, 0, 0) -> (0.25, 0.5, 0).
  EXPECT_FLOAT_EQ(c.x, 0.25f);
  EXPECT_FLOAT_EQ(c.y, 0.5f);
}

TEST(RasterAlpha, MaskDiscardsBelowTheCutoffAndKeepsTheDepthBuffer) {
  scene::Scene sc = ortho_scene();
  scene::Texture half;
  half.levels.push_back({2, 1, {{1, 1, 1, 0.2f}, {1, 1, 1, 0.9f}}});  // left see-through
  sc.textures = {half};
  scene::Material cut, back;
  cut.shading = back.shading = scene::ShadingMode::Unlit;
  cut.color = {0, 1, 0};
  cut.alpha_mode = scene::AlphaMode::Mask;
  cut.alpha_cutoff = 0.5f;
  cut.color_texture.texture = 0;
  cut.color_texture.filter = scene::Filter::Nearest;
  back.color = {1, 0, 0};
  sc.materials = {cut, back};
  sc.meshes = {quad(0)};
  sc.nodes.push_back({"cutout", translate({0, 0, 1}), 0, 0, {}});
  sc.nodes.push_back({"behind", {}, 0, 1, {}});
  sc.roots = {0, 1};
  auto fb = make_framebuffer(64, 64);
  auto st = render(sc, RasterSettings{}, *fb);
  ASSERT_TRUE(st);
  EXPECT_EQ(fb->color(10, 32), (Color{1, 0, 0}));  // discarded: the red quad shows through
  EXPECT_EQ(fb->color(50, 32), (Color{0, 1, 0}));
  EXPECT_EQ(st->fragments_discarded, 32u * 64u);
}

}  // namespace
}  // namespace candela::raster
