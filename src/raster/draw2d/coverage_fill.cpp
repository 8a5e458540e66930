// Area-coverage fill (see coverage_fill.h): sub-scanline sampling in y, exact intervals in x.
#include "raster/draw2d/coverage_fill.h"

#include <algorithm>
#include <cmath>

#include "raster/draw2d/polygon_clip.h"

namespace candela::raster::draw2d {

size_t coverage_fill(const Polygon& polygon, FillRule rule, const PixelRect& clip,
                     CoverageScratch& s, const CoverageRowFn& row) {
  size_t dropped = 0;
  if (clip.empty()) return 0;
  const ClipRect guard{clip.x0 - 2.0, clip.y0 - 2.0, clip.x1 + 2.0, clip.y1 + 2.0};
  const ClipRect keep{clip.x0 - kFillKeepMargin, clip.y0 - kFillKeepMargin, clip.x1 + kFillKeepMargin,
                      clip.y1 + kFillKeepMargin};
  const Polygon rings = clip_rings_rect(polygon, guard, keep, &dropped);
  s.edges.clear();
  double y_min = 1e300, y_max = -1e300;
  for (const Ring& ring : rings) {
    for (size_t k = 0, n = ring.size(); k < n; ++k) {
      Vec2d a = ring[k], b = ring[(k + 1) % n];
      if (a.y == b.y) continue;
      int dir = 1;
      if (a.y > b.y) {
        std::swap(a, b);
        dir = -1;
      }
      s.edges.push_back({a.x, a.y, (b.x - a.x) / (b.y - a.y), b.y, dir});
      y_min = std::min(y_min, a.y);
      y_max = std::max(y_max, b.y);
    }
  }
  if (s.edges.empty()) return dropped;
  std::sort(s.edges.begin(), s.edges.end(),
            [](const CoverageScratch::Edge& a, const CoverageScratch::Edge& b) { return a.y0 < b.y0; });
  const int width = clip.x1 - clip.x0;
  s.area.assign(size_t(width) + 2, 0.0f);
  s.delta.assign(size_t(width) + 2, 0.0f);
  s.coverage.resize(size_t(width) + 2);
  s.active.clear();
  const int j0 = std::max(clip.y0, static_cast<int>(std::floor(y_min)));
  const int j1 = std::min(clip.y1, static_cast<int>(std::ceil(y_max)));
  const double x_lo = clip.x0, x_hi = clip.x1;
  constexpr float kWeight = 1.0f / kCoverageSubScanlines;
  size_t next = 0;
  for (int j = j0; j < j1; ++j) {
    int touched_lo = width, touched_hi = -1;  // pixel range (relative to clip.x0) written
    for (int sub = 0; sub < kCoverageSubScanlines; ++sub) {
      const double y = j + (sub + 0.5) / kCoverageSubScanlines;
      while (next < s.edges.size() && s.edges[next].y0 <= y) s.active.push_back(uint32_t(next++));
      std::erase_if(s.active, [&](uint32_t k) { return s.edges[k].y1 <= y; });
      s.crossings.clear();
      for (uint32_t k : s.active) {
        const auto& e = s.edges[k];
        if (e.y0 > y) continue;  // (sorted by y0, so only when several start within this row)
        s.crossings.push_back({e.x0 + (y - e.y0) * e.slope, e.dir});
      }
      if (s.crossings.size() < 2) continue;
      std::sort(s.crossings.begin(), s.crossings.end(),
                [](const CoverageScratch::Crossing& a, const CoverageScratch::Crossing& b) { return a.x < b.x; });
      int winding = 0;
      bool inside = false;
      double start = 0;
      for (const auto& c : s.crossings) {
        winding += c.dir;
        const bool now = rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;
        if (now == inside) continue;
        inside = now;
        if (now) {
          start = c.x;
          continue;
        }
        const double xa = std::clamp(start, x_lo, x_hi) - x_lo, xb = std::clamp(c.x, x_lo, x_hi) - x_lo;
        if (!(xb > xa)) continue;
        const int ia = static_cast<int>(xa), ib = std::min(static_cast<int>(xb), width - 1);
        touched_lo = std::min(touched_lo, ia);
        touched_hi = std::max(touched_hi, ib);
        if (ia == ib) {
          s.area[ia] += static_cast<float>(xb - xa) * kWeight;
          continue;
        }
        s.area[ia] += static_cast<float>(ia + 1 - xa) * kWeight;
        s.delta[ia + 1] += kWeight;
        s.delta[ib] -= kWeight;
        s.area[ib] += static_cast<float>(xb - ib) * kWeight;
      }
    }
    if (touched_hi < touched_lo) continue;
    float run = 0;
    for (int i = touched_lo; i <= touched_hi; ++i) {
      run += s.delta[i];
      s.coverage[i - touched_lo] = std::clamp(s.area[i] + run, 0.0f, 1.0f);
      s.area[i] = 0;
      s.delta[i] = 0;
    }
    s.delta[touched_hi + 1] = 0;
    row(j, clip.x0 + touched_lo, clip.x0 + touched_hi + 1, s.coverage.data());
  }
  return dropped;
}

}  // namespace candela::raster::draw2d
