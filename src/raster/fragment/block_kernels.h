// Stages 6b-10 vectorised across the 16 pixels of a 4x4 block, for the draws whose fragments
// carry their colour (flat, Gouraud, unlit; no textures, alpha, blending, emission or AOVs):
// one triangle over one tile, each covered block (scan-inl.h) interpolating depth, testing it,
// interpolating the colour (perspective-correct unless affine) and writing colour and depth as
// soon as it is found. A block's 16 pixels are 16 consecutive framebuffer slots
// (framebuffer.h), bit k of its mask slot k, so a block is one 16-lane vector (AVX-512), two
// (AVX2) or four (SSE4).
// Exactness: the kernel evaluates every plane as the scalar code does (triangle_setup.h:
// (c + b*(j - y0)) + a*(i - x0), var / (1/w) by a true division, no fused multiply-add), so
// coverage, depth and colour are bit-identical to its scalar twin plain_tile_scalar on every
// ISA (0 ULP; tests/raster/test_block_kernels.cpp forces each ISA Highway compiled in).
#pragma once
#include <cstddef>
#include <cstdint>

#include "raster/pipeline.h"
#include "raster/rasterize/scan.h"

namespace candela::raster {

struct BlockCounters {
  size_t covered = 0, depth_failed = 0, shaded = 0;
};

// One triangle over one tile, and the tile's planes.
struct PlainTileJob {
  const TriangleSetup* t = nullptr;
  const PlaneEq* color = nullptr;  // three planes, r g b (var / w unless t->affine)
  int tile_x = 0, tile_y = 0;      // the tile's lower-left pixel
  float *r = nullptr, *g = nullptr, *b = nullptr, *depth = nullptr;  // the tile's 4096 slots
  uint16_t* overdraw = nullptr;  // the tile's overdraw counts, or null
  DepthFunc depth_func = DepthFunc::Less;
  bool depth_write = true;
};

// Slot of the 4x4 block at (bx, by) (multiples of 4) within its tile's 4096 slots.
constexpr size_t block_slot(int bx, int by, int tile_x, int tile_y) {
  return size_t((((by - tile_y) >> 2) * (kTileSize / 4) + ((bx - tile_x) >> 2)) * 16);
}

// The best ISA the CPU runs (Highway's dynamic dispatch).
void plain_tile(const PlainTileJob& job, BlockCounters& counters);
// The scalar twin, scan_tile_scalar then pixel by pixel: the reference the SIMD kernel is tested
// against.
void plain_tile_scalar(const PlainTileJob& job, BlockCounters& counters);

}  // namespace candela::raster
