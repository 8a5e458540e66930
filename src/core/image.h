// Plain images handed between the renderers and io/: 8-bit (already encoded) and float.
// Rows are stored top to bottom, as image files store them.
#pragma once
#include <cstdint>
#include <vector>

namespace candela {

struct Image8 {
  int width = 0, height = 0, channels = 3;  // 1 (grey), 3 (RGB) or 4 (RGBA)
  std::vector<uint8_t> pixels;              // width * height * channels, row-major, top row first
};

}  // namespace candela
