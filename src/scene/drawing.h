// The 2D scene model: what io/svg.cpp parses into and draw2d/render_drawing.cpp draws.
// A Drawing is a list of items painted in order (painter's algorithm). Each item is a path of
// contours made of line and cubic Bezier segments in user space with every SVG transform already
// applied (affine maps take Beziers to Beziers exactly; quadratics are degree-elevated and arcs
// become cubics when parsing), so the renderer only maps user space to pixels through the
// viewBox and flattens curves at the output resolution. Colours are sRGB-encoded in [0, 1];
// blending happens in linear light in the renderer. Plain data: no file or raster dependency.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace candela::scene {

struct Vec2d {
  double x = 0, y = 0;
  friend constexpr Vec2d operator+(Vec2d a, Vec2d b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2d operator-(Vec2d a, Vec2d b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2d operator*(Vec2d a, double s) { return {a.x * s, a.y * s}; }
  friend constexpr Vec2d operator*(double s, Vec2d a) { return {a.x * s, a.y * s}; }
  friend constexpr bool operator==(Vec2d, Vec2d) = default;
};
constexpr double dot(Vec2d a, Vec2d b) {
  return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vec2d a, Vec2d b) {
  return a.x * b.y - a.y * b.x;
}

// 2D affine map p' = (a*x + c*y + e, b*x + d*y + f), the SVG matrix(a b c d e f) order.
struct Affine2 {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2d apply(Vec2d p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  double determinant() const { return a * d - b * c; }
};
// (l * r) applies r first, then l.
constexpr Affine2 operator*(const Affine2& l, const Affine2& r) {
  return {l.a * r.a + l.c * r.b, l.b * r.a + l.d * r.b,       l.a * r.c + l.c * r.d,
          l.b * r.c + l.d * r.d, l.a * r.e + l.c * r.f + l.e, l.b * r.e + l.d * r.f + l.f};
}

// One segment of a contour, starting where the previous one ended. Line: `to` only. Cubic:
// control points c1, c2, then `to`.
struct PathSegment {
  enum class Kind : uint8_t { Line, Cubic } kind = Kind::Line;
  Vec2d c1, c2, to;
};

struct Contour {
  Vec2d start;
  std::vector<PathSegment> segments;
  bool closed = false;  // closed by Z (strokes join the last point to the first)
};

// Which winding numbers are inside (GLU's GLU_TESS_WINDING_*; SVG's fill-rule names the first
// two). The winding number of a point counts the times the contours go around it in the
// positive sense, the sense of (0,0) (1,0) (1,1) (0,1) (positive scene::cross).
enum class FillRule : uint8_t { NonZero, EvenOdd, Positive, Negative, AbsGeqTwo };
constexpr bool winding_inside(int winding, FillRule rule) {
  switch (rule) {
    case FillRule::NonZero:
      return winding != 0;
    case FillRule::EvenOdd:
      return (winding & 1) != 0;
    case FillRule::Positive:
      return winding > 0;
    case FillRule::Negative:
      return winding < 0;
    case FillRule::AbsGeqTwo:
      return winding >= 2 || winding <= -2;
  }
  return false;
}
enum class LineJoin : uint8_t { Miter, Bevel, Round };
enum class LineCap : uint8_t { Butt, Square, Round };

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;  // sRGB-encoded components, straight (not premultiplied) alpha
};

struct StrokeStyle {
  Rgba color;
  double width = 1;  // in user space after the transform (scaled by sqrt|det|)
  LineJoin join = LineJoin::Miter;
  LineCap cap = LineCap::Butt;
  double miter_limit = 4;  // SVG default: miter length / width beyond which a bevel is used
};

struct DrawItem {
  std::vector<Contour> contours;
  std::optional<Rgba> fill;  // alpha already multiplied by fill-opacity and opacity
  FillRule fill_rule = FillRule::NonZero;
  std::optional<StrokeStyle> stroke;  // alpha already multiplied by stroke-opacity and opacity
};

struct Drawing {
  double width = 0, height = 0;            // intrinsic size in pixels (svg width/height)
  double view_x = 0, view_y = 0;           // viewBox origin, user units
  double view_width = 0, view_height = 0;  // viewBox size, user units (> 0)
  std::vector<DrawItem> items;
};

// Pixel-from-user map for an output of out_width x out_height pixels: the viewBox stretched onto
// the whole output (preserveAspectRatio="none"; the SVG default xMidYMid meet is applied by the
// parser when it picks the viewBox).
inline Affine2 pixel_from_user(const Drawing& d, int out_width, int out_height) {
  const double sx = out_width / d.view_width, sy = out_height / d.view_height;
  return {sx, 0, 0, sy, -d.view_x * sx, -d.view_y * sy};
}

}  // namespace candela::scene
