// Rounding, ordered (Bayer) and Floyd-Steinberg quantisation (see dither.h).
#include "color/dither.h"

#include <algorithm>
#include <cmath>

namespace candela::color {
namespace {

// Bayer's recursive index matrix, entry (x, y) of the 8x8 one, in 0..63.
int bayer8(int x, int y) {
  int v = 0;
  for (int bit = 0; bit < 3; ++bit) {
    const int xb = (x >> bit) & 1, yb = (y >> bit) & 1;
    v |= ((xb ^ yb) << (2 * (2 - bit) + 1)) | (yb << (2 * (2 - bit)));
  }
  return v;
}

uint8_t to_code(float v) {
  return static_cast<uint8_t>(std::clamp(v, 0.0f, 255.0f));
}

}  // namespace

std::vector<uint8_t> quantize8(const std::vector<float>& in, int width, int height, int channels,
                               Dither dither) {
  std::vector<uint8_t> out(in.size());
  const size_t n = in.size();
  if (dither == Dither::Round) {
    for (size_t i = 0; i < n; ++i)
      out[i] = to_code(std::floor(std::clamp(in[i], 0.0f, 1.0f) * 255 + 0.5f));
    return out;
  }
  if (dither == Dither::Ordered) {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const float t = (static_cast<float>(bayer8(x & 7, y & 7)) + 0.5f) / 64;
        for (int c = 0; c < channels; ++c) {
          const size_t i = (size_t(y) * width + x) * channels + c;
          out[i] = to_code(std::floor(std::clamp(in[i], 0.0f, 1.0f) * 255 + t));
        }
      }
    return out;
  }
  std::vector<float> cur(size_t(width + 2) * channels, 0), next(size_t(width + 2) * channels, 0);
  for (int y = 0; y < height; ++y) {
    std::fill(next.begin(), next.end(), 0.0f);
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const size_t i = (size_t(y) * width + x) * channels + c;
        const size_t e = size_t(x + 1) * channels + c;
        const float want = std::clamp(in[i], 0.0f, 1.0f) * 255 + cur[e];
        const float q = std::clamp(std::floor(want + 0.5f), 0.0f, 255.0f);
        out[i] = static_cast<uint8_t>(q);
        const float err = want - q;
        cur[e + channels] += err * (7.0f / 16);
        next[e - channels] += err * (3.0f / 16);
        next[e] += err * (5.0f / 16);
        next[e + channels] += err * (1.0f / 16);
      }
    std::swap(cur, next);
  }
  return out;
}

bool parse_dither(const std::string& name, Dither& out) {
  if (name == "none" || name == "round")
    out = Dither::Round;
  else if (name == "ordered" || name == "bayer")
    out = Dither::Ordered;
  else if (name == "floyd-steinberg" || name == "fs")
    out = Dither::FloydSteinberg;
  else
    return false;
  return true;
}

}  // namespace candela::color
