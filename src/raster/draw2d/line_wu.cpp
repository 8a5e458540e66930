// Xiaolin Wu's line (see line_wu.h), following the formulation of Wu 1991 with pixel centres at
// half-integers: the line's minor coordinate at a column centre, minus 1/2, gives the upper
// pixel by floor and the split by the fractional part.
#include "raster/draw2d/line_wu.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/draw2d/line_clip.h"

namespace candela::raster::draw2d {

void wu_line(Vec2d a, Vec2d b, const PixelRect& clip,
             const std::function<void(int, int, float)>& plot) {
  if (clip.empty()) return;
  const ClipRect guard{clip.x0 - 2.0, clip.y0 - 2.0, clip.x1 + 2.0, clip.y1 + 2.0};
  if (!clip_line_liang_barsky(a, b, guard)) return;
  const bool steep = std::fabs(b.y - a.y) > std::fabs(b.x - a.x);
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  if (a.x > b.x) std::swap(a, b);
  const double dx = b.x - a.x;
  if (dx <= 0) return;
  const double gradient = (b.y - a.y) / dx;
  auto put = [&](int major, int minor, double c) {
    const int x = steep ? minor : major, y = steep ? major : minor;
    if (c > 0 && x >= clip.x0 && x < clip.x1 && y >= clip.y0 && y < clip.y1)
      plot(x, y, static_cast<float>(c));
  };
  // Columns whose extent [i, i+1) overlaps [a.x, b.x]; weight = the overlap length.
  const int i0 = static_cast<int>(std::floor(a.x)), i1 = static_cast<int>(std::floor(b.x));
  const int lo = steep ? clip.y0 : clip.x0, hi = steep ? clip.y1 : clip.x1;
  for (int i = std::max(i0, lo - 1); i <= std::min(i1, hi); ++i) {
    const double left = std::fmax(a.x, double(i)), right = std::fmin(b.x, double(i) + 1);
    const double weight = right - left;
    if (weight <= 0) continue;
    const double y = a.y + ((left + right) * 0.5 - a.x) * gradient - 0.5;
    const double fy = std::floor(y), frac = y - fy;
    const int j = static_cast<int>(fy);
    put(i, j, (1 - frac) * weight);
    put(i, j + 1, frac * weight);
  }
}

}  // namespace candela::raster::draw2d
