// Texture sampling (shading/texture.h): wrap modes at the boundaries, bilinear midpoints, the
// mip level for a known derivative, the box filter down to 1x1, the uv transform, and magenta
// for a texture with no levels.
#include <gtest/gtest.h>

#include <cmath>

#include "shading/texture.h"

namespace candela::shading {
namespace {

// A w x h texture whose red channel is the texel's column index and green its row index.
scene::Texture index_texture(int w, int h) {
  scene::Texture t;
  scene::MipLevel l{w, h, {}};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) l.texels.push_back({float(i), float(j), 0, 1});
  t.levels.push_back(l);
  return t;
}

scene::TextureRef ref(scene::Filter f, scene::Wrap s = scene::Wrap::Repeat,
                      scene::Wrap t = scene::Wrap::Repeat) {
  scene::TextureRef r;
  r.texture = 0;
  r.filter = f;
  r.wrap_s = s;
  r.wrap_t = t;
  return r;
}

TEST(Texture, NoLevelsIsMagenta) {
  const scene::Texel c = sample(scene::Texture{}, ref(scene::Filter::Trilinear), {0.5f, 0.5f}, 0);
  EXPECT_EQ(c.r, 1);
  EXPECT_EQ(c.g, 0);
  EXPECT_EQ(c.b, 1);
}

TEST(Texture, NearestPicksTheTexelContainingUv) {
  const scene::Texture t = index_texture(4, 2);
  // Lower-left corner is texel (0, 0); rows bottom to top.
  EXPECT_EQ(sample(t, ref(scene::Filter::Nearest), {0.01f, 0.01f}, 0).r, 0);
  EXPECT_EQ(sample(t, ref(scene::Filter::Nearest), {0.99f, 0.99f}, 0).r, 3);
  EXPECT_EQ(sample(t, ref(scene::Filter::Nearest), {0.99f, 0.99f}, 0).g, 1);
  EXPECT_EQ(sample(t, ref(scene::Filter::Nearest), {0.3f, 0.2f}, 0).r, 1);
}

TEST(Texture, WrapModesAtTheBoundaries) {
  const scene::Texture t = index_texture(4, 4);
  const auto at = [&](scene::Wrap w, float u) {
    return sample(t, ref(scene::Filter::Nearest, w, w), {u, 0.1f}, 0).r;
  };
  // Just past u = 1 and just before u = 0.
  EXPECT_EQ(at(scene::Wrap::Repeat, 1.01f), 0);
  EXPECT_EQ(at(scene::Wrap::Repeat, -0.01f), 3);
  EXPECT_EQ(at(scene::Wrap::Clamp, 1.01f), 3);
  EXPECT_EQ(at(scene::Wrap::Clamp, -0.01f), 0);
  EXPECT_EQ(at(scene::Wrap::Clamp, 100.0f), 3);
  EXPECT_EQ(at(scene::Wrap::MirroredRepeat, 1.01f), 3);
  EXPECT_EQ(at(scene::Wrap::MirroredRepeat, -0.01f), 0);
  EXPECT_EQ(at(scene::Wrap::MirroredRepeat, 1.3f), 2);
  EXPECT_EQ(at(scene::Wrap::MirroredRepeat, 2.1f), 0);
  // Bilinear at the edge: repeat blends with the opposite side, clamp does not.
  const auto bl = [&](scene::Wrap w) {
    return sample(t, ref(scene::Filter::Bilinear, w, w), {0.0f, 0.125f}, 0).r;
  };
  EXPECT_NEAR(bl(scene::Wrap::Repeat), 1.5f, 1e-6f);  // half of texel 3, half of texel 0
  EXPECT_NEAR(bl(scene::Wrap::Clamp), 0.0f, 1e-6f);
  EXPECT_NEAR(bl(scene::Wrap::MirroredRepeat), 0.0f, 1e-6f);
  // Non-finite and huge coordinates do not crash.
  EXPECT_TRUE(std::isfinite(sample(t, ref(scene::Filter::Bilinear), {NAN, INFINITY}, 0).r));
  EXPECT_TRUE(std::isfinite(sample(t, ref(scene::Filter::Bilinear), {1e30f, -1e30f}, 0).r));
}

TEST(Texture, BilinearMidpoints) {
  const scene::Texture t = index_texture(4, 4);
  const scene::TextureRef r = ref(scene::Filter::Bilinear);
  // Texel centres give exact values; halfway between two centres gives the mean.
  EXPECT_NEAR(sample(t, r, {1.5f / 4, 2.5f / 4}, 0).r, 1.0f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {1.5f / 4, 2.5f / 4}, 0).g, 2.0f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {2.0f / 4, 2.5f / 4}, 0).r, 1.5f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {2.0f / 4, 2.0f / 4}, 0).g, 1.5f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {1.75f / 4, 1.0f / 4}, 0).r, 1.25f, 1e-6f);
}

TEST(Texture, LodFromDerivatives) {
  scene::Texture t = index_texture(256, 128);
  // One texel per pixel: level 0; 4 texels per pixel along x: level 2.
  EXPECT_NEAR(texture_lod(t, {1.0f / 256, 0}, {0, 1.0f / 128}), 0.0f, 1e-5f);
  EXPECT_NEAR(texture_lod(t, {4.0f / 256, 0}, {0, 1.0f / 128}), 2.0f, 1e-5f);
  EXPECT_NEAR(texture_lod(t, {0, 0}, {0, 8.0f / 128}), 3.0f, 1e-5f);
  EXPECT_EQ(texture_lod(t, {0, 0}, {0, 0}), 0.0f);
  EXPECT_EQ(texture_lod(scene::Texture{}, {1, 0}, {0, 1}), 0.0f);
}

TEST(Texture, TrilinearSelectsTheLevel) {
  // Each level a constant: level k has value k.
  scene::Texture t = index_texture(8, 8);
  scene::build_mipmaps(t);
  ASSERT_EQ(t.levels.size(), 4u);
  for (size_t k = 0; k < t.levels.size(); ++k)
    for (scene::Texel& c : t.levels[k].texels) c = {float(k), 0, 0, 1};
  const scene::TextureRef r = ref(scene::Filter::Trilinear);
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, 0).r, 0.0f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, 2).r, 2.0f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, 1.25f).r, 1.25f, 1e-6f);
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, 10).r, 3.0f, 1e-6f);  // clamped to the 1x1 level
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, -3).r, 0.0f, 1e-6f);  // magnification
  // Lod from a derivative of 4 texels per pixel selects level 2.
  const float lod = texture_lod(t, {4.0f / 8, 0}, {0, 4.0f / 8});
  EXPECT_NEAR(sample(t, r, {0.3f, 0.3f}, lod).r, 2.0f, 1e-5f);
}

TEST(Texture, BoxFilterOfACheckerIsGrey) {
  scene::Texture t;
  scene::MipLevel l{4, 4, {}};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const float v = (i + j) % 2 ? 1.0f : 0.0f;
      l.texels.push_back({v, v, v, 1});
    }
  t.levels.push_back(l);
  scene::build_mipmaps(t);
  ASSERT_EQ(t.levels.size(), 3u);
  EXPECT_EQ(t.levels[1].width, 2);
  EXPECT_EQ(t.levels[2].width, 1);
  EXPECT_EQ(t.levels[2].height, 1);
  EXPECT_NEAR(t.levels[2].texels[0].r, 0.5f, 1e-6f);
  EXPECT_NEAR(t.levels[1].texels[3].g, 0.5f, 1e-6f);
  EXPECT_NEAR(t.levels[2].texels[0].a, 1.0f, 1e-6f);
}

TEST(Texture, OddSizesAverageTheLastRowAndColumnIn) {
  scene::Texture t = index_texture(3, 1);  // r = 0, 1, 2
  scene::build_mipmaps(t);
  ASSERT_EQ(t.levels.size(), 2u);
  EXPECT_EQ(t.levels[1].width, 1);
  EXPECT_NEAR(t.levels[1].texels[0].r, 1.0f, 1e-6f);  // (0 + 1 + 2) / 3
  scene::Texture u = index_texture(5, 3);
  scene::build_mipmaps(u);
  ASSERT_EQ(u.levels.size(), 3u);  // 5x3 -> 2x1 -> 1x1
  EXPECT_EQ(u.levels[1].width, 2);
  EXPECT_EQ(u.levels[1].height, 1);
  EXPECT_NEAR(u.levels[1].texels[1].r, 3.0f, 1e-6f);  // columns 2, 3, 4
  EXPECT_NEAR(u.levels[1].texels[1].g, 1.0f, 1e-6f);  // rows 0, 1, 2
}

TEST(Texture, UvTransform) {
  scene::UvTransform t;
  Vec2 p = apply_uv_transform(t, {0.25f, 0.75f});
  EXPECT_NEAR(p.x, 0.25f, 1e-6f);
  EXPECT_NEAR(p.y, 0.75f, 1e-6f);
  t.offset = {0.5f, -0.25f};
  t.scale = {2, 4};
  p = apply_uv_transform(t, {0.25f, 0.5f});
  EXPECT_NEAR(p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.y, 1.75f, 1e-6f);
  // Rotation by 90 degrees (counter-clockwise): (1, 0) -> (0, 1), applied after the scale.
  t = {};
  t.rotation = kPi / 2;
  t.scale = {2, 1};
  p = apply_uv_transform(t, {1, 0});
  EXPECT_NEAR(p.x, 0.0f, 1e-6f);
  EXPECT_NEAR(p.y, 2.0f, 1e-6f);
}

}  // namespace
}  // namespace candela::shading
