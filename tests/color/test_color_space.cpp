// Colour spaces against published values (IEC 61966-2-1 sRGB primaries and D65 white; the
// standard HSV/HSL examples), tone curves and 8-bit dithering (mean preserved on a gradient).
#include <gtest/gtest.h>

#include <cmath>

#include "color/color_space.h"
#include "color/dither.h"
#include "color/tone_map.h"

using namespace candela;
using namespace candela::color;

TEST(ColorSpace, SrgbPrimariesToXyz) {
  const Vec3 r = xyz_from_linear_srgb({1, 0, 0}), w = xyz_from_linear_srgb({1, 1, 1});
  EXPECT_NEAR(r.x, 0.4124f, 1e-4f);
  EXPECT_NEAR(r.y, 0.2126f, 1e-4f);
  EXPECT_NEAR(r.z, 0.0193f, 1e-4f);
  EXPECT_NEAR(w.x, 0.9505f, 1e-3f);  // D65 white, Y = 1
  EXPECT_NEAR(w.y, 1.0f, 1e-4f);
  EXPECT_NEAR(w.z, 1.0890f, 1e-3f);
  const Vec3 xy = xyy_from_xyz(w);
  EXPECT_NEAR(xy.x, 0.3127f, 2e-4f);
  EXPECT_NEAR(xy.y, 0.3290f, 2e-4f);
  const Vec3 xr = xyy_from_xyz(r), xg = xyy_from_xyz(xyz_from_linear_srgb({0, 1, 0})),
             xb = xyy_from_xyz(xyz_from_linear_srgb({0, 0, 1}));
  EXPECT_NEAR(xr.x, 0.64f, 1e-3f);
  EXPECT_NEAR(xr.y, 0.33f, 1e-3f);  // Rec. 709 primaries
  EXPECT_NEAR(xg.x, 0.30f, 1e-3f);
  EXPECT_NEAR(xg.y, 0.60f, 1e-3f);
  EXPECT_NEAR(xb.x, 0.15f, 1e-3f);
  EXPECT_NEAR(xb.y, 0.06f, 1e-3f);
}

TEST(ColorSpace, XyzRoundTrips) {
  for (Color c : {Color{0.2f, 0.5f, 0.9f}, Color{1, 0, 0}, Color{0.01f, 0.7f, 0.3f}}) {
    const Color back = linear_srgb_from_xyz(xyz_from_xyy(xyy_from_xyz(xyz_from_linear_srgb(c))));
    EXPECT_NEAR(back.x, c.x, 1e-3f);
    EXPECT_NEAR(back.y, c.y, 1e-3f);
    EXPECT_NEAR(back.z, c.z, 1e-3f);
  }
}

TEST(ColorSpace, HsvHslPublishedValues) {
  const Hsv a = hsv_from_rgb({1, 0.5f, 0});  // orange
  EXPECT_NEAR(a.h, 30, 1e-4f);
  EXPECT_NEAR(a.s, 1, 1e-6f);
  EXPECT_NEAR(a.v, 1, 1e-6f);
  const Hsl b = hsl_from_rgb({0.5f, 1, 0.5f});
  EXPECT_NEAR(b.h, 120, 1e-4f);
  EXPECT_NEAR(b.s, 1, 1e-6f);
  EXPECT_NEAR(b.l, 0.75f, 1e-6f);
  const Hsv c = hsv_from_rgb({0.5f, 1, 0.5f});
  EXPECT_NEAR(c.h, 120, 1e-4f);
  EXPECT_NEAR(c.s, 0.5f, 1e-6f);
  EXPECT_NEAR(c.v, 1, 1e-6f);
  const Hsl d = hsl_from_rgb({0, 0, 1});
  EXPECT_NEAR(d.h, 240, 1e-4f);
  EXPECT_NEAR(d.s, 1, 1e-6f);
  EXPECT_NEAR(d.l, 0.5f, 1e-6f);
  for (Color x : {Color{0.2f, 0.4f, 0.9f}, Color{0.9f, 0.1f, 0.3f}, Color{0.3f, 0.3f, 0.3f}}) {
    const Color p = rgb_from_hsv(hsv_from_rgb(x)), q = rgb_from_hsl(hsl_from_rgb(x));
    EXPECT_NEAR(p.x, x.x, 1e-5f);
    EXPECT_NEAR(p.y, x.y, 1e-5f);
    EXPECT_NEAR(p.z, x.z, 1e-5f);
    EXPECT_NEAR(q.x, x.x, 1e-5f);
    EXPECT_NEAR(q.y, x.y, 1e-5f);
    EXPECT_NEAR(q.z, x.z, 1e-5f);
  }
}

TEST(ToneMap, CurvesAndExposure) {
  EXPECT_NEAR(tone_map({0.25f, 0.25f, 0.25f}, ToneCurve::Clamp, 1).x, 0.5f, 1e-6f);
  EXPECT_NEAR(tone_map({1, 1, 1}, ToneCurve::Reinhard, 0).x, 0.5f, 1e-6f);  // L / (1 + L)
  EXPECT_LT(tone_map({100, 100, 100}, ToneCurve::Reinhard, 0).x, 1.0f);
  EXPECT_NEAR(tone_map({1000, 1000, 1000}, ToneCurve::Filmic, 0).x, 1.0f, 1e-3f);
  EXPECT_EQ(tone_map({0, 0, 0}, ToneCurve::Filmic, 0).x, 0.0f);
  float prev = 0;
  for (float v = 0.01f; v < 20; v *= 1.5f) {  // monotonic
    const float t = tone_map({v, v, v}, ToneCurve::Filmic, 0).x;
    EXPECT_GE(t, prev);
    prev = t;
  }
}

TEST(Dither, PreservesTheMean) {
  const int w = 64, h = 64;
  std::vector<float> v(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      v[y * w + x] = 0.3f + 0.002f * static_cast<float>(x) / w;  // < 1 code of range
  double want = 0;
  for (float f : v) want += f * 255;
  want /= v.size();
  for (Dither d : {Dither::Ordered, Dither::FloydSteinberg}) {
    const std::vector<uint8_t> q = quantize8(v, w, h, 1, d);
    double mean = 0;
    for (uint8_t c : q) mean += c;
    mean /= q.size();
    EXPECT_NEAR(mean, want, 0.02) << int(d);
  }
  const std::vector<uint8_t> r = quantize8(v, w, h, 1, Dither::Round);  // all one code: biased
  EXPECT_EQ(r.front(), r.back());
}
