// MSAA coverage: the tiled rasterizer run once per sample on a copy of the setup whose edge
// constants are moved to that sample, masks merged per pixel.
#include "raster/rasterize/multisample.h"

#include <algorithm>
#include <array>

namespace candela::raster {
namespace {

// Offsets in 1/16 pixel (Direct3D 11's standard sample positions), y negated for y up.
constexpr int kUnit = kSubpixelOne / 16;
constexpr std::array<SampleOffset, 1> kPattern1{{{0, 0}}};
constexpr std::array<SampleOffset, 2> kPattern2{{{4 * kUnit, -4 * kUnit}, {-4 * kUnit, 4 * kUnit}}};
constexpr std::array<SampleOffset, 4> kPattern4{{{-2 * kUnit, 6 * kUnit},
                                                 {6 * kUnit, 2 * kUnit},
                                                 {-6 * kUnit, -2 * kUnit},
                                                 {2 * kUnit, -6 * kUnit}}};
constexpr std::array<SampleOffset, 8> kPattern8{{{1 * kUnit, 3 * kUnit},
                                                 {-1 * kUnit, -3 * kUnit},
                                                 {5 * kUnit, -1 * kUnit},
                                                 {-3 * kUnit, 5 * kUnit},
                                                 {-5 * kUnit, -5 * kUnit},
                                                 {-7 * kUnit, 1 * kUnit},
                                                 {3 * kUnit, -7 * kUnit},
                                                 {7 * kUnit, 7 * kUnit}}};

}  // namespace

std::span<const SampleOffset> sample_pattern(int samples) {
  switch (samples) {
    case 1:
      return kPattern1;
    case 2:
      return kPattern2;
    case 4:
      return kPattern4;
    case 8:
      return kPattern8;
    default:
      return {};
  }
}

int scan_tile_samples(const TriangleSetup& t, int samples, int tile_x, int tile_y,
                      SampleMask* out) {
  const auto pattern = sample_pattern(samples);
  TriangleSetup shifted = t;
  const int x0 = std::max(tile_x, t.min_x), x1 = std::min(tile_x + kTileSize - 1, t.max_x);
  const int y0 = std::max(tile_y, t.min_y), y1 = std::min(tile_y + kTileSize - 1, t.max_y);
  if (x0 > x1 || y0 > y1) return 0;
  uint16_t masks[kTileSize * kTileSize] = {};
  BlockMask blocks[kMaxBlocksPerTile];
  const auto merge = [&](int n, uint16_t bit) {
    for (int b = 0; b < n; ++b)
      for (unsigned m = blocks[b].mask; m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        const int lx = blocks[b].x + (i & 3) - tile_x, ly = blocks[b].y + (i >> 2) - tile_y;
        masks[ly * kTileSize + lx] |= bit;
      }
  };
  for (size_t s = 0; s < pattern.size(); ++s) {
    for (int k = 0; k < 3; ++k)
      shifted.edge[k].c = t.edge[k].c + t.edge[k].a * pattern[s].dx + t.edge[k].b * pattern[s].dy;
    merge(scan_tile(shifted, tile_x, tile_y, blocks), static_cast<uint16_t>(1u << s));
  }
  merge(scan_tile(t, tile_x, tile_y, blocks), kCentreBit);
  int count = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (const uint16_t m = masks[(y - tile_y) * kTileSize + (x - tile_x)])
        out[count++] = {x, y, m};
  return count;
}

}  // namespace candela::raster
