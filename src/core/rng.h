// Counter-based random numbers: a sample's numbers are a hash of (pixel, sample index, seed,
// dimension), so they do not depend on which thread renders the pixel or in which order
// (pictures are bit-identical for any thread count). The mixer is SplitMix64's finaliser
// (Steele, Lea and Flood 2014); floats take the top 24 bits, so they lie in [0, 1).
#pragma once
#include <cstdint>

namespace candela {

constexpr uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct SampleRng {
  uint64_t state;
  // Seeded only by the pixel, the sample index and the user's seed.
  static constexpr SampleRng make(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed) {
    return {mix64(mix64(mix64(seed) ^ ((uint64_t{y} << 32) | x)) ^ sample)};
  }
  constexpr float next() {
    state = mix64(state);
    return static_cast<float>(state >> 40) * 0x1p-24f;
  }
};

}  // namespace candela
