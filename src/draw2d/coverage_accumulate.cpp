// Signed-area accumulation over cells, one pixel row at a time (see coverage_accumulate.h).
#include "draw2d/coverage_accumulate.h"

#include <algorithm>
#include <cmath>

namespace candela::draw2d {
namespace {

// A row's accumulation buffers, x relative to the clip's x0, width + 2 entries each.
struct RowCells {
  float* area;
  float* delta;
  int width;
  int lo, hi;  // range of indices written or to resolve (lo > hi: none)
  void add(int i, float a, float d) {
    area[i] += a;
    delta[i + 1] += d;
    lo = std::min(lo, i);
    hi = std::max(hi, i + 1);
  }
};

// A piece of an edge inside one pixel row: x runs linearly from xa to xb (relative to the
// clip's x0) while y advances by dy (signed: the winding direction).
void accumulate_piece(RowCells& c, double xa, double xb, double dy) {
  if (xa > xb) std::swap(xa, xb);
  const double w = c.width;
  if (xb <= 0) {  // entirely left of the clip: full height into every visible cell
    c.add(0, float(dy), float(dy));
    return;
  }
  // Pieces right of the clip add nothing visible, but the cover of the pieces left of them
  // runs on to the clip's right edge: resolve the row up to there.
  if (xb > w) c.hi = c.width;
  if (xa >= w) return;
  const double span = xb - xa;
  if (xa < 0) {  // the part left of the clip, as above
    const double d = dy * (-xa / span);
    c.add(0, float(d), float(d));
    dy -= d;
    xa = 0;
  }
  if (xb > w) {
    dy *= (w - xa) / (xb - xa);
    xb = w;
  }
  const int i0 = static_cast<int>(xa), i1 = std::min(static_cast<int>(xb), c.width);
  if (i0 == i1 || xb == xa) {
    const double d = dy * (double(i0) + 1 - (xa + xb) * 0.5);
    c.add(i0, float(d), float(dy));
    return;
  }
  const double k = dy / (xb - xa);  // height per unit of x
  const double f0 = double(i0) + 1 - xa;
  c.add(i0, float(k * f0 * f0 * 0.5), float(k * f0));
  for (int i = i0 + 1; i < i1; ++i) c.add(i, float(k * 0.5), float(k));
  const double f1 = xb - double(i1);
  if (f1 > 0) c.add(i1, float(k * f1 * (1 - f1 * 0.5)), float(k * f1));
}

}  // namespace

void accumulate_fill(const Vec2d* ring, size_t n, const PixelRect& clip, CoverageScratch& s,
                     const CoverageRowFn& row) {
  if (clip.empty() || n < 3) return;
  double y_min = ring[0].y, y_max = ring[0].y;
  for (size_t k = 0; k < n; ++k) {
    if (!(std::isfinite(ring[k].x) && std::isfinite(ring[k].y))) return;
    y_min = std::min(y_min, ring[k].y);
    y_max = std::max(y_max, ring[k].y);
  }
  const int width = clip.x1 - clip.x0;
  if (s.area.size() < size_t(width) + 2) s.area.resize(size_t(width) + 2, 0.0f);
  if (s.delta.size() < size_t(width) + 2) s.delta.resize(size_t(width) + 2, 0.0f);
  if (s.coverage.size() < size_t(width) + 2) s.coverage.resize(size_t(width) + 2);
  const int j0 = static_cast<int>(std::max<double>(clip.y0, std::floor(y_min)));
  const int j1 = static_cast<int>(std::min<double>(clip.y1, std::ceil(y_max)));
  const double x0 = clip.x0;
  for (int j = j0; j < j1; ++j) {
    RowCells c{s.area.data(), s.delta.data(), width, width + 2, -1};
    const double top = j, bottom = j + 1.0;
    for (size_t k = 0; k < n; ++k) {
      const Vec2d p = ring[k], q = ring[k + 1 == n ? 0 : k + 1];
      if (p.y == q.y) continue;
      const double ylo = std::min(p.y, q.y), yhi = std::max(p.y, q.y);
      if (yhi <= top || ylo >= bottom) continue;
      const double ya = std::max(ylo, top), yb = std::min(yhi, bottom);
      const double slope = (q.x - p.x) / (q.y - p.y);
      const double xa = p.x + (ya - p.y) * slope - x0, xb = p.x + (yb - p.y) * slope - x0;
      accumulate_piece(c, xa, xb, q.y > p.y ? yb - ya : ya - yb);
    }
    if (c.hi < c.lo) continue;
    const int out_lo = c.lo, out_hi = std::min(c.hi, width - 1);
    float run = 0;
    for (int i = out_lo; i <= out_hi; ++i) {
      run += s.delta[i];
      s.coverage[i - out_lo] = std::min(std::fabs(s.area[i] + run), 1.0f);
    }
    std::fill(s.area.begin() + c.lo, s.area.begin() + c.hi + 1, 0.0f);
    std::fill(s.delta.begin() + c.lo, s.delta.begin() + c.hi + 1, 0.0f);
    if (out_lo <= out_hi) row(j, clip.x0 + out_lo, clip.x0 + out_hi + 1, s.coverage.data());
  }
}

}  // namespace candela::draw2d
