// Area-averaged and thick aliased lines as filled rectangles (see line_area.h).
#include "raster/draw2d/line_area.h"

#include <cmath>

namespace candela::raster::draw2d {

Ring line_rectangle(Vec2d a, Vec2d b, double width) {
  const Vec2d d = b - a;
  const double len = std::sqrt(dot(d, d));
  if (!(len > 0) || !(width > 0)) return {};
  const Vec2d n = Vec2d{-d.y, d.x} * (0.5 * width / len);
  return {a + n, b + n, b - n, a - n};
}

void draw_line_area(Canvas& c, Vec2d a, Vec2d b, double width, const LinearRgba& paint,
                    CoverageScratch& scratch) {
  Ring r = line_rectangle(a, b, width);
  if (r.empty()) return;
  const Polygon poly{std::move(r)};
  coverage_fill(poly, FillRule::NonZero, c.scissor, scratch,
                [&](int y, int x0, int x1, const float* cov) { blend_row(c, y, x0, x1, cov, paint); });
}

void draw_line_thick(Canvas& c, Vec2d a, Vec2d b, double width, const LinearRgba& paint,
                     FillScratch& scratch) {
  Ring r = line_rectangle(a, b, width);
  if (r.empty()) return;
  const Polygon poly{std::move(r)};
  scanline_fill(poly, FillRule::NonZero, c.scissor, scratch,
                [&](int y, int x0, int x1) { blend_span(c, y, x0, x1, paint); });
}

}  // namespace candela::raster::draw2d
