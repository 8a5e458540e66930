// Stratified, jittered pixel samples with a box or tent filter (see pixel_samples.h).
#include "trace/pixel_samples.h"

#include <cmath>

#include "core/rng.h"

namespace candela::trace {

float sample_tent(float u) {
  // CDF of the tent on [-1, 0] is (1 + x)^2 / 2; mirror for the right half.
  if (u < 0.5f) return std::sqrt(2 * u) - 1;
  return 1 - std::sqrt(2 - 2 * u);
}

Vec2 pixel_sample_offset(uint32_t x, uint32_t y, uint32_t sample, uint32_t samples, uint64_t seed,
                         PixelFilter filter) {
  if (samples <= 1) return {0, 0};
  const uint32_t gx = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(samples))));
  const uint32_t gy = (samples + gx - 1) / gx;
  SampleRng rng = SampleRng::make(x, y, sample, seed);
  const float jx = rng.next(), jy = rng.next();
  const float ux = (static_cast<float>(sample % gx) + jx) / static_cast<float>(gx);
  const float uy = (static_cast<float>(sample / gx) + jy) / static_cast<float>(gy);
  if (filter == PixelFilter::Tent) return {sample_tent(ux), sample_tent(uy)};
  return {ux - 0.5f, uy - 0.5f};
}

}  // namespace candela::trace
