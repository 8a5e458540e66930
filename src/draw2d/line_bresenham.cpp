// Collects the pixels of Bresenham's midpoint line (line_bresenham.h) into a vector.
#include "draw2d/line_bresenham.h"

namespace candela::draw2d {

std::vector<PixelXY> bresenham_pixels(int x0, int y0, int x1, int y1) {
  std::vector<PixelXY> out;
  bresenham_line(x0, y0, x1, y1, [&](int x, int y) { out.push_back({x, y}); });
  return out;
}

}  // namespace candela::draw2d
