// Compact texture storage (scene/texture.h, core/half.h): 8-bit textures keep their bytes and
// decode at lookup, 16-bit and float ones are half floats. Checked: half conversions against
// IEEE 754 binary16 (every half survives the round trip; ties go to even; overflow, subnormals);
// level-0 lookups of Srgb8 and Unorm8 textures equal, bit for bit, those of the float texture
// their decoded texels make (nearest and bilinear: decoding comes before filtering), trilinear
// lookups stay within the rounding of the stored mip levels (half an 8-bit code), Half storage
// within half's precision; the storage takes 4 and 8 bytes a texel (16 for Float); a level whose
// storage does not match its size is never sampled (magenta).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/half.h"
#include "core/srgb.h"
#include "shading/texture.h"

using namespace candela;

TEST(Half, EveryHalfSurvivesTheRoundTrip) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float f = float_from_half(uint16_t(h));
    if (std::isnan(f)) {
      EXPECT_TRUE(std::isnan(float_from_half(half_from_float(f))));
      continue;
    }
    ASSERT_EQ(half_from_float(f), h) << f;
  }
}

TEST(Half, RoundsToNearestEvenAndOverflowsToInfinity) {
  EXPECT_EQ(half_from_float(1.0f), 0x3c00);
  EXPECT_EQ(float_from_half(0x3c00), 1.0f);
  EXPECT_EQ(half_from_float(-2.0f), 0xc000);
  EXPECT_EQ(half_from_float(65504.0f), 0x7bff);  // the largest half
  EXPECT_EQ(half_from_float(65519.0f), 0x7bff);  // below the midpoint to infinity
  EXPECT_EQ(half_from_float(65520.0f), 0x7c00);  // the midpoint: ties to even (inf)
  EXPECT_EQ(half_from_float(1e10f), 0x7c00);
  EXPECT_EQ(half_from_float(-INFINITY), 0xfc00);
  EXPECT_EQ(half_from_float(1 + 0x1p-11f), 0x3c00);             // tie between 1 and 1 + 2^-10: even
  EXPECT_EQ(half_from_float(1 + 3 * 0x1p-11f), 0x3c02);         // tie between ...01 and ...02: even
  EXPECT_EQ(half_from_float(1 + 0x1p-11f + 0x1p-20f), 0x3c01);  // just above the tie
  EXPECT_EQ(half_from_float(0x1p-24f), 0x0001);                 // the smallest subnormal
  EXPECT_EQ(half_from_float(0x1p-25f), 0x0000);                 // half of it: ties to even (0)
  EXPECT_EQ(half_from_float(3 * 0x1p-25f), 0x0002);             // 1.5 x 2^-24: even
  EXPECT_EQ(half_from_float(0x1p-14f - 0x1p-26f), 0x0400);      // rounds up into the normals
  EXPECT_EQ(float_from_half(0x0001), 0x1p-24f);
  EXPECT_EQ(float_from_half(0x03ff), 1023 * 0x1p-24f);
  EXPECT_TRUE(std::isnan(float_from_half(half_from_float(NAN))));
}

namespace {

// A w x h texture of random 8-bit texels (seeded) in `format`, and the float texture of the
// same texels decoded as texel_at decodes them.
struct Pair {
  scene::Texture packed, floats;
};

Pair random_pair(int w, int h, scene::TexelFormat format, uint32_t seed) {
  std::mt19937 rng(seed);
  scene::MipLevel l;
  l.width = w, l.height = h, l.format = format;
  l.bytes.resize(size_t(4) * w * h);
  for (uint8_t& b : l.bytes) b = uint8_t(rng() & 0xff);
  scene::MipLevel f{w, h, {}};
  for (size_t i = 0; i < size_t(w) * h; ++i) f.texels.push_back(scene::texel_at(l, i));
  Pair p;
  p.packed.levels.push_back(std::move(l));
  p.floats.levels.push_back(std::move(f));
  scene::build_mipmaps(p.packed);
  scene::build_mipmaps(p.floats);
  return p;
}

bool same_bits(const scene::Texel& a, const scene::Texel& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

}  // namespace

TEST(TextureStorage, EightBitDecodesBeforeFilteringExactlyAsFloatTexels) {
  for (const scene::TexelFormat format : {scene::TexelFormat::Srgb8, scene::TexelFormat::Unorm8}) {
    const Pair p = random_pair(37, 23, format, 7);
    // The decoding is the loader's: the sRGB transfer function of k / 255, alpha linear.
    const scene::Texel t0 = scene::texel_at(p.packed.levels[0], 5);
    const uint8_t* b = &p.packed.levels[0].bytes[20];
    EXPECT_EQ(t0.r, format == scene::TexelFormat::Srgb8 ? linear_from_srgb(b[0] / 255.0f)
                                                        : b[0] / 255.0f);
    EXPECT_EQ(t0.a, b[3] * (1.0f / 255.0f));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.5f, 2.5f), lod(0, 6);
    for (const scene::Filter filter : {scene::Filter::Nearest, scene::Filter::Bilinear}) {
      scene::TextureRef ref;
      ref.filter = filter;
      for (int k = 0; k < 2000; ++k) {
        const Vec2 uv{u(rng), u(rng)};
        ASSERT_TRUE(same_bits(shading::sample(p.packed, ref, uv, 0),
                              shading::sample(p.floats, ref, uv, 0)));
      }
    }
    // Mip levels are stored rounded to the nearest code: within half a code (sRGB, rounded in
    // the encoded domain: half a code is at most 0.5 / 255 x d(linear)/d(encoded) = 0.0045 in
    // linear, at code 255).
    scene::TextureRef ref;
    float worst = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 uv{u(rng), u(rng)};
      const float l = lod(rng);
      const scene::Texel a = shading::sample(p.packed, ref, uv, l),
                         c = shading::sample(p.floats, ref, uv, l);
      worst = std::fmax(worst, std::fmax(std::fabs(a.r - c.r), std::fabs(a.a - c.a)));
    }
    EXPECT_LE(worst, format == scene::TexelFormat::Srgb8 ? 0.0046f : 0.5f / 255 + 1e-6f);
    EXPECT_GT(worst, 0.0f);  // the levels are quantised: the bound is not vacuous
  }
}

TEST(TextureStorage, HalfStorageKeepsHalfPrecision) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> v(0, 40);
  std::vector<scene::Texel> linear(16 * 8);
  for (scene::Texel& t : linear) t = {v(rng), v(rng), v(rng), 1};
  linear[3].r = 1e6f;  // beyond half's range: clamped to 65504
  scene::Texture t;
  t.levels.push_back(scene::make_level(16, 8, scene::TexelFormat::Half, linear));
  scene::build_mipmaps(t);
  ASSERT_TRUE(scene::level_ok(t.levels[0]));
  EXPECT_EQ(scene::texel_at(t.levels[0], 3).r, 65504.0f);
  for (size_t i = 0; i < linear.size(); ++i) {
    if (i == 3) continue;
    const scene::Texel got = scene::texel_at(t.levels[0], i);
    EXPECT_LE(std::fabs(got.g - linear[i].g), linear[i].g * 0x1p-11f + 1e-7f) << i;
    EXPECT_EQ(got.a, 1.0f);
  }
  EXPECT_EQ(t.levels.size(), 5u);  // 16x8 .. 1x1
}

TEST(TextureStorage, BytesPerTexelAreFourEightAndSixteen) {
  const std::vector<scene::Texel> texels(64 * 64, scene::Texel{0.5f, 0.25f, 0.125f, 1});
  const size_t chain = 64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1;
  const std::pair<scene::TexelFormat, size_t> formats[] = {{scene::TexelFormat::Srgb8, 4},
                                                           {scene::TexelFormat::Unorm8, 4},
                                                           {scene::TexelFormat::Half, 8},
                                                           {scene::TexelFormat::Float, 16}};
  for (const auto& [format, bytes] : formats) {
    scene::Texture t;
    t.levels.push_back(scene::make_level(64, 64, format, texels));
    scene::build_mipmaps(t);
    EXPECT_EQ(scene::texture_bytes(t), bytes * chain);
    for (const scene::MipLevel& l : t.levels) EXPECT_EQ(l.format, format);
  }
}

TEST(TextureStorage, ALevelWhoseStorageDoesNotMatchItsSizeIsNeverSampled) {
  scene::Texture t;
  t.levels.push_back(scene::make_level(4, 4, scene::TexelFormat::Srgb8,
                                       std::vector<scene::Texel>(15)));  // one texel short
  EXPECT_FALSE(scene::level_ok(t.levels[0]));
  scene::build_mipmaps(t);
  EXPECT_EQ(t.levels.size(), 1u);
  const scene::Texel m = shading::sample(t, scene::TextureRef{}, {0.5f, 0.5f}, 0);
  EXPECT_EQ(m.r, 1.0f);
  EXPECT_EQ(m.g, 0.0f);
  EXPECT_EQ(m.b, 1.0f);
}
