// Bresenham's midpoint line algorithm (Bresenham 1965; the midpoint form of Pitteway 1967):
// integer endpoints in, the pixels of the line out through a callback, both endpoints lit,
// integer arithmetic only, all eight octants.
// Rule: along the major axis (|dx| >= |dy|: x) every integer coordinate from one end to the
// other lights exactly one pixel, the one nearest to the ideal line on the minor axis; a tie
// (the line passes exactly between two pixels) goes to the smaller minor coordinate, so a line
// lights the same pixels whichever end it starts from.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

namespace candela::draw2d {

struct PixelXY {
  int x = 0, y = 0;
  friend bool operator==(PixelXY, PixelXY) = default;
};

// plot(x, y) is called once per pixel, in order of increasing major coordinate.
template <class Plot>
void bresenham_line(int x0, int y0, int x1, int y1, Plot&& plot) {
  const bool steep = std::abs(y1 - y0) > std::abs(x1 - x0);
  if (steep) {  // walk along y: swap the roles of the axes
    std::swap(x0, y0);
    std::swap(x1, y1);
  }
  if (x0 > x1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const int64_t dx = int64_t{x1} - x0, ady = std::abs(int64_t{y1} - y0);
  const int step = y1 >= y0 ? 1 : -1;
  // d = 2*ady*(x - x0) - dx*(2k + 1) after k minor steps: the signed distance of the midpoint
  // between the two candidate pixels, scaled by 2*dx. Step when the line passes beyond it; on a
  // tie (d == 0) step only when stepping goes toward smaller coordinates.
  int64_t d = 2 * ady - dx;
  int y = y0;
  for (int x = x0;; ++x) {
    if (steep)
      plot(y, x);
    else
      plot(x, y);
    if (x == x1) break;
    if (d > 0 || (d == 0 && step < 0)) {
      y += step;
      d -= 2 * dx;
    }
    d += 2 * ady;
  }
}

// The pixels bresenham_line lights, in order (for tests and small tools).
std::vector<PixelXY> bresenham_pixels(int x0, int y0, int x1, int y1);

}  // namespace candela::draw2d
