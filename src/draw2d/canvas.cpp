// Canvas storage and source-over blending in linear light (see canvas.h).
#include "draw2d/canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "color/encode.h"
#include "core/fixed.h"
#include "core/srgb.h"

namespace candela::draw2d {
Result<Canvas> make_canvas(int width, int height, LinearRgba background) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{"", 0,
                 "cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                     " canvas (sides must be 1.." + std::to_string(kMaxImageSize) + ")"};
  Canvas c;
  c.width = width;
  c.height = height;
  c.pixels.assign(size_t(width) * height, background);
  c.scissor = {0, 0, width, height};
  return c;
}

void set_scissor(Canvas& c, const PixelRect& r) {
  c.scissor = {std::clamp(r.x0, 0, c.width), std::clamp(r.y0, 0, c.height),
               std::clamp(r.x1, 0, c.width), std::clamp(r.y1, 0, c.height)};
}

LinearRgba linear_paint(const scene::Rgba& s) {
  const float a = std::clamp(s.a, 0.0f, 1.0f);
  return {linear_from_srgb(std::clamp(s.r, 0.0f, 1.0f)) * a,
          linear_from_srgb(std::clamp(s.g, 0.0f, 1.0f)) * a,
          linear_from_srgb(std::clamp(s.b, 0.0f, 1.0f)) * a, a};
}

void blend_row(Canvas& c, int y, int x_begin, int x_end, const float* coverage,
               const LinearRgba& paint) {
  if (y < c.scissor.y0 || y >= c.scissor.y1) return;
  const int x0 = std::max(x_begin, c.scissor.x0), x1 = std::min(x_end, c.scissor.x1);
  LinearRgba* row = &c.pixels[size_t(y) * c.width];
  for (int x = x0; x < x1; ++x) {
    const float k = coverage[x - x_begin];
    if (k > 0) blend_over(row[x], paint, k);
  }
}

void blend_span(Canvas& c, int y, int x_begin, int x_end, const LinearRgba& paint) {
  if (y < c.scissor.y0 || y >= c.scissor.y1) return;
  const int x0 = std::max(x_begin, c.scissor.x0), x1 = std::min(x_end, c.scissor.x1);
  LinearRgba* row = &c.pixels[size_t(y) * c.width];
  if (paint.a >= 1) {
    std::fill(row + std::max(x0, 0), row + std::max(x1, x0), paint);
    return;
  }
  for (int x = x0; x < x1; ++x) blend_over(row[x], paint, 1);
}

Image8 to_image8(const Canvas& c) {
  return color::encode_srgb8_alpha(c.width, c.height, [&](int x, int y, float& alpha) {
    const LinearRgba& p = c.at(x, y);
    alpha = std::clamp(p.a, 0.0f, 1.0f);
    const float inv = alpha > 0 ? 1 / alpha : 0;  // un-premultiply
    return Color{p.r * inv, p.g * inv, p.b * inv};
  });
}

}  // namespace candela::draw2d
