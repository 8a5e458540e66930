// Sub-pixel fixed point for window coordinates: the one place the snapping rule lives, and the
// exact integer division the rasterizers use to turn edge functions into pixel bounds.
// 8 fractional bits, as llvmpipe: a vertex moves by at most 1/512 pixel when snapped, and edge
// functions over images up to kMaxImageSize pixels stay exact in 64-bit integers.
#pragma once
#include <cmath>
#include <cstdint>

namespace candela {

constexpr int kSubpixelBits = 8;
constexpr int32_t kSubpixelOne = 1 << kSubpixelBits;
constexpr int32_t kSubpixelHalf = kSubpixelOne / 2;
// Largest image side. Snapped coordinates fit in 24 bits (with margin for clipping round-off),
// edge-function products in 48 bits.
constexpr int kMaxImageSize = 16384;

// Round to nearest, ties to even: the snapping rule of llvmpipe (lrint in the default rounding
// mode) and Direct3D, so a vertex exactly half-way between two sub-pixel positions lands where
// theirs does. Written out instead of std::nearbyint so that it does not depend on the
// floating-point environment. v * 256 and v - floor(v) are exact in double, so the only rounding
// is the one chosen here. The caller guarantees |v| is within the clipped viewport plus
// round-off, so the result fits comfortably in int32.
inline int32_t snap_to_fixed(double v) {
  const double s = v * kSubpixelOne;
  const double f = std::floor(s);
  const double frac = s - f;
  const bool up = frac > 0.5 || (frac == 0.5 && std::fmod(f, 2.0) != 0);
  return static_cast<int32_t>(up ? f + 1 : f);
}
// Centre of pixel i (pixel centres at half-integers) in fixed point.
constexpr int64_t pixel_center_fixed(int i) {
  return int64_t{i} * kSubpixelOne + kSubpixelHalf;
}

// Floor and ceiling of n / d for d > 0, correct for negative n (C++ division truncates toward
// zero): pixel bounds from edge functions and extents in fixed point.
constexpr int64_t floor_div(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
constexpr int64_t ceil_div(int64_t n, int64_t d) {
  return -floor_div(-n, d);
}

}  // namespace candela
