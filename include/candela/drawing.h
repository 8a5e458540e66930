// 2D drawings: an SVG file (the subset of docs/svg.md) rasterized with area coverage
// anti-aliasing (or aliased, the top-left fill rule) to 8-bit RGBA, straight alpha, sRGB.
// Colours are composited in sRGB as SVG specifies (color-interpolation: sRGB; librsvg and
// browsers do the same), or in linear light on request.
#pragma once
#include <candela/export.h>
#include <candela/limits.h>

#include <cstdint>
#include <string>
#include <vector>

namespace candela {

// The space translucent paint and anti-aliased edges are composited in: Srgb (the SVG
// specification's default), or Linear light (gamma-correct: a half-covered white pixel on black
// is sRGB 188, not 128).
enum class DrawBlending : uint8_t { Srgb, Linear };

struct DrawOptions {
  int width = 0, height = 0;  // 0: the drawing's size; one given, the other keeps its aspect
  bool antialias = true;
  DrawBlending blending = DrawBlending::Srgb;
  std::string background{};  // an SVG colour ("white", "#rrggbb"); "": transparent
  // The memory the document and the canvas may take (docs/limits.md), refused before it is
  // allocated.
  uint64_t max_memory_bytes = LoadLimits{}.max_memory_bytes;
};

struct DrawingImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba{};  // 4 per pixel, top row first
  std::vector<std::string> warnings{};
  std::string report{};  // counts and timings, as `candela draw --stats` prints them
};

// Whether text is an SVG colour draw_svg takes as a background (#rgb, #rrggbb, rgb(r, g, b),
// a colour name).
CANDELA_API bool is_svg_color(const std::string& text);

CANDELA_API DrawingImage draw_svg(const std::string& path, const DrawOptions& options = {});

}  // namespace candela
