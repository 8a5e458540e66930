// Area-coverage fill (see coverage_fill.h): sub-scanline sampling in y, exact intervals in x,
// with a bucketed edge table and an x-sorted active edge list.
#include "draw2d/coverage_fill.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "draw2d/polygon_clip.h"

namespace candela::draw2d {
namespace {

bool all_inside(const Polygon& p, const ClipRect& keep) {
  for (const Ring& ring : p)
    for (const Vec2d& v : ring)
      if (!(v.x >= keep.x0 && v.x <= keep.x1 && v.y >= keep.y0 && v.y <= keep.y1)) return false;
  return true;
}

}  // namespace

void sort_crossings(std::vector<CoverageScratch::Crossing>& c) {
  // Insertion while its moves stay within what a merge sort would cost (n log2 n); past that the
  // order is far from sorted and a stable sort finishes the job (what insertion has done is a
  // valid start), so the whole costs at most about twice the merge sort.
  const size_t budget = c.size() * std::bit_width(c.size()) + 64;
  size_t moves = 0;
  for (size_t k = 1; k < c.size(); ++k) {
    const CoverageScratch::Crossing x = c[k];
    size_t m = k;
    for (; m > 0 && c[m - 1].x > x.x; --m) c[m] = c[m - 1];
    c[m] = x;
    moves += k - m;
    if (moves > budget) {
      std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
      return;
    }
  }
}

size_t coverage_fill(const Polygon& polygon, FillRule rule, const PixelRect& clip,
                     CoverageScratch& s, const CoverageRowFn& row) {
  size_t dropped = 0;
  if (clip.empty()) return 0;
  const ClipRect guard{clip.x0 - 2.0, clip.y0 - 2.0, clip.x1 + 2.0, clip.y1 + 2.0};
  const ClipRect keep{clip.x0 - kFillKeepMargin, clip.y0 - kFillKeepMargin,
                      clip.x1 + kFillKeepMargin, clip.y1 + kFillKeepMargin};
  // Ordinary input (everything within `keep`) is used in place: clip_rings_rect would copy it
  // unchanged.
  Polygon clipped;
  const bool in_place = all_inside(polygon, keep);
  if (!in_place) clipped = clip_rings_rect(polygon, guard, keep, &dropped);
  const Polygon& rings = in_place ? polygon : clipped;
  s.edges.clear();
  double y_min = 1e300, y_max = -1e300;
  for (const Ring& ring : rings) {
    for (size_t k = 0, n = ring.size(); k < n; ++k) {
      Vec2d a = ring[k], b = ring[k + 1 == n ? 0 : k + 1];
      if (a.y == b.y) continue;
      int dir = -1;  // the sign convention of polygon_fill.cpp's build_edges
      if (a.y > b.y) {
        std::swap(a, b);
        dir = 1;
      }
      s.edges.push_back({a.x, a.y, (b.x - a.x) / (b.y - a.y), b.y, dir});
      y_min = std::min(y_min, a.y);
      y_max = std::max(y_max, b.y);
    }
  }
  if (s.edges.empty()) return dropped;
  const int j0 = std::max(clip.y0, static_cast<int>(std::floor(y_min)));
  const int j1 = std::min(clip.y1, static_cast<int>(std::ceil(y_max)));
  if (j0 >= j1) return dropped;
  // Edge table: counting sort of the edges by first pixel row (rows above j0 count as j0;
  // edges starting at or below j1 are never needed), then by y0 within a row.
  const size_t rows = size_t(j1 - j0);
  s.row_start.assign(rows + 1, 0);
  auto bucket = [&](const CoverageScratch::Edge& e) {
    return static_cast<size_t>(std::max(0.0, std::floor(e.y0) - j0));
  };
  for (const auto& e : s.edges)
    if (e.y0 < j1) ++s.row_start[bucket(e) + 1];
  for (size_t r = 0; r < rows; ++r) s.row_start[r + 1] += s.row_start[r];
  s.order.resize(s.row_start[rows]);
  for (uint32_t k = 0; k < s.edges.size(); ++k)
    if (s.edges[k].y0 < j1) s.order[s.row_start[bucket(s.edges[k])]++] = k;
  // row_start[r] now holds the end of bucket r; shift back to starts.
  for (size_t r = rows; r > 0; --r) s.row_start[r] = s.row_start[r - 1];
  s.row_start[0] = 0;
  for (size_t r = 0; r < rows; ++r) {
    if (s.row_start[r + 1] - s.row_start[r] > 1)
      std::sort(s.order.begin() + s.row_start[r], s.order.begin() + s.row_start[r + 1],
                [&](uint32_t a, uint32_t b) { return s.edges[a].y0 < s.edges[b].y0; });
  }
  const int width = clip.x1 - clip.x0;
  if (s.area.size() < size_t(width) + 2) s.area.resize(size_t(width) + 2, 0.0f);
  if (s.delta.size() < size_t(width) + 2) s.delta.resize(size_t(width) + 2, 0.0f);
  if (s.coverage.size() < size_t(width) + 2) s.coverage.resize(size_t(width) + 2);
  s.crossings.clear();
  const double x_lo = clip.x0, x_hi = clip.x1;
  constexpr float kWeight = 1.0f / kCoverageSubScanlines;
  size_t next = 0;
  for (int j = j0; j < j1; ++j) {
    int touched_lo = width, touched_hi = -1;  // pixel range (relative to clip.x0) written
    for (int sub = 0; sub < kCoverageSubScanlines; ++sub) {
      const double y = j + (sub + 0.5) / kCoverageSubScanlines;
      // Advance the active edges to y, dropping finished ones, then add the new ones.
      size_t kept = 0;
      for (size_t k = 0; k < s.crossings.size(); ++k) {
        const auto& e = s.edges[s.crossings[k].edge];
        if (e.y1 <= y) continue;
        s.crossings[kept] = s.crossings[k];
        s.crossings[kept++].x = e.x0 + (y - e.y0) * e.slope;
      }
      s.crossings.resize(kept);
      while (next < s.order.size() && s.edges[s.order[next]].y0 <= y) {
        const uint32_t k = s.order[next++];
        const auto& e = s.edges[k];
        if (e.y1 > y) s.crossings.push_back({e.x0 + (y - e.y0) * e.slope, e.dir, k});
      }
      // The order of the previous sample row is usually nearly right.
      sort_crossings(s.crossings);
      if (s.crossings.size() < 2) continue;
      int winding = 0;
      bool inside = false;
      double start = 0;
      for (const auto& c : s.crossings) {
        winding += c.dir;
        const bool now = scene::winding_inside(winding, rule);
        if (now == inside) continue;
        inside = now;
        if (now) {
          start = c.x;
          continue;
        }
        const double xa = std::clamp(start, x_lo, x_hi) - x_lo,
                     xb = std::clamp(c.x, x_lo, x_hi) - x_lo;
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

}  // namespace candela::draw2d
