// IEEE 754 binary16 ("half") conversions for compact HDR storage (textures): float to half
// rounds to nearest, ties to even (values at or beyond 65520 in magnitude become infinity, NaN
// stays NaN), half to float is exact. Plain bit manipulation, so every compiler and CPU gives
// the same bits (no _Float16, no F16C needed).
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>

namespace candela {

inline float float_from_half(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000u) << 16;
  const uint32_t exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
  if (exponent == 0) {  // zero and subnormals: mantissa x 2^-24, exact in float
    const float v = float(mantissa) * 0x1p-24f;
    return sign ? -v : v;
  }
  if (exponent == 31) return std::bit_cast<float>(sign | 0x7f800000u | (mantissa << 13));
  return std::bit_cast<float>(sign | ((exponent + 112) << 23) | (mantissa << 13));
}

inline uint16_t half_from_float(float f) {
  const uint32_t x = std::bit_cast<uint32_t>(f);
  const uint32_t sign = (x >> 16) & 0x8000u, ax = x & 0x7fffffffu;
  if (ax > 0x7f800000u) return uint16_t(sign | 0x7e00u);   // NaN (quiet)
  if (ax >= 0x477ff000u) return uint16_t(sign | 0x7c00u);  // >= 65520: infinity (and inf)
  if (ax < 0x38800000u) {  // below 2^-14: a multiple of 2^-24, rounded to nearest even
    const float v = std::bit_cast<float>(ax) * 0x1p24f;   // exact (a power of two), < 1024
    return uint16_t(sign | uint32_t(std::nearbyint(v)));  // 1024 is the smallest normal
  }
  uint32_t h = (((ax >> 23) - 112) << 10) | ((ax >> 13) & 0x3ffu);
  const uint32_t rest = ax & 0x1fffu;                        // the 13 bits dropped
  if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;  // a carry moves into the exponent
  return uint16_t(sign | h);
}

}  // namespace candela
