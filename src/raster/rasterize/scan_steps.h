// The per-triangle constants and exact integer pieces of the tiled walk (scan.h), shared by the
// scalar rasterizer and its SIMD twin so that both reject, accept and mask by the same numbers.
// E is linear, so over a block of n x n pixel centres its maximum and minimum sit at the
// corners picked by the signs of a and b: max < 0 for some edge rejects the block, min >= 0 for
// every edge accepts it. All values are exact int64 (fixed.h).
#pragma once
#include <algorithm>
#include <cstdint>

#include "core/fixed.h"
#include "raster/rasterize/scan.h"

namespace candela::raster {

constexpr int kScanBlock = 16;  // middle level of the walk
constexpr int kScanSub = 4;     // leaf level, one BlockMask

// The pixel steps of each edge and the corner offsets of a block of n x n pixel centres (n - 1
// steps from its lower-left centre).
struct EdgeSteps {
  int64_t step_x[3], step_y[3];
  int64_t max16[3], min16[3], max4[3], min4[3];
};

inline EdgeSteps make_steps(const TriangleSetup& t) {
  EdgeSteps s;
  for (int k = 0; k < 3; ++k) {
    const int64_t sx = t.edge[k].a * kSubpixelOne, sy = t.edge[k].b * kSubpixelOne;
    s.step_x[k] = sx;
    s.step_y[k] = sy;
    const int64_t hi = std::max<int64_t>(sx, 0) + std::max<int64_t>(sy, 0);
    const int64_t lo = std::min<int64_t>(sx, 0) + std::min<int64_t>(sy, 0);
    s.max16[k] = hi * (kScanBlock - 1);
    s.min16[k] = lo * (kScanBlock - 1);
    s.max4[k] = hi * (kScanSub - 1);
    s.min4[k] = lo * (kScanSub - 1);
  }
  return s;
}

// Bits of the 4x4 block at (bx, by) whose pixels lie inside t's bounding box. The block is
// known to overlap the box.
inline uint16_t bbox_mask(const TriangleSetup& t, int bx, int by) {
  const int c_lo = std::max(t.min_x - bx, 0), c_hi = std::min(t.max_x - bx, kScanSub - 1);
  const int r_lo = std::max(t.min_y - by, 0), r_hi = std::min(t.max_y - by, kScanSub - 1);
  const unsigned cols = ((2u << c_hi) - 1u) & ~((1u << c_lo) - 1u);  // bits c_lo..c_hi
  const unsigned rows = ((2u << (4 * r_hi + 3)) - 1u) & ~((1u << (4 * r_lo)) - 1u);
  return static_cast<uint16_t>(cols * 0x1111u & rows);
}

// Coverage of the 16 pixels from the edge values e at the block's lower-left centre, one pixel
// at a time.
inline uint16_t pixel_mask(const int64_t e[3], const EdgeSteps& s) {
  unsigned mask = 0;
  int64_t r0 = e[0], r1 = e[1], r2 = e[2];
  for (int r = 0; r < kScanSub; ++r) {
    int64_t e0 = r0, e1 = r1, e2 = r2;
    for (int c = 0; c < kScanSub; ++c) {
      // Sign bit of the OR is set when any edge is negative.
      const unsigned outside = static_cast<unsigned>(static_cast<uint64_t>(e0 | e1 | e2) >> 63);
      mask |= (outside ^ 1u) << (r * kScanSub + c);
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

}  // namespace candela::raster
