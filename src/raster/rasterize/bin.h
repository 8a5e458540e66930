// Binning, between setup and scan: each set-up triangle goes into the bin of every 64x64 tile
// its bounding box touches, in submission order, so a tile later applies its triangles in the
// order they were drawn (llvmpipe's per-tile "scene").
#pragma once
#include <cstdint>
#include <vector>

#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct Bins {
  int tiles_x = 0, tiles_y = 0;
  std::vector<std::vector<uint32_t>> tile;  // triangle indices per tile, row-major tiles

  void reset(int tiles_x_, int tiles_y_);  // empties every bin, keeps their memory
  void clear();
};

// Adds triangle `index` to the bins its bounding box overlaps; returns how many.
int bin_triangle(Bins& bins, const TriangleSetup& t, uint32_t index);

}  // namespace candela::raster
