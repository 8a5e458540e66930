// The tiled walk's leaf (scan_steps.h) vectorised: the 16 pixels of a 4x4 block tested against
// the three edges at once in 32-bit lanes. Included once per Highway target (the "-inl.h"
// convention: the guard toggles with HWY_TARGET_TOGGLE) by the files that compile kernels.
// Exactness: E(pixel) = E(corner) + off, off = step_x * column + step_y * row. When every edge has
// |step_x| + |step_y| <= 2^29 (edges shorter than about 8000 pixels in x + y), |off| < 2^31 and
// E(pixel) >= 0  <=>  off >= -E(corner), with -E(corner) clamped to the int32 range (a value
// beyond it decides the same for every off). So the mask equals pixel_mask's bit for bit;
// longer edges take pixel_mask itself.
#if defined(CANDELA_RASTER_RASTERIZE_SCAN_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANDELA_RASTER_RASTERIZE_SCAN_INL_H_
#undef CANDELA_RASTER_RASTERIZE_SCAN_INL_H_
#else
#define CANDELA_RASTER_RASTERIZE_SCAN_INL_H_
#endif

#include <hwy/highway.h>

#include <limits>

#include "raster/rasterize/scan_steps.h"

HWY_BEFORE_NAMESPACE();
namespace candela::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#include "raster/rasterize/scan_walk-inl.h"  // walk_tile, compiled for this target

// Per triangle: the edges' offsets from a block's lower-left centre to each of its 16 pixels.
struct LeafCoverage {
  bool narrow = false;  // offsets fit 32-bit lanes (see above)
  alignas(64) int32_t offset[3][16];
};

inline void init_leaf(const EdgeSteps& s, LeafCoverage& leaf) {
  constexpr int64_t kLimit = int64_t{1} << 29;
  leaf.narrow = true;
  for (int k = 0; k < 3; ++k)
    leaf.narrow &= (s.step_x[k] < 0 ? -s.step_x[k] : s.step_x[k]) +
                       (s.step_y[k] < 0 ? -s.step_y[k] : s.step_y[k]) <=
                   kLimit;
  if (!leaf.narrow) return;
  for (int k = 0; k < 3; ++k)
    for (int p = 0; p < 16; ++p)
      leaf.offset[k][p] = static_cast<int32_t>(s.step_x[k] * (p & 3) + s.step_y[k] * (p >> 2));
}

// The mask of the block with edge values e at its lower-left centre.
HWY_INLINE uint16_t leaf_mask(const LeafCoverage& leaf, const EdgeSteps& s, const int64_t e[3]) {
  if (!leaf.narrow) return pixel_mask(e, s);
  const hn::CappedTag<int32_t, 16> d;
  const size_t n = hn::Lanes(d);
  const auto threshold = [&](int k) {
    constexpr int64_t lo = std::numeric_limits<int32_t>::min();
    constexpr int64_t hi = std::numeric_limits<int32_t>::max();
    return hn::Set(d, static_cast<int32_t>(std::clamp<int64_t>(-e[k], lo, hi)));
  };
  const auto t0 = threshold(0), t1 = threshold(1), t2 = threshold(2);
  const unsigned lanes = (1u << n) - 1u;
  unsigned mask = 0;
  for (size_t g = 0; g < 16; g += n) {
    // Outside some edge: off < -E(corner) (integer lanes have no >= here).
    const auto out = hn::Or(hn::Or(hn::Lt(hn::LoadU(d, leaf.offset[0] + g), t0),
                                   hn::Lt(hn::LoadU(d, leaf.offset[1] + g), t1)),
                            hn::Lt(hn::LoadU(d, leaf.offset[2] + g), t2));
    uint8_t bits[8] = {};
    hn::StoreMaskBits(d, out, bits);
    mask |= (~(unsigned{bits[0]} | unsigned{bits[1]} << 8) & lanes) << g;
  }
  return static_cast<uint16_t>(mask);
}

// scan.h's walk with the vector leaf: visit(x, y, mask) per covered block, in order.
template <class Visit>
HWY_INLINE void scan_tile_simd(const TriangleSetup& t, int tile_x, int tile_y, Visit&& visit) {
  const EdgeSteps s = make_steps(t);
  LeafCoverage leaf;
  init_leaf(s, leaf);
  walk_tile(
      t, s, tile_x, tile_y, [&](const int64_t e[3]) { return leaf_mask(leaf, s, e); }, visit);
}

}  // namespace candela::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // CANDELA_RASTER_RASTERIZE_SCAN_INL_H_
