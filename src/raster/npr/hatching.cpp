// Tonal art maps and their screen-space application (see hatching.h).
#include "raster/npr/hatching.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace candela::raster::npr {
namespace {

constexpr uint64_t kTamSeed = 0x7a3f00d;
// Stroke lengths as fractions of the texture's side: long enough to read as strokes, short
// enough to vary.
constexpr float kStrokeMin = 0.3f, kStrokeMax = 0.7f;
// A level that cannot reach its coverage (all rows taken) stops after this many strokes.
constexpr int kMaxStrokesPerLevel = 4096;

struct Stroke {
  float u, v, length;  // start and length, in [0, 1) of the texture (wrapping)
  bool vertical;
};

int level_size(int level) {
  return kTamSize >> level;
}

// One texel wide at the level's own resolution, so that a stroke darkens every level alike.
// Returns how many texels it turned from paper to ink.
size_t draw_stroke(std::vector<float>& tex, int size, const Stroke& s) {
  const int n = std::max(1, static_cast<int>(std::lround(s.length * float(size))));
  const int u0 = static_cast<int>(s.u * float(size)), v0 = static_cast<int>(s.v * float(size));
  size_t inked = 0;
  for (int k = 0; k < n; ++k) {
    const int x = s.vertical ? u0 : (u0 + k) % size;
    const int y = s.vertical ? (v0 + k) % size : v0;
    float& t = tex[size_t(y) * size_t(size) + size_t(x)];
    inked += t != 0;
    t = 0;
  }
  return inked;
}

float coverage(const std::vector<float>& tex) {
  double paper = 0;
  for (float t : tex) paper += t;
  return 1.0f - static_cast<float>(paper / double(tex.size()));
}

float texel(const TonalArtMap& tam, int tone, int level, float u, float v) {
  const int size = level_size(level);
  const auto wrap = [size](float c) {
    const int i = static_cast<int>(std::floor(c)) % size;
    return i < 0 ? i + size : i;
  };
  return tam.texels[size_t(tone)][size_t(level)][size_t(wrap(v)) * size_t(size) + size_t(wrap(u))];
}

}  // namespace

TonalArtMap make_tonal_art_map() {
  TonalArtMap tam;
  SampleRng rng{mix64(kTamSeed)};
  for (int tone = 0; tone < kTamTones; ++tone) {
    auto& levels = tam.texels[size_t(tone)];
    for (int level = 0; level < kTamLevels; ++level) {
      const size_t n = size_t(level_size(level)) * size_t(level_size(level));
      levels[size_t(level)] =
          tone == 0 ? std::vector<float>(n, 1.0f) : tam.texels[size_t(tone - 1)][size_t(level)];
    }
    // Ink texels per level, kept as strokes are drawn (the texels are 0 or 1).
    std::array<size_t, kTamLevels> ink{};
    for (int level = 0; level < kTamLevels; ++level)
      ink[size_t(level)] = static_cast<size_t>(
          std::lround(coverage(levels[size_t(level)]) * double(levels[size_t(level)].size())));
    for (int level = kTamLevels - 1; level >= 0; --level) {  // coarsest first
      const double texels = double(levels[size_t(level)].size());
      for (int k = 0; k < kMaxStrokesPerLevel &&
                      double(ink[size_t(level)]) < double(kTamCoverage[size_t(tone)]) * texels;
           ++k) {
        const bool vertical = tone >= kTamCrossTone && (k % 2 == 1);
        const Stroke s{rng.next(), rng.next(), kStrokeMin + (kStrokeMax - kStrokeMin) * rng.next(),
                       vertical};
        for (int finer = level; finer >= 0; --finer)
          ink[size_t(finer)] += draw_stroke(levels[size_t(finer)], level_size(finer), s);
      }
    }
  }
  return tam;
}

float ink_coverage(const TonalArtMap& tam, int tone, int level) {
  return coverage(tam.texels[size_t(tone)][size_t(level)]);
}

float hatch(const TonalArtMap& tam, float tone, int x, int y, float hatch_scale) {
  const float darkness = (1.0f - std::clamp(tone, 0.0f, 1.0f)) * kTamTones;
  const int t0 = std::min(static_cast<int>(darkness), kTamTones);
  const float ft = darkness - float(t0);
  const float lod = std::clamp(std::log2(1.0f / hatch_scale), 0.0f, float(kTamLevels - 1));
  const int l0 = static_cast<int>(lod), l1 = std::min(l0 + 1, kTamLevels - 1);
  const float fl = lod - float(l0);
  // Tone 0 of the blend is blank paper; map tone k (1 .. kTamTones) is texels[k - 1].
  const auto at = [&](int t, int level) {
    if (t == 0) return 1.0f;
    const float per_texel = 1.0f / (hatch_scale * float(1 << level));
    return texel(tam, t - 1, level, (float(x) + 0.5f) * per_texel, (float(y) + 0.5f) * per_texel);
  };
  const auto level_value = [&](int level) {
    const float a = at(t0, level);
    return t0 == kTamTones ? a : a + (at(t0 + 1, level) - a) * ft;
  };
  const float v0 = level_value(l0);
  return l1 == l0 ? v0 : v0 + (level_value(l1) - v0) * fl;
}

size_t apply_hatching(const TonalArtMap& tam, Framebuffer& fb, float hatch_scale) {
  size_t n = 0;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const size_t i = fb.index(x, y);
      if (!(fb.depth[i] < 1)) continue;
      const float tone = 0.2126f * fb.r[i] + 0.7152f * fb.g[i] + 0.0722f * fb.b[i];
      const float g = hatch(tam, tone, x, y, hatch_scale);
      fb.r[i] = g, fb.g[i] = g, fb.b[i] = g;
      ++n;
    }
  return n;
}

}  // namespace candela::raster::npr
