// Canvas storage and source-over blending in sRGB or linear light (see canvas.h).
#include "draw2d/canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "color/encode.h"
#include "core/fixed.h"
#include "core/srgb.h"

namespace candela::draw2d {
Result<Canvas> make_canvas(int width, int height, CanvasRgba background, Blending blending) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{"", 0,
                 "cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                     " canvas (sides must be 1.." + std::to_string(kMaxImageSize) + ")"};
  Canvas c;
  c.width = width;
  c.height = height;
  c.blending = blending;
  c.pixels.assign(size_t(width) * height, background);
  c.scissor = {0, 0, width, height};
  return c;
}

CanvasRgba canvas_paint(const scene::Rgba& s, Blending space) {
  const float a = std::clamp(s.a, 0.0f, 1.0f);
  const auto channel = [space](float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return space == Blending::Linear ? linear_from_srgb(v) : v;
  };
  return {channel(s.r) * a, channel(s.g) * a, channel(s.b) * a, a};
}

void blend_row(Canvas& c, int y, int x_begin, int x_end, const float* coverage,
               const CanvasRgba& paint) {
  if (y < c.scissor.y0 || y >= c.scissor.y1) return;
  const int x0 = std::max(x_begin, c.scissor.x0), x1 = std::min(x_end, c.scissor.x1);
  CanvasRgba* row = &c.pixels[size_t(y) * c.width];
  for (int x = x0; x < x1; ++x) {
    const float k = coverage[x - x_begin];
    if (k > 0) blend_over(row[x], paint, k);
  }
}

void blend_span(Canvas& c, int y, int x_begin, int x_end, const CanvasRgba& paint) {
  if (y < c.scissor.y0 || y >= c.scissor.y1) return;
  const int x0 = std::max(x_begin, c.scissor.x0), x1 = std::min(x_end, c.scissor.x1);
  CanvasRgba* row = &c.pixels[size_t(y) * c.width];
  if (paint.a >= 1) {
    std::fill(row + std::max(x0, 0), row + std::max(x1, x0), paint);
    return;
  }
  for (int x = x0; x < x1; ++x) blend_over(row[x], paint, 1);
}

Image8 to_image8(const Canvas& c) {
  const auto straight = [&](int x, int y, float& alpha) {
    const CanvasRgba& p = c.at(x, y);
    alpha = std::clamp(p.a, 0.0f, 1.0f);
    const float inv = alpha > 0 ? 1 / alpha : 0;  // un-premultiply
    return Color{p.r * inv, p.g * inv, p.b * inv};
  };
  if (c.blending == Blending::Linear) return color::encode_srgb8_alpha(c.width, c.height, straight);
  return color::encode_unorm8_alpha(c.width, c.height, straight);
}

}  // namespace candela::draw2d
