// Stage 6b, the tiled rasterizer (the default): edge functions evaluated over one 64x64 tile
// with hierarchical accept/reject (tile -> 16x16 blocks -> 4x4 blocks -> pixels), as llvmpipe.
// In: a TriangleSetup and a tile origin. Out: a list of 4x4 blocks with their 16-bit coverage
// masks, in a fixed order: the tile's 16x16 blocks bottom to top (rows of increasing y), left
// to right within a row; inside each 16x16 block its 4x4 blocks in the same order. Only blocks
// with a non-zero mask are written; masks never include pixels outside t's bounding box.
// Coverage is exactly the rule of triangle_setup.h (`covers`), bit for bit.
#pragma once
#include <cstdint>

#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

constexpr int kTileSize = 64;
constexpr int kMaxBlocksPerTile = (kTileSize / 4) * (kTileSize / 4);

// Bit (r * 4 + c) covers pixel (x + c, y + r).
struct BlockMask {
  int32_t x, y;
  uint16_t mask;
};

// Writes the covered 4x4 blocks of tile [tile_x, tile_x + 64) x [tile_y, tile_y + 64) that lie
// inside t's bounding box into out (room for kMaxBlocksPerTile) and returns how many. Runs on
// the best ISA the CPU has (Highway's dynamic dispatch).
int scan_tile(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out);
// The scalar twin, pixel by pixel: the same blocks and masks, bit for bit.
int scan_tile_scalar(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out);

}  // namespace candela::raster
