// Binning, between setup and scan: each set-up triangle goes into the bin of every 64x64 tile
// its bounding box touches, in submission order, so a tile later applies its triangles in the
// order they were drawn (llvmpipe's per-tile "scene").
// The geometry stage runs over fixed chunks of triangles on all threads; each chunk bins its
// own triangles (a counting sort by tile), and a tile reads the chunks' bins one after the
// other in chunk order. So the order a tile sees is the submission order whatever thread
// handled which chunk, with no merge step.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct TileBins {
  int tiles_x = 0, tiles_y = 0;
  std::vector<uint32_t> start;    // tiles + 1 offsets into entries
  std::vector<uint32_t> entries;  // triangle indices, tile by tile (row-major), each in order
  std::span<const uint32_t> tile(size_t t) const {
    return {entries.data() + start[t], entries.data() + start[t + 1]};
  }
};

// Bins setups[0..n) by bounding box (keeping the memory of earlier calls); returns the number of
// (triangle, tile) pairs.
size_t bin_triangles(std::span<const TriangleSetup> setups, int tiles_x, int tiles_y,
                     TileBins& bins);

}  // namespace candela::raster
