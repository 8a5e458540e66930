// sRGB encoding. srgb8_from_linear uses a coarse table refined by the exact decision
// thresholds, so it is as exact as the formula and costs a few comparisons.
#include "core/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace candela {

float srgb_from_linear(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float linear_from_srgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

constexpr int kTableSize = 4096;

struct Srgb8Table {
  std::array<float, 257> threshold;  // linear value at which code k starts (k = 0..256)
  std::array<uint8_t, kTableSize + 1> guess;
  Srgb8Table() {
    threshold[0] = -INFINITY;
    for (int k = 1; k < 256; ++k)
      threshold[k] = static_cast<float>(linear_from_srgb((static_cast<float>(k) - 0.5f) / 255.0f));
    threshold[256] = INFINITY;
    int code = 0;
    for (int i = 0; i <= kTableSize; ++i) {
      const float v = static_cast<float>(i) / kTableSize;
      while (v >= threshold[code + 1]) ++code;
      guess[i] = static_cast<uint8_t>(code);
    }
  }
};

}  // namespace

const std::array<float, 256>& linear_from_srgb8_table() {
  static const std::array<float, 256> table = [] {  // immutable; thread-safe initialisation
    std::array<float, 256> t;
    for (int k = 0; k < 256; ++k) t[size_t(k)] = linear_from_srgb(static_cast<float>(k) / 255.0f);
    return t;
  }();
  return table;
}

uint8_t srgb8_from_linear(float v) {
  static const Srgb8Table table;  // immutable after first use; thread-safe initialisation
  if (!(v > 0)) return 0;         // also NaN
  if (v >= 1) return 255;
  int code = table.guess[static_cast<int>(v * kTableSize)];
  while (v >= table.threshold[code + 1]) ++code;
  while (v < table.threshold[code]) --code;
  return static_cast<uint8_t>(code);
}

}  // namespace candela
