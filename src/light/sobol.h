// Progressive pixel samples for the global-illumination renderers: in (pixel, sample index,
// seed), out a point of [0, 1)^2. The points are the first two dimensions of the Sobol sequence
// (van der Corput in base 2, and the Pascal-matrix dimension, Kollig and Keller 2002) with
// per-pixel nested uniform (Owen) scrambling by the hash of Burley, "Practical Hash-based Owen
// Scrambling" (JCGT 2020). Every prefix of 2^k samples of a pixel is a (0, 2)-net: stratified in
// every elementary interval of area 2^-k, whatever k. So the samples of a pixel do not depend on
// how many there will be: a render of N samples in one pass and one of N samples in passes of 4
// (`--time`) use the same points, and both keep the stratification's faster convergence at edges.
#pragma once
#include <cstdint>

#include "core/rng.h"
#include "core/vec.h"

namespace candela::light {

constexpr uint32_t reverse_bits(uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
}

// Sobol dimension 1 (0-based): generator matrix = the upper-triangular Pascal matrix mod 2.
constexpr uint32_t sobol_dimension1(uint32_t i) {
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
    if (i & 1) r ^= v;
  return r;
}

// Owen scrambling of the bits of x (most significant first), seeded: Burley's hash applied in
// bit-reversed order, so each bit is flipped depending only on the bits above it.
constexpr uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  x = reverse_bits(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
}

inline Vec2 sobol_pixel_sample(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed) {
  const uint64_t h = mix64(mix64(seed ^ 0x50b01u) ^ ((uint64_t{y} << 32) | x));
  const uint32_t a = owen_scramble(reverse_bits(sample), uint32_t(h));
  const uint32_t b = owen_scramble(sobol_dimension1(sample), uint32_t(h >> 32));
  return {float(a >> 8) * 0x1p-24f, float(b >> 8) * 0x1p-24f};
}

// The random numbers of one path past its pixel position, every dimension stratified (Burley
// 2020, "shuffled scrambled Sobol"): dimension pair k of sample i is the 2D Sobol point of the
// index owen_scramble(i, seed_k), Owen-scrambled with seeds of its own. Scrambling the index
// maps every prefix of 2^m samples onto an aligned block of 2^m Sobol indices, itself a
// (0, m, 2)-net, so each pair stays stratified for any sample count, progressive passes
// included, while different pairs see the samples in unrelated orders (no correlation between
// the light sample, the BSDF sample and the next bounce). A 1D draw takes a pair's first
// coordinate. Past kStratifiedPairs pairs (deep bounces) the per-sample stream `rng` takes over;
// it also feeds what wants a plain stream (alpha-blended surfaces). Depends only on (pixel,
// sample index, seed): bit-identical for any thread count.
constexpr uint32_t kStratifiedPairs = 64;  // 16 path vertices of 4 pairs (path.cpp)

struct PathSampler {
  uint64_t key = 0;
  uint32_t index = 0;
  uint32_t pair = 0;
  SampleRng rng{0};
  static PathSampler make(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed) {
    PathSampler s;
    s.key = mix64(mix64(seed ^ 0x9a7b5u) ^ ((uint64_t{y} << 32) | x));
    s.index = sample;
    s.rng = SampleRng::make(x, y, sample, seed);
    return s;
  }
  Vec2 next2d() {
    if (pair >= kStratifiedPairs) {
      const float u = rng.next();
      return {u, rng.next()};
    }
    const uint64_t h = mix64(key ^ (uint64_t{++pair} * 0x9e3779b97f4a7c15ull));
    const uint64_t h2 = mix64(h);
    const uint32_t j = owen_scramble(index, uint32_t(h));
    const uint32_t a = owen_scramble(reverse_bits(j), uint32_t(h >> 32));
    const uint32_t b = owen_scramble(sobol_dimension1(j), uint32_t(h2));
    return {float(a >> 8) * 0x1p-24f, float(b >> 8) * 0x1p-24f};
  }
  float next1d() { return next2d().x; }
};

}  // namespace candela::light
