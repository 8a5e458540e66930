// Colour and depth targets in tile order: every 64x64 tile is one contiguous block of memory,
// owned by one thread while it renders, with the colour channels as separate planes (structure
// of arrays). Pixel (x, y) has y up: row 0 is the bottom row of the picture.
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "core/vec.h"
#include "raster/rasterize/scan.h"

namespace candela::raster {

constexpr int kTilePixels = kTileSize * kTileSize;

struct Framebuffer {
  int width = 0, height = 0;
  int tiles_x = 0, tiles_y = 0;
  std::vector<float> r, g, b;     // linear colour
  std::vector<float> depth;       // window depth, cleared to the far value 1
  std::vector<uint16_t> overdraw; // fragments written per pixel (only with count_overdraw)

  size_t index(int x, int y) const {
    const int tile = (y / kTileSize) * tiles_x + (x / kTileSize);
    return size_t(tile) * kTilePixels + size_t(y % kTileSize) * kTileSize + size_t(x % kTileSize);
  }
  Color color(int x, int y) const {
    const size_t i = index(x, y);
    return {r[i], g[i], b[i]};
  }
};

// Refuses sizes below 1 or above kMaxImageSize, and buffers that would not fit in memory.
Result<Framebuffer> make_framebuffer(int width, int height, bool count_overdraw = false);
void clear(Framebuffer& fb, Color background, float depth = 1.0f);

// Linear colour to sRGB-encoded 8-bit RGB, top row first.
Image8 to_srgb8(const Framebuffer& fb);
// Depth of covered pixels (depth < 1) normalised to [0, 255] over [near_value, far_value],
// nearest white; uncovered pixels black. Returns the range it used.
struct DepthRange {
  float lo = 1, hi = 0;
};
Image8 depth_to_gray8(const Framebuffer& fb, DepthRange* range = nullptr);

}  // namespace candela::raster
