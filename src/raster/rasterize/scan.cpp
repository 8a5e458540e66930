// Stage 6b, the tiled rasterizer. In: a TriangleSetup and a 64x64 tile. Out: the tile's covered
// 4x4 blocks (non-zero masks only, restricted to the triangle's bounding box) in the fixed order
// of scan.h: 16x16 blocks bottom to top, left to right; within each, 4x4 blocks bottom to top,
// left to right.
// Hierarchical accept/reject as llvmpipe (lp_rast_tri.c), the walk in scan_steps.h: E is
// linear, so over a block of pixel centres its maximum and minimum sit at the corners picked by
// the signs of a and b. Max < 0 for some edge: no centre covered (reject). Min >= 0 for every
// edge: all covered (accept). Otherwise descend 16x16 -> 4x4 -> pixels. All values are exact
// int64 (fixed.h), so coverage equals `covers` bit for bit. The leaf runs 16 pixels at once on
// the best ISA the CPU has (scan-inl.h); scan_tile_scalar is its twin, a pixel at a time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/rasterize/scan.cpp"
#include "raster/rasterize/scan.h"

#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "raster/rasterize/scan-inl.h"

HWY_BEFORE_NAMESPACE();
namespace candela::raster::HWY_NAMESPACE {

int ScanTile(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out) {
  int n = 0;
  scan_tile_simd(t, tile_x, tile_y, [&](int x, int y, uint16_t mask) { out[n++] = {x, y, mask}; });
  return n;
}

}  // namespace candela::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::raster {
namespace {
#include "raster/rasterize/scan_walk-inl.h"  // walk_tile, compiled for the baseline ISA
}  // namespace

HWY_EXPORT(ScanTile);

int scan_tile(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out) {
  return HWY_DYNAMIC_DISPATCH(ScanTile)(t, tile_x, tile_y, out);
}

int scan_tile_scalar(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out) {
  const EdgeSteps s = make_steps(t);
  int n = 0;
  walk_tile(
      t, s, tile_x, tile_y, [&](const int64_t e[3]) { return pixel_mask(e, s); },
      [&](int x, int y, uint16_t mask) {
        out[n++] = {x, y, mask};
      });
  return n;
}

}  // namespace candela::raster
#endif  // HWY_ONCE
