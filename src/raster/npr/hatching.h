// Hatching by tonal art maps (Praun, Hoppe, Webb and Finkelstein 2001, "Real-time hatching"),
// generated procedurally and applied in screen space.
// The map: kTamTones stroke textures of increasing darkness, each a mip pyramid of square
// textures (kTamSize down to kTamMinSize texels, 1 paper, 0 ink). Tone t aims at ink coverage
// kTamCoverage[t]. Strokes are drawn as Praun does: for each tone, lightest first, and for each
// mip level, coarsest first, strokes are added until that level reaches the tone's coverage;
// every stroke is drawn into its level and all finer ones (one texel wide at each). So
//   nesting: every ink texel of tone t is ink in tone t + 1 (darker tones add strokes), and
//   mip consistency: every level of a tone shows about the same coverage (one stroke's worth
//   at most beyond it), so the tone does not change with the level sampled.
// Light tones are horizontal strokes; tones from kTamCrossTone on add vertical ones (cross
// hatching). Strokes come from a counter-based hash (core/rng.h): the map is the same on every
// run and machine.
// Applying it: each surface pixel (window depth < 1) takes the tone of its shaded colour
// (luminance, clamped to [0, 1]); darkness (1 - tone) * kTamTones falls between two tones (tone
// 0 being blank paper), whose texels are blended linearly: the pixel becomes that grey, pencil
// on white paper. The texture is addressed in screen space, hatch_scale pixels per texel
// (wrapping), at the mip level of that scale (log2(1 / scale), trilinear between levels).
#pragma once
#include <array>
#include <vector>

#include "raster/framebuffer.h"

namespace candela::raster::npr {

constexpr int kTamTones = 6;
constexpr int kTamSize = 128, kTamMinSize = 8;
constexpr int kTamLevels = 5;  // 128, 64, 32, 16, 8
constexpr int kTamCrossTone = 3;
constexpr std::array<float, kTamTones> kTamCoverage = {0.08f, 0.18f, 0.3f, 0.45f, 0.6f, 0.75f};

struct TonalArtMap {
  // texels[tone][level]: (kTamSize >> level)^2 values, row-major.
  std::array<std::array<std::vector<float>, kTamLevels>, kTamTones> texels;
};

TonalArtMap make_tonal_art_map();

// The mean ink coverage (1 - mean texel) of one tone's level.
float ink_coverage(const TonalArtMap& tam, int tone, int level);

// The hatched grey of a pixel of tone `tone` at screen position (x, y).
float hatch(const TonalArtMap& tam, float tone, int x, int y, float hatch_scale);

// Every surface pixel of fb replaced by its hatched grey; returns how many.
size_t apply_hatching(const TonalArtMap& tam, Framebuffer& fb, float hatch_scale);

}  // namespace candela::raster::npr
