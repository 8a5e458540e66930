// Stack-based flood fill (see flood_fill.h): recolour on push, so a cell is never queued twice.
#include "draw2d/flood_fill.h"

namespace candela::draw2d {

size_t flood_fill(Grid32& g, int sx, int sy, uint32_t new_value, Connectivity connectivity) {
  if (sx < 0 || sy < 0 || sx >= g.width || sy >= g.height) return 0;
  const uint32_t old_value = g.at(sx, sy);
  if (old_value == new_value) return 0;
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int neighbours = connectivity == Connectivity::Four ? 4 : 8;
  std::vector<uint32_t> stack;  // cell indices
  g.at(sx, sy) = new_value;
  stack.push_back(uint32_t(sy) * uint32_t(g.width) + uint32_t(sx));
  size_t filled = 1;
  while (!stack.empty()) {
    const uint32_t c = stack.back();
    stack.pop_back();
    const int x = int(c % uint32_t(g.width)), y = int(c / uint32_t(g.width));
    for (int k = 0; k < neighbours; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height || g.at(nx, ny) != old_value)
        continue;
      g.at(nx, ny) = new_value;
      stack.push_back(uint32_t(ny) * uint32_t(g.width) + uint32_t(nx));
      ++filled;
    }
  }
  return filled;
}

}  // namespace candela::draw2d
