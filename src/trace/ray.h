// Rays and the floating-point error bounds the tracer's robustness rules use.
// A Ray is o + t d for 0 < t < t_max; d need not be unit length (instancing keeps t the same in
// world and object space by not renormalising the transformed direction). There is no t_min:
// secondary rays start from origins offset past the hit point's error bound (ray_offset.h).
#pragma once
#include <bit>
#include <cstdint>
#include <limits>

#include "core/vec.h"

namespace candela::trace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr uint32_t kNoHit = UINT32_MAX;

struct Ray {
  Vec3 o;
  Vec3 d;
  float t_max = kInfinity;
};

// gamma(n) = n u / (1 - n u), u = 2^-24: the bound on the relative error of n rounded float
// operations (Higham; pbrt-v3 section 3.9).
constexpr float gamma(int n) {
  constexpr float u = std::numeric_limits<float>::epsilon() * 0.5f;
  return (n * u) / (1 - n * u);
}

// std::nextafter(x, +inf) without the call into libm (it sits in the hit loops): the next float
// above x; +inf and NaN stay as they are.
inline float next_float_up(float x) {
  if (!(x < std::numeric_limits<float>::infinity())) return x;
  if (x == 0) return std::numeric_limits<float>::denorm_min();  // from +0 and -0
  const uint32_t b = std::bit_cast<uint32_t>(x);
  return std::bit_cast<float>(x > 0 ? b + 1 : b - 1);
}

// std::nextafter(x, -inf) likewise.
inline float next_float_down(float x) {
  return -next_float_up(-x);
}

inline Vec3 abs(Vec3 v) {
  return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)};
}

}  // namespace candela::trace
