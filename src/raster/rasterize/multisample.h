// Stage 6b for multisampling (MSAA): which of a pixel's 2, 4 or 8 sample points a triangle
// covers. Each sample is tested with the same exact integer edge functions and the same
// top-left rule as pixel centres (triangle_setup.h), only moved by the sample's offset:
// E(X + dx, Y + dy) = E(X, Y) + a*dx + b*dy, so shared edges stay watertight per sample.
// In: a TriangleSetup and a 64x64 tile. Out: the tile's pixels with at least one covered
// sample (or a covered centre) and their sample bitmasks, rows bottom to top, left to right.
#pragma once
#include <cstdint>
#include <span>

#include "raster/rasterize/scan.h"

namespace candela::raster {

constexpr int kMaxSamples = 8;

// A sample point relative to the pixel centre, in fixed point (kSubpixelBits).
struct SampleOffset {
  int32_t dx, dy;
};

// The standard (Direct3D) patterns for 1, 2, 4 and 8 samples, y mirrored for y-up windows;
// an empty span for other counts.
std::span<const SampleOffset> sample_pattern(int samples);

struct SampleMask {
  int32_t x, y;
  uint16_t mask;  // bit s: sample s of the pattern is covered; kCentreBit: the pixel centre
};
// The pixel centre is scanned too: it drives the non-anti-aliased outputs (AOVs, depth image),
// and a sliver can cover a centre while missing every sample.
constexpr uint16_t kCentreBit = 1u << kMaxSamples;

// Writes the tile's covered pixels (room for 64 * 64) and returns how many. t must have been
// set up with a margin of one pixel (setup_triangle) so that its box holds every sample.
int scan_tile_samples(const TriangleSetup& t, int samples, int tile_x, int tile_y, SampleMask* out);

}  // namespace candela::raster
