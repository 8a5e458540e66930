// Tests of the SVG subset (io/svg.h) and its rendering (draw2d/render_drawing.h): golden
// images of the drawings in tests/golden/svg, and bad input giving a clear error or a counted
// skip: malformed XML, unknown elements, garbage path data, 1e30 and NaN, a million-vertex
// polygon, zero-size viewBox, negative sizes, 10,000 nested groups.
// Golden metric: per channel of 8-bit sRGB RGBA, RMSE <= 1.0 and at most 0.5% of the pixels
// with any channel off by more than 8. The goldens were rendered by candela itself (reviewed by
// eye and against rsvg-convert, see docs/svg.md); they guard against regressions.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "draw2d/render_drawing.h"
#include "io/image_file.h"
#include "io/svg.h"

namespace candela::io {
namespace {

struct ImageDiff {
  double rmse = 0, fraction_off = 0;
};

ImageDiff compare(const Image8& a, const Image8& b) {
  ImageDiff d;
  size_t off = 0;
  double sum = 0;
  const size_t n = size_t(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    bool bad = false;
    for (int c = 0; c < 4; ++c) {
      const double e = double(a.pixels[4 * i + c]) - double(b.pixels[4 * i + c]);
      sum += e * e;
      bad = bad || std::fabs(e) > 8;
    }
    off += bad;
  }
  d.rmse = std::sqrt(sum / (4.0 * n));
  d.fraction_off = double(off) / n;
  return d;
}

class SvgGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(SvgGolden, MatchesTheGoldenImage) {
  const std::string base = std::string(CANDELA_GOLDEN) + "/svg/" + GetParam();
  SvgLoadStats stats;
  auto d = load_svg(base + ".svg", &stats);
  ASSERT_TRUE(d.ok()) << d.error().to_string();
  EXPECT_TRUE(stats.warnings.empty()) << stats.warnings.front();
  auto canvas = draw2d::render_drawing(*d, int(d->width), int(d->height));
  ASSERT_TRUE(canvas.ok());
  const Image8 got = draw2d::to_image8(*canvas);
  auto want = read_png(base + ".png");
  ASSERT_TRUE(want.ok()) << want.error().to_string();
  ASSERT_EQ(want->channels, 4);
  ASSERT_EQ(want->width, got.width);
  ASSERT_EQ(want->height, got.height);
  const ImageDiff diff = compare(got, *want);
  EXPECT_LE(diff.rmse, 1.0);
  EXPECT_LE(diff.fraction_off, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Drawings, SvgGolden,
                         ::testing::Values("shapes", "paths", "strokes", "fill_rules",
                                           "transforms"));

const char* kHead =
    "<svg xmlns='http://www.w3.org/2000/svg' width='40' height='30' viewBox='0 0 40 30'>";

Result<scene::Drawing> parse(const std::string& body, SvgLoadStats* s = nullptr) {
  return parse_svg(std::string(kHead) + body + "</svg>", "test.svg", s);
}

TEST(Svg, MalformedXmlIsAnErrorWithFileAndLine) {
  auto d = parse_svg("<svg>\n<rect width='3'\n</svg>", "bad.svg");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().to_string().find("bad.svg:"), std::string::npos);
  EXPECT_NE(d.error().message.find("malformed XML"), std::string::npos);
  EXPECT_FALSE(parse_svg("<html/>", "x.svg").ok());
  EXPECT_FALSE(parse_svg("", "x.svg").ok());
  EXPECT_FALSE(load_svg("/nonexistent/drawing.svg").ok());
}

TEST(Svg, UnknownElementsWarnOncePerKind) {
  SvgLoadStats s;
  auto d =
      parse("<text>a</text><text>b</text><foo/><rect width='5' height='5'/><image/><image/>", &s);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->items.size(), 1u);
  EXPECT_EQ(s.elements_skipped, 5u);
  EXPECT_EQ(s.warnings.size(), 3u);  // text, foo, image
}

TEST(Svg, GarbagePathDataIsDrawnUpToTheError) {
  SvgLoadStats s;
  auto d = parse(
      "<path d='M0,0 L10,0 L10,10 Z M 5 5 L 7 x 9 9'/><path d='L5,5'/><path d='M1,1 L NaN 3'/>",
      &s);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(s.path_errors, 3u);
  ASSERT_GE(d->items.size(), 1u);
  EXPECT_EQ(d->items[0].contours.size(), 2u);              // the square and the start of the second
  EXPECT_EQ(d->items[0].contours[0].segments.size(), 2u);  // Z closes without a segment
}

TEST(Svg, HugeAndNanCoordinatesAreSafe) {
  SvgLoadStats s;
  auto d = parse(
      "<rect x='-1e30' y='-1e30' width='2e30' height='2e30' fill='red'/>"
      "<circle cx='NaN' cy='1' r='3'/><polygon points='0,0 1e308,1e308 -1e308,5'/>"
      "<path d='M0,0 C1e30,1e30 -1e30,1e30 10,10' stroke='black'/><rect width='1e999' height='3'/>",
      &s);
  ASSERT_TRUE(d.ok());
  EXPECT_GE(s.shapes_skipped, 1u);  // NaN is not a number in SVG
  draw2d::DrawingRenderStats rs;
  auto c = draw2d::render_drawing(*d, 40, 30, {}, &rs);
  ASSERT_TRUE(c.ok());
  const Image8 img = draw2d::to_image8(*c);
  EXPECT_EQ(img.pixels[4 * (15 * 40 + 20)], 255);  // the huge red rectangle covers the canvas
}

TEST(Svg, MillionVertexPolygon) {
  std::string pts;
  pts.reserve(14'000'000);
  for (int k = 0; k < 1'000'000; ++k) {
    const double a = 2 * 3.14159265358979 * k / 1e6;
    pts +=
        std::to_string(20 + 12 * std::cos(a)) + "," + std::to_string(15 + 12 * std::sin(a)) + " ";
  }
  SvgLoadStats s;
  auto d = parse("<polygon points='" + pts + "' fill='blue'/>", &s);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->items.size(), 1u);
  EXPECT_EQ(d->items[0].contours[0].segments.size(), 999'999u);
  auto c = draw2d::render_drawing(*d, 40, 30);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(draw2d::to_image8(*c).pixels[4 * (15 * 40 + 20) + 2], 255);
}

TEST(Svg, BadSizesAreErrorsOrCountedSkips) {
  EXPECT_FALSE(parse_svg("<svg viewBox='0 0 0 10'/>", "z.svg").ok());
  EXPECT_FALSE(parse_svg("<svg viewBox='0 0 10 -5'/>", "z.svg").ok());
  EXPECT_FALSE(parse_svg("<svg viewBox='0 0 10'/>", "z.svg").ok());
  EXPECT_FALSE(parse_svg("<svg width='-5' height='10'/>", "z.svg").ok());
  SvgLoadStats s;
  auto d = parse(
      "<rect width='-5' height='5'/><circle r='-1'/><rect width='0' height='5'/>"
      "<line x1='0' y1='0' x2='9' y2='9' stroke='red' stroke-width='-2'/>",
      &s);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(s.shapes_skipped, 2u);
  EXPECT_EQ(s.warnings.size(), 3u);  // the two shapes and the stroke width
  ASSERT_EQ(d->items.size(), 1u);    // the line, with the bad width ignored (inherited 1)
  EXPECT_DOUBLE_EQ(d->items[0].stroke->width, 1.0);
}

TEST(Svg, TenThousandNestedGroups) {
  std::string body;
  for (int k = 0; k < 10000; ++k) body += "<g transform='translate(0.001,0)'>";
  body += "<rect width='10' height='10' fill='lime'/>";
  for (int k = 0; k < 10000; ++k) body += "</g>";
  SvgLoadStats s;
  auto d = parse(body, &s);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->items.size(), 1u);
  EXPECT_NEAR(d->items[0].contours[0].start.x, 10.0, 1e-6);
}

TEST(Svg, TransformsColoursAndStyles) {
  auto d = parse(
      "<g fill='#0f0' opacity='0.5'><rect transform='translate(1 2) scale(2)' width='1' height='1' "
      "style='fill: rgb(255, 0, 0); fill-opacity: 0.5'/></g>");
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->items.size(), 1u);
  const auto& it = d->items[0];
  EXPECT_FLOAT_EQ(it.fill->r, 1.0f);
  EXPECT_FLOAT_EQ(it.fill->a, 0.25f);
  EXPECT_DOUBLE_EQ(it.contours[0].segments[1].to.x, 3.0);
  EXPECT_DOUBLE_EQ(it.contours[0].segments[1].to.y, 4.0);
}

}  // namespace
TEST(Svg, HslColoursAreTheCssColour3Conversion) {
  // CSS Color 3's examples: hsl(0, 100%, 50%) is red, hsl(120, 100%, 25%) a dark green
  // (0, 127.5, 0 of 255), hsl(-120 = 240, 100%, 50%) blue; on the encoded sRGB values.
  SvgLoadStats stats;
  auto d = parse(
      "<rect width='1' height='1' fill='hsl(0, 100%, 50%)'/>"
      "<rect width='1' height='1' fill='hsl(120,100%,25%)'/>"
      "<rect width='1' height='1' fill='hsl(-120, 100%, 50%)'/>"
      "<rect width='1' height='1' fill='hsl(120, 100, 50)'/>",
      &stats);
  ASSERT_TRUE(d) << d.error().to_string();
  ASSERT_EQ(d->items.size(), 4u);
  const auto near = [](scene::Rgba c, float r, float g, float b) {
    EXPECT_NEAR(c.r, r, 1e-6f);
    EXPECT_NEAR(c.g, g, 1e-6f);
    EXPECT_NEAR(c.b, b, 1e-6f);
  };
  near(*d->items[0].fill, 1, 0, 0);
  near(*d->items[1].fill, 0, 0.5f, 0);
  near(*d->items[2].fill, 0, 0, 1);
  // Without percentages it is not CSS: refused with a warning naming the value.
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find("hsl(120, 100, 50)"), std::string::npos) << stats.warnings[0];
}

}  // namespace candela::io
