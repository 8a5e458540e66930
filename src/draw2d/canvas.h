// The 2D framebuffer: linear-light, premultiplied RGBA floats, rows top first (y down, as
// draw2d's pixel space), with a scissor rectangle that every drawing call clips to.
// Blending is Porter-Duff source-over in linear light (gamma-correct): a paint given in sRGB is
// decoded once (core/srgb.h), multiplied by coverage and alpha, and composited; to_image8
// encodes back to 8-bit sRGB at the end. So a half-covered white pixel on black comes out as
// sRGB 188 (linear 0.5), not 128.
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

struct LinearRgba {
  float r = 0, g = 0, b = 0, a = 0;  // premultiplied
};

struct Canvas {
  int width = 0, height = 0;
  std::vector<LinearRgba> pixels;  // width * height, row-major, top row first
  PixelRect scissor;               // drawing is limited to it; make_canvas sets the whole canvas
  LinearRgba& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const LinearRgba& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

// Refuses sizes below 1 or above kMaxImageSize (core/fixed.h). Cleared to `background`.
Result<Canvas> make_canvas(int width, int height, LinearRgba background = {});

// sRGB colour with straight alpha to the premultiplied linear paint.
LinearRgba linear_paint(const scene::Rgba& srgb);

// Source-over of paint * coverage[x - x_begin] onto row y, x in [x_begin, x_end) (clipped to
// the scissor here).
void blend_row(Canvas& c, int y, int x_begin, int x_end, const float* coverage,
               const LinearRgba& paint);
// The same with coverage 1 (aliased spans).
void blend_span(Canvas& c, int y, int x_begin, int x_end, const LinearRgba& paint);

// Source-over of s * k onto d (premultiplied, linear light).
inline void blend_over(LinearRgba& d, const LinearRgba& s, float k) {
  const float sa = s.a * k, inv = 1 - sa;
  d.r = s.r * k + d.r * inv;
  d.g = s.g * k + d.g * inv;
  d.b = s.b * k + d.b * inv;
  d.a = sa + d.a * inv;
}

// One pixel with coverage in [0, 1] (lines); outside the scissor: nothing. Inline: the per-pixel
// call of Wu lines.
inline void blend_pixel(Canvas& c, int x, int y, float coverage, const LinearRgba& paint) {
  if (x < c.scissor.x0 || x >= c.scissor.x1 || y < c.scissor.y0 || y >= c.scissor.y1) return;
  blend_over(c.at(x, y), paint, coverage < 0 ? 0.0f : coverage > 1 ? 1.0f : coverage);
}

// 8-bit sRGB RGBA with straight alpha (colour un-premultiplied before encoding).
Image8 to_image8(const Canvas& c);

}  // namespace candela::draw2d
