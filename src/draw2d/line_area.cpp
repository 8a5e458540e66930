// Area-averaged lines as filled rectangles (see line_area.h), by exact cell accumulation on a
// stack array, so nothing is allocated.
#include "draw2d/line_area.h"

#include <cmath>

#include "draw2d/coverage_accumulate.h"
#include "draw2d/line_clip.h"

namespace candela::draw2d {

void draw_line_area(Canvas& c, Vec2d a, Vec2d b, double width, const CanvasRgba& paint,
                    CoverageScratch& scratch) {
  if (!(width > 0) || c.scissor.empty()) return;
  // Ends beyond the scissor grown by half the width (plus 2 pixels) only cut the rectangle
  // where it is invisible, and keep huge coordinates out of the accumulation.
  const double g = 0.5 * width + 2;
  const ClipRect guard{c.scissor.x0 - g, c.scissor.y0 - g, c.scissor.x1 + g, c.scissor.y1 + g};
  if (!clip_line_liang_barsky(a, b, guard)) return;
  const Vec2d d = b - a;
  const double len = std::sqrt(dot(d, d));
  if (!(len > 0)) return;
  const Vec2d n = Vec2d{-d.y, d.x} * (0.5 * width / len);
  const Vec2d corners[4] = {a + n, b + n, b - n, a - n};
  accumulate_fill(corners, 4, c.scissor, scratch, [&](int y, int x0, int x1, const float* cov) {
    blend_row(c, y, x0, x1, cov, paint);
  });
}

}  // namespace candela::draw2d
