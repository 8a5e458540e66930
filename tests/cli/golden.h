// Golden-image comparison for the image tests: RMSE over all 8-bit sRGB channels, and the
// fraction of pixels where some channel differs by more than kLargeDifference.
#pragma once
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/image.h"

namespace candela::test {

constexpr int kLargeDifference = 8;

struct ImageDiff {
  double rmse = INFINITY;
  double large_fraction = 1;
};

inline ImageDiff compare(const Image8& a, const Image8& b) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return d;
  double sum = 0;
  size_t large = 0;
  const size_t pixels = size_t(a.width) * a.height;
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < a.channels; ++c) {
      const int diff =
          std::abs(int(a.pixels[p * a.channels + c]) - int(b.pixels[p * a.channels + c]));
      sum += double(diff) * diff;
      worst = std::max(worst, diff);
    }
    if (worst > kLargeDifference) ++large;
  }
  d.rmse = std::sqrt(sum / double(pixels * a.channels));
  d.large_fraction = double(large) / double(pixels);
  return d;
}

// Set CANDELA_UPDATE_GOLDEN=1 to rewrite the references instead of comparing.
inline bool updating_golden() {
  const char* v = std::getenv("CANDELA_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

}  // namespace candela::test
