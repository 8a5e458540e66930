// The walk of scan.h over one tile, written once and compiled twice: scan.cpp includes this file
// inside namespace candela::raster for the scalar twin, and scan-inl.h inside each Highway
// target's namespace, so that the walk is compiled with the target's instructions and inlines
// its vector leaf (a template defined outside a target's region would not). No include guard,
// no namespace of its own: the includer opens one (after including scan_steps.h).
// walk_tile calls visit(x, y, mask) for each 4x4 block with a non-zero mask in the documented
// order; leaf(e) gives a partially covered block's mask from its edge values (pixel_mask, or a
// SIMD kernel that must agree with it bit for bit).
template <class Leaf, class Visit>
inline void walk_tile(const TriangleSetup& t, const EdgeSteps& s, int tile_x, int tile_y,
                      Leaf&& leaf, Visit&& visit) {
  // The part of the tile inside the bounding box.
  const int x0 = std::max(tile_x, t.min_x), x1 = std::min(tile_x + kTileSize - 1, t.max_x);
  const int y0 = std::max(tile_y, t.min_y), y1 = std::min(tile_y + kTileSize - 1, t.max_y);
  if (x0 > x1 || y0 > y1) return;
  // 16x16 blocks of the tile that overlap [x0, x1] x [y0, y1], aligned to the tile origin.
  const int bx_first = tile_x + ((x0 - tile_x) / kScanBlock) * kScanBlock;
  const int by_first = tile_y + ((y0 - tile_y) / kScanBlock) * kScanBlock;
  for (int by = by_first; by <= y1; by += kScanBlock) {
    for (int bx = bx_first; bx <= x1; bx += kScanBlock) {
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
      const bool in_box = bx >= t.min_x && bx + kScanBlock - 1 <= t.max_x && by >= t.min_y &&
                          by + kScanBlock - 1 <= t.max_y;
      if (accept && in_box) {
        for (int sy = 0; sy < kScanBlock; sy += kScanSub)
          for (int sx = 0; sx < kScanBlock; sx += kScanSub)
            visit(bx + sx, by + sy, uint16_t{0xffff});
        continue;
      }
      // 4x4 blocks of this 16x16 block that overlap the box.
      const int sx_first = std::max(x0 - bx, 0) / kScanSub * kScanSub;
      const int sy_first = std::max(y0 - by, 0) / kScanSub * kScanSub;
      const int sx_last = std::min(x1 - bx, kScanBlock - 1),
                sy_last = std::min(y1 - by, kScanBlock - 1);
      for (int sy = sy_first; sy <= sy_last; sy += kScanSub) {
        for (int sx = sx_first; sx <= sx_last; sx += kScanSub) {
          int64_t f[3];
          bool sub_reject = false, sub_accept = true;
          for (int k = 0; k < 3; ++k) {
            f[k] = e[k] + sx * s.step_x[k] + sy * s.step_y[k];
            sub_reject |= f[k] + s.max4[k] < 0;
            sub_accept &= f[k] + s.min4[k] >= 0;
          }
          if (sub_reject) continue;
          const uint16_t box = bbox_mask(t, bx + sx, by + sy);
          const uint16_t mask = sub_accept ? box : static_cast<uint16_t>(leaf(f) & box);
          if (mask != 0) visit(bx + sx, by + sy, mask);
        }
      }
    }
  }
}
