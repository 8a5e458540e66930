// 2D drawings: an SVG file (the subset of docs/svg.md) rasterized with area coverage
// anti-aliasing (or aliased, the top-left fill rule) to 8-bit RGBA, straight alpha, sRGB.
#pragma once
#include <candela/export.h>

#include <cstdint>
#include <string>
#include <vector>

namespace candela {

struct DrawOptions {
  int width = 0, height = 0;  // 0: the drawing's size; one given, the other keeps its aspect
  bool antialias = true;
  std::string background{};  // an SVG colour ("white", "#rrggbb"); "": transparent
};

struct DrawingImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba{};  // 4 per pixel, top row first
  std::vector<std::string> warnings{};
  std::string report{};  // counts and timings, as `candela draw --stats` prints them
};

CANDELA_API DrawingImage draw_svg(const std::string& path, const DrawOptions& options = {});

}  // namespace candela
