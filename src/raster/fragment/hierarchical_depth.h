// Stage 8a, hierarchical depth (Greene, Kass and Miller, "Hierarchical Z-buffer visibility",
// 1993, at one level): each tile keeps its farthest stored depth, and a triangle whose nearest
// depth over the tile lies behind it fails the depth test at every pixel, so the tile skips
// its fragments (they are only counted). Beyond llvmpipe's early z, which still scans and
// tests every block.
// Exact: the depth plane is evaluated at a pixel as (c + b*(j - y0)) + a*(i - x0) in float,
// which is monotonic in i and in j (float rounding is monotonic), so over a rectangle of pixels
// its extremes are at the rectangle's four corners, evaluated the same way. Valid while stored
// depths only decrease: depth function less or less-equal with depth writes (what the
// pipeline enables it for).
#pragma once
#include "raster/pipeline.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct TileDepthBound {
  float z_max = 1;     // no stored depth in the tile is farther
  bool stale = false;  // depths were written since z_max was computed
};

// The farthest of a tile's 4096 depths.
float tile_max_depth(const float* depth);

// Whether every pixel of [x0, x1] x [y0, y1] fails `f` (less or less-equal) against z_max.
bool behind(const TriangleSetup& t, int x0, int y0, int x1, int y1, float z_max, DepthFunc f);

}  // namespace candela::raster
