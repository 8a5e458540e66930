// The 2D framebuffer: premultiplied RGBA floats in the canvas's blending space, rows top first
// (y down, as draw2d's pixel space), with a scissor rectangle that every drawing call clips to.
// Blending is Porter-Duff source-over, co = cs as + cb ab (1 - as), ao = as + ab (1 - as)
// (Compositing and Blending Level 1, section 5.1), of paint x coverage, in one of two spaces:
//   Srgb (the default): the colour values as given (sRGB codes in [0, 1]) are composited, as
//     SVG's default color-interpolation: sRGB, librsvg and browsers do; to_image8 rounds them
//     to 8 bits. A half-covered white pixel on black is 128, 50% #008000 over white
//     (127.5, 191.5, 127.5)/255.
//   Linear: a paint is decoded once to linear light (core/srgb.h) and composited there
//     (gamma-correct); to_image8 encodes back to sRGB. The same pixels: 188, and
//     (188, 205, 188).
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

struct CanvasRgba {
  float r = 0, g = 0, b = 0, a = 0;  // premultiplied, in the canvas's blending space
};

enum class Blending : uint8_t { Srgb, Linear };

struct Canvas {
  int width = 0, height = 0;
  Blending blending = Blending::Srgb;
  std::vector<CanvasRgba> pixels;  // width * height, row-major, top row first
  PixelRect scissor;               // drawing is limited to it; make_canvas sets the whole canvas
  CanvasRgba& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const CanvasRgba& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

// Refuses sizes below 1 or above kMaxImageSize (core/fixed.h). Cleared to `background`.
Result<Canvas> make_canvas(int width, int height, CanvasRgba background = {},
                           Blending blending = Blending::Srgb);

// sRGB colour with straight alpha to the premultiplied paint of a canvas blending in `space`.
CanvasRgba canvas_paint(const scene::Rgba& srgb, Blending space);

// Source-over of paint * coverage[x - x_begin] onto row y, x in [x_begin, x_end) (clipped to
// the scissor here).
void blend_row(Canvas& c, int y, int x_begin, int x_end, const float* coverage,
               const CanvasRgba& paint);
// The same with coverage 1 (aliased spans).
void blend_span(Canvas& c, int y, int x_begin, int x_end, const CanvasRgba& paint);

// Source-over of s * k onto d (premultiplied, either space).
inline void blend_over(CanvasRgba& d, const CanvasRgba& s, float k) {
  const float sa = s.a * k, inv = 1 - sa;
  d.r = s.r * k + d.r * inv;
  d.g = s.g * k + d.g * inv;
  d.b = s.b * k + d.b * inv;
  d.a = sa + d.a * inv;
}

// One pixel with coverage in [0, 1] (lines); outside the scissor: nothing. Inline: the per-pixel
// call of Wu lines.
inline void blend_pixel(Canvas& c, int x, int y, float coverage, const CanvasRgba& paint) {
  if (x < c.scissor.x0 || x >= c.scissor.x1 || y < c.scissor.y0 || y >= c.scissor.y1) return;
  blend_over(c.at(x, y), paint, coverage < 0 ? 0.0f : coverage > 1 ? 1.0f : coverage);
}

// 8-bit sRGB RGBA with straight alpha (colour un-premultiplied, then rounded (Srgb) or encoded
// (Linear)).
Image8 to_image8(const Canvas& c);

}  // namespace candela::draw2d
