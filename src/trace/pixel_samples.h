// Sample positions inside a pixel: in (pixel index, sample index, seed), out an offset from the
// pixel centre in pixels. One sample: the centre itself (so one ray per pixel hits the points
// the rasterizer samples). N samples: stratified on a gx x gy grid (gx = ceil(sqrt N),
// gy = ceil(N / gx)), jittered in each stratum, then warped by the filter: box keeps the
// offset in [-1/2, 1/2)^2; tent warps it to the tent (1 - |x|) on [-1, 1] per axis by
// inverting its CDF (filter importance sampling, pbrt-v4 section 8.8), so every sample weighs 1.
#pragma once
#include <cstdint>

#include "core/vec.h"

namespace candela::trace {

enum class PixelFilter : uint8_t { Box, Tent };

Vec2 pixel_sample_offset(uint32_t x, uint32_t y, uint32_t sample, uint32_t samples, uint64_t seed,
                         PixelFilter filter);

// The tent warp of one coordinate: u in [0, 1) to x in [-1, 1] with density 1 - |x|.
float sample_tent(float u);

}  // namespace candela::trace
