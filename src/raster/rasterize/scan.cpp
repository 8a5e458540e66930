// Stage 6b, the tiled rasterizer. In: a TriangleSetup and a 64x64 tile. Out: the tile's covered
// 4x4 blocks (non-zero masks only, restricted to the triangle's bounding box) in the fixed order
// of scan.h: 16x16 blocks bottom to top, left to right; within each, 4x4 blocks bottom to top,
// left to right.
// Hierarchical accept/reject as llvmpipe (lp_rast_tri.c): E is linear, so over a block of
// pixel centres its maximum and minimum sit at the corners picked by the signs of a and b.
// Max < 0 for some edge: no centre covered (reject). Min >= 0 for every edge: all covered
// (accept). Otherwise descend 16x16 -> 4x4 -> pixels. All values are exact int64 (fixed.h), so
// coverage equals `covers` bit for bit; pixels step by adding a*256 and b*256.
#include "raster/rasterize/scan.h"

#include <algorithm>

namespace candela::raster {
namespace {

constexpr int kBlock = 16;  // middle level
constexpr int kSub = 4;     // leaf level, one BlockMask

// Per-edge constants for one triangle: the pixel steps and the corner offsets of a block of
// n x n pixel centres (n - 1 steps from its lower-left centre).
struct EdgeSteps {
  int64_t step_x[3], step_y[3];
  int64_t max16[3], min16[3], max4[3], min4[3];
};

EdgeSteps make_steps(const TriangleSetup& t) {
  EdgeSteps s;
  for (int k = 0; k < 3; ++k) {
    const int64_t sx = t.edge[k].a * kSubpixelOne, sy = t.edge[k].b * kSubpixelOne;
    s.step_x[k] = sx;
    s.step_y[k] = sy;
    const int64_t hi = std::max<int64_t>(sx, 0) + std::max<int64_t>(sy, 0);
    const int64_t lo = std::min<int64_t>(sx, 0) + std::min<int64_t>(sy, 0);
    s.max16[k] = hi * (kBlock - 1);
    s.min16[k] = lo * (kBlock - 1);
    s.max4[k] = hi * (kSub - 1);
    s.min4[k] = lo * (kSub - 1);
  }
  return s;
}

// Bits of the 4x4 block at (bx, by) whose pixels lie inside t's bounding box. The block is
// known to overlap the box.
uint16_t bbox_mask(const TriangleSetup& t, int bx, int by) {
  const int c_lo = std::max(t.min_x - bx, 0), c_hi = std::min(t.max_x - bx, kSub - 1);
  const int r_lo = std::max(t.min_y - by, 0), r_hi = std::min(t.max_y - by, kSub - 1);
  const unsigned cols = ((2u << c_hi) - 1u) & ~((1u << c_lo) - 1u);  // bits c_lo..c_hi
  const unsigned rows = ((2u << (4 * r_hi + 3)) - 1u) & ~((1u << (4 * r_lo)) - 1u);
  return static_cast<uint16_t>(cols * 0x1111u & rows);
}

// Coverage of the 16 pixels from the edge values e at the block's lower-left centre.
uint16_t pixel_mask(const int64_t e[3], const EdgeSteps& s) {
  unsigned mask = 0;
  int64_t r0 = e[0], r1 = e[1], r2 = e[2];
  for (int r = 0; r < kSub; ++r) {
    int64_t e0 = r0, e1 = r1, e2 = r2;
    for (int c = 0; c < kSub; ++c) {
      // Sign bit of the OR is set when any edge is negative.
      const unsigned outside = static_cast<unsigned>(static_cast<uint64_t>(e0 | e1 | e2) >> 63);
      mask |= (outside ^ 1u) << (r * kSub + c);
      e0 += s.step_x[0];
      e1 += s.step_x[1];
      e2 += s.step_x[2];
    }
    r0 += s.step_y[0];
    r1 += s.step_y[1];
    r2 += s.step_y[2];
  }
  return static_cast<uint16_t>(mask);
}

}  // namespace

int scan_tile(const TriangleSetup& t, int tile_x, int tile_y, BlockMask* out) {
  // The part of the tile inside the bounding box.
  const int x0 = std::max(tile_x, t.min_x), x1 = std::min(tile_x + kTileSize - 1, t.max_x);
  const int y0 = std::max(tile_y, t.min_y), y1 = std::min(tile_y + kTileSize - 1, t.max_y);
  if (x0 > x1 || y0 > y1) return 0;
  const EdgeSteps s = make_steps(t);
  int n = 0;

  // 16x16 blocks of the tile that overlap [x0, x1] x [y0, y1], aligned to the tile origin.
  const int bx_first = tile_x + ((x0 - tile_x) / kBlock) * kBlock;
  const int by_first = tile_y + ((y0 - tile_y) / kBlock) * kBlock;
  for (int by = by_first; by <= y1; by += kBlock) {
    for (int bx = bx_first; bx <= x1; bx += kBlock) {
      int64_t e[3];
      bool reject = false, accept = true;
      for (int k = 0; k < 3; ++k) {
        e[k] = t.edge[k].at(pixel_center_fixed(bx), pixel_center_fixed(by));
        reject |= e[k] + s.max16[k] < 0;
        accept &= e[k] + s.min16[k] >= 0;
      }
      if (reject) continue;
      // Trivial accept only for blocks wholly inside the box (the box is clipped to the
      // viewport, the triangle may not be).
      const bool in_box = bx >= t.min_x && bx + kBlock - 1 <= t.max_x && by >= t.min_y &&
                          by + kBlock - 1 <= t.max_y;
      if (accept && in_box) {
        for (int sy = 0; sy < kBlock; sy += kSub) {
          for (int sx = 0; sx < kBlock; sx += kSub) out[n++] = {bx + sx, by + sy, 0xffff};
        }
        continue;
      }
      // 4x4 blocks of this 16x16 block that overlap the box.
      const int sx_first = std::max(x0 - bx, 0) / kSub * kSub;
      const int sy_first = std::max(y0 - by, 0) / kSub * kSub;
      const int sx_last = std::min(x1 - bx, kBlock - 1), sy_last = std::min(y1 - by, kBlock - 1);
      for (int sy = sy_first; sy <= sy_last; sy += kSub) {
        for (int sx = sx_first; sx <= sx_last; sx += kSub) {
          int64_t f[3];
          bool sub_reject = false, sub_accept = true;
          for (int k = 0; k < 3; ++k) {
            f[k] = e[k] + sx * s.step_x[k] + sy * s.step_y[k];
            sub_reject |= f[k] + s.max4[k] < 0;
            sub_accept &= f[k] + s.min4[k] >= 0;
          }
          if (sub_reject) continue;
          const uint16_t box = bbox_mask(t, bx + sx, by + sy);
          const uint16_t mask = sub_accept ? box : static_cast<uint16_t>(pixel_mask(f, s) & box);
          if (mask != 0) out[n++] = {bx + sx, by + sy, mask};
        }
      }
    }
  }
  return n;
}

}  // namespace candela::raster
