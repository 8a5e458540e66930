// SVG compositing (draw2d/canvas.h): translucent paint composited as the SVG specification says
// (SVG 1.1 section 14.2, color-interpolation: sRGB by default; Compositing and Blending Level 1
// section 5.1, simple alpha compositing co = cs as + cb ab (1 - as), ao = as + ab (1 - as), the
// output colour co / ao) on the sRGB code values, checked against that formula evaluated here
// in double: each 8-bit channel is one of the two integers nearest 255 x the formula's value
// (rounding a half either way). 50% #008000 over white: (127.5, 191.5, 127.5). The linear-light
// option composites the decoded values and encodes the result: the same pixel is
// (188, 205, 188).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "core/srgb.h"
#include "draw2d/render_drawing.h"
#include "io/svg.h"

namespace candela::io {
namespace {

struct Paint {
  double r, g, b, a;  // straight colour values in [0, 1] and alpha
};

// Source-over of s onto b (straight colours), the formula of Compositing and Blending 5.1.
Paint over(Paint s, Paint b) {
  const double ao = s.a + b.a * (1 - s.a);
  const auto channel = [&](double cs, double cb) {
    return ao > 0 ? (cs * s.a + cb * b.a * (1 - s.a)) / ao : 0.0;
  };
  return {channel(s.r, b.r), channel(s.g, b.g), channel(s.b, b.b), ao};
}

Paint code(int r, int g, int b, double a) {
  return {r / 255.0, g / 255.0, b / 255.0, a};
}

double linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
double encoded(double v) {
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}
Paint decoded(Paint p) {
  return {linear(p.r), linear(p.g), linear(p.b), p.a};
}
Paint reencoded(Paint p) {
  return {encoded(p.r), encoded(p.g), encoded(p.b), p.a};
}

// The 8-bit pixel at the centre of a 40 x 30 drawing of `body`.
std::array<int, 4> centre_pixel(const std::string& body, draw2d::Blending blending) {
  const std::string svg =
      "<svg xmlns='http://www.w3.org/2000/svg' width='40' height='30' viewBox='0 0 40 30'>" + body +
      "</svg>";
  auto d = parse_svg(svg, "test.svg");
  EXPECT_TRUE(d.ok()) << d.error().to_string();
  if (!d) return {};
  draw2d::DrawingRenderOptions o;
  o.blending = blending;
  auto canvas = draw2d::render_drawing(*d, 40, 30, o);
  EXPECT_TRUE(canvas.ok());
  if (!canvas) return {};
  const Image8 image = draw2d::to_image8(*canvas);
  const uint8_t* p = &image.pixels[(size_t(15) * 40 + 20) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void expect_pixel(const std::array<int, 4>& got, Paint want) {
  const double w[4] = {want.r, want.g, want.b, want.a};
  for (int c = 0; c < 4; ++c)
    EXPECT_LE(std::fabs(got[size_t(c)] - 255 * w[c]), 0.5 + 1e-3)
        << "channel " << c << ": " << got[size_t(c)] << " against " << 255 * w[c];
}

const std::string kWhite = "<rect width='40' height='30' fill='white'/>";

}  // namespace

TEST(SvgCompositing, HalfGreenOverWhiteIsTheSpecsFormulaOnSrgbValues) {
  const std::array<int, 4> got =
      centre_pixel(kWhite + "<rect width='40' height='30' fill='green' fill-opacity='0.5'/>",
                   draw2d::Blending::Srgb);
  const Paint want = over(code(0, 128, 0, 0.5), code(255, 255, 255, 1));
  EXPECT_DOUBLE_EQ(255 * want.r, 127.5);
  EXPECT_DOUBLE_EQ(255 * want.g, 191.5);
  expect_pixel(got, want);
}

TEST(SvgCompositing, StacksOfTranslucentPaintOnTransparentFollowTheFormula) {
  // Red at 0.3 over blue at 0.6 over nothing, then orange of fill-opacity 0.8 in a group of
  // opacity 0.5 (0.4 in all: group opacity multiplies into its children, docs/svg.md).
  const std::string body =
      "<rect width='40' height='30' fill='#0000ff' opacity='0.6'/>"
      "<rect width='40' height='30' fill='rgb(255,0,0)' fill-opacity='0.3'/>"
      "<g opacity='0.5'><rect width='40' height='30' fill='#ff8020' fill-opacity='0.8'/></g>";
  Paint want = code(0, 0, 255, 0.6);
  want = over(code(255, 0, 0, 0.3), want);
  want = over(code(255, 128, 32, 0.4), want);
  expect_pixel(centre_pixel(body, draw2d::Blending::Srgb), want);
}

TEST(SvgCompositing, LinearLightStaysAnOption) {
  const std::string body = kWhite +
                           "<rect width='40' height='30' fill='green' fill-opacity='0.5'/>" +
                           "<rect width='40' height='30' fill='#3366cc' fill-opacity='0.25'/>";
  Paint want = decoded(code(255, 255, 255, 1));
  want = over(decoded(code(0, 128, 0, 0.5)), want);
  const std::array<int, 4> half_green =
      centre_pixel(kWhite + "<rect width='40' height='30' fill='green' fill-opacity='0.5'/>",
                   draw2d::Blending::Linear);
  expect_pixel(half_green, reencoded(want));
  EXPECT_EQ(half_green[0], 188);
  EXPECT_EQ(half_green[1], 205);
  want = over(decoded(code(0x33, 0x66, 0xcc, 0.25)), want);
  expect_pixel(centre_pixel(body, draw2d::Blending::Linear), reencoded(want));
}

TEST(SvgCompositing, AHalfCoveredEdgeIsHalfwayInSrgb) {
  // A white square whose left edge lies at x = 20.5 on black: pixel 20 is half covered.
  const std::string body =
      "<rect width='40' height='30' fill='black'/><rect x='20.5' width='19.5' height='30' "
      "fill='white'/>";
  expect_pixel(centre_pixel(body, draw2d::Blending::Srgb), {0.5, 0.5, 0.5, 1});
  expect_pixel(centre_pixel(body, draw2d::Blending::Linear),
               {encoded(0.5), encoded(0.5), encoded(0.5), 1});
}

}  // namespace candela::io
