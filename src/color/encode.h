// The output encoder of every picture: linear colour in, 8-bit sRGB codes out (core/srgb.h's
// exact transfer function, rounded in the encoded domain), rows top to bottom as image files
// store them. Renderers hand over their own buffer layout through a pixel function, so the rule
// lives here once: PixelFn(x, y) returns the linear Color of column x of row y, y = 0 the top.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/image.h"
#include "core/srgb.h"
#include "core/vec.h"

namespace candela::color {

// Alpha and other linear quantities: v in [0, 1] to round(255 v).
inline uint8_t unorm8_from_linear(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
}

template <class PixelFn>
Image8 encode_srgb8(int width, int height, PixelFn&& pixel) {
  Image8 img{width, height, 3, std::vector<uint8_t>(size_t(width) * size_t(height) * 3)};
  uint8_t* out = img.pixels.data();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x, out += 3) {
      const Color c = pixel(x, y);
      out[0] = srgb8_from_linear(c.x), out[1] = srgb8_from_linear(c.y),
      out[2] = srgb8_from_linear(c.z);
    }
  return img;
}

// Four 8-bit channels: the colour's three through `encode`, alpha through unorm8_from_linear.
template <class Encode, class PixelFn>
Image8 encode8_alpha(int width, int height, Encode&& encode, PixelFn&& pixel) {
  Image8 img{width, height, 4, std::vector<uint8_t>(size_t(width) * size_t(height) * 4)};
  uint8_t* out = img.pixels.data();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x, out += 4) {
      float alpha = 1;
      const Color c = pixel(x, y, alpha);
      out[0] = encode(c.x), out[1] = encode(c.y), out[2] = encode(c.z);
      out[3] = unorm8_from_linear(alpha);
    }
  return img;
}

// Straight (not premultiplied) colour and linear alpha: PixelFn(x, y, alpha) returns the Color
// and sets alpha.
template <class PixelFn>
Image8 encode_srgb8_alpha(int width, int height, PixelFn&& pixel) {
  return encode8_alpha(
      width, height, [](float v) { return srgb8_from_linear(v); }, pixel);
}

// Colour already encoded (sRGB code values in [0, 1], e.g. composited in sRGB) and alpha: each
// channel to round(255 v), as unorm8_from_linear. PixelFn as encode_srgb8_alpha's.
template <class PixelFn>
Image8 encode_unorm8_alpha(int width, int height, PixelFn&& pixel) {
  return encode8_alpha(
      width, height, [](float v) { return unorm8_from_linear(v); }, pixel);
}

}  // namespace candela::color
