// Phong / Blinn-Phong against hand-computed values, light falloff, and sRGB encoding against
// the IEC 61966-2-1 formula.
#include <gtest/gtest.h>

#include <cmath>

#include "core/srgb.h"
#include "shading/phong.h"

namespace candela::shading {
namespace {

scene::Material matte() {
  scene::Material m;
  m.color = {0.5f, 0.25f, 1.0f};
  m.phong()->ka = 0.2f;
  m.phong()->kd = 0.8f;
  m.phong()->ks = 0;
  return m;
}

TEST(Phong, AmbientPlusLambertForADirectionalLight) {
  const std::vector<scene::Light> lights{scene::DirectionalLight{{0, -1, -1}, {1, 1, 1}, 2}};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Vec3 n{0, 0, 1};
  const Color c =
      phong(*matte().phong(), matte().color, {0, 0, 0}, n, {0, 0, 1}, prepared, {1, 1, 1});
  // N.L = cos 45; I = 0.2 * C + 2 * 0.8 * cos45 * C.
  const float k = 0.2f + 2 * 0.8f * std::sqrt(0.5f);
  EXPECT_NEAR(c.x, 0.5f * k, 1e-5f);
  EXPECT_NEAR(c.y, 0.25f * k, 1e-5f);
  EXPECT_NEAR(c.z, 1.0f * k, 1e-5f);
}

TEST(Phong, NoLightFromBehindTheSurface) {
  const std::vector<scene::Light> lights{scene::DirectionalLight{{0, 0, 1}, {1, 1, 1}, 1}};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Color c =
      phong(*matte().phong(), matte().color, {}, {0, 0, 1}, {0, 0, 1}, prepared, {0, 0, 0});
  EXPECT_EQ(c, (Color{0, 0, 0}));
}

TEST(Phong, SpecularPeaksInTheMirrorDirectionForPhongAndBlinn) {
  scene::Material m = matte();
  m.phong()->kd = 0;
  m.phong()->ka = 0;
  m.phong()->ks = 1;
  m.phong()->shininess = 10;
  // Light from (1,0,1)/sqrt2 toward the origin; viewer at the mirror direction (-1,0,1)/sqrt2.
  const std::vector<scene::Light> lights{scene::PointLight{{10, 0, 10}, {1, 1, 1}, 1, {}}};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Vec3 v = normalize(Vec3{-1, 0, 1});
  for (bool blinn : {false, true}) {
    m.phong()->blinn = blinn;
    const Color peak = phong(*m.phong(), m.color, {}, {0, 0, 1}, v, prepared, {});
    EXPECT_NEAR(peak.x, 1.0f, 1e-4f);
    const Color off =
        phong(*m.phong(), m.color, {}, {0, 0, 1}, normalize(Vec3{-1, 0.3f, 1}), prepared, {});
    EXPECT_LT(off.x, peak.x);
  }
}

TEST(Phong, PointLightAttenuatesByDistance) {
  scene::Material m = matte();
  m.phong()->ka = 0;
  m.phong()->kd = 1;
  const std::vector<scene::Light> lights{scene::PointLight{{0, 0, 2}, {1, 1, 1}, 1, {1, 0, 1}}};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Color c = phong(*m.phong(), {1, 1, 1}, {}, {0, 0, 1}, {0, 0, 1}, prepared, {});
  EXPECT_NEAR(c.x, 1.0f / (1 + 4), 1e-6f);  // 1 / (c + q d^2), N.L = 1
}

TEST(Phong, SpotLightIsDarkOutsideItsOuterCone) {
  scene::Material m = matte();
  m.phong()->ka = 0;
  scene::SpotLight s;
  s.position = {0, 0, 5};
  s.direction = {0, 0, -1};
  s.inner_angle_deg = 10;
  s.outer_angle_deg = 20;
  const std::vector<scene::Light> lights{s};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Color inside = phong(*m.phong(), {1, 1, 1}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, prepared, {});
  const Color outside = phong(*m.phong(), {1, 1, 1}, {3, 0, 0}, {0, 0, 1}, {0, 0, 1}, prepared, {});
  EXPECT_GT(inside.x, 0.5f);
  EXPECT_EQ(outside.x, 0.0f);
}

TEST(Color, Srgb8MatchesTheExactFormulaEverywhere) {
  for (int i = 0; i <= 100000; ++i) {
    const float v = static_cast<float>(i) / 100000.0f;
    const double encoded = 255.0 * srgb_from_linear(v);
    const int exact = static_cast<int>(std::lround(encoded));
    // Exact, except within float round-off of a midpoint between two codes.
    if (std::fabs(encoded - std::floor(encoded) - 0.5) < 1e-3) continue;
    ASSERT_EQ(srgb8_from_linear(v), exact) << v;
  }
  EXPECT_EQ(srgb8_from_linear(0), 0);
  EXPECT_EQ(srgb8_from_linear(1), 255);
  EXPECT_EQ(srgb8_from_linear(-1), 0);
  EXPECT_EQ(srgb8_from_linear(7), 255);
  EXPECT_EQ(srgb8_from_linear(NAN), 0);
  EXPECT_EQ(srgb8_from_linear(0.5f), 188);  // 255 * (1.055 * 0.5^(1/2.4) - 0.055) = 187.5
}

TEST(Color, SrgbRoundTrip) {
  for (float v : {0.0f, 0.001f, 0.0031308f, 0.04f, 0.2f, 0.5f, 0.9f, 1.0f})
    EXPECT_NEAR(linear_from_srgb(srgb_from_linear(v)), v, 1e-5f);
}

}  // namespace
}  // namespace candela::shading
