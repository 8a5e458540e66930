// Scanline fill with an edge table (edges sorted by first row) and an active edge list (see
// polygon_fill.h for the coverage rule). Per row: edges whose first row has come join the
// list, finished ones leave it, each active edge yields the first pixel at or right of its
// crossing, the crossings are sorted, and a walk accumulating winding numbers emits the spans.
#include "draw2d/polygon_fill.h"

#include <algorithm>
#include <cmath>

#include "core/fixed.h"
#include "draw2d/line_subpixel.h"
#include "draw2d/polygon_clip.h"

namespace candela::draw2d {
namespace {

void build_edges(const Polygon& rings, const PixelRect& clip,
                 std::vector<FillScratch::Edge>& edges) {
  edges.clear();
  for (const Ring& ring : rings) {
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      int64_t xa = snap_to_fixed(ring[k].x), ya = snap_to_fixed(ring[k].y);
      int64_t xb = snap_to_fixed(ring[(k + 1) % n].x), yb = snap_to_fixed(ring[(k + 1) % n].y);
      if (ya == yb) continue;  // horizontal edges never cross a row centre
      // Counted at centres to its right: a ring running down there turns clockwise in y-up
      // axes around them (winding -1, scene/drawing.h).
      int dir = -1;
      if (ya > yb) {
        std::swap(xa, xb);
        std::swap(ya, yb);
        dir = 1;
      }
      FillScratch::Edge e{xa, ya, xb - xa, yb - ya, 0, 0, dir};
      e.j_first =
          static_cast<int>(std::max<int64_t>(ceil_div(ya - kSubpixelHalf, kSubpixelOne), clip.y0));
      e.j_end =
          static_cast<int>(std::min<int64_t>(ceil_div(yb - kSubpixelHalf, kSubpixelOne), clip.y1));
      if (e.j_first < e.j_end) edges.push_back(e);
    }
  }
  std::sort(edges.begin(), edges.end(), [](const FillScratch::Edge& a, const FillScratch::Edge& b) {
    return a.j_first < b.j_first;
  });
}

}  // namespace

FillStats scanline_fill(const Polygon& polygon, FillRule rule, const PixelRect& clip,
                        FillScratch& s, const SpanFn& span) {
  FillStats stats;
  if (clip.empty()) return stats;
  const ClipRect guard{clip.x0 - 2.0, clip.y0 - 2.0, clip.x1 + 2.0, clip.y1 + 2.0};
  const ClipRect keep{clip.x0 - kFillKeepMargin, clip.y0 - kFillKeepMargin,
                      clip.x1 + kFillKeepMargin, clip.y1 + kFillKeepMargin};
  const Polygon rings = clip_rings_rect(polygon, guard, keep, &stats.rings_dropped);
  build_edges(rings, clip, s.edges);
  if (s.edges.empty()) return stats;
  s.active.clear();
  size_t next = 0;
  int j_stop = 0;
  for (const auto& e : s.edges) j_stop = std::max(j_stop, e.j_end);
  for (int j = s.edges.front().j_first; j < j_stop; ++j) {
    while (next < s.edges.size() && s.edges[next].j_first <= j)
      s.active.push_back(uint32_t(next++));
    std::erase_if(s.active, [&](uint32_t k) { return s.edges[k].j_end <= j; });
    if (s.active.empty()) {
      if (next < s.edges.size()) j = s.edges[next].j_first - 1;
      continue;
    }
    const int64_t Y = pixel_center_fixed(j);
    s.crossings.clear();
    for (uint32_t k : s.active) {
      const auto& e = s.edges[k];
      // Centre X counts the edge iff X >= x0 + (Y - y0) dx / dy, i.e. X >= x0 + ceil(...).
      const int64_t T = e.x0 + ceil_div((Y - e.y0) * e.dx, e.dy);
      s.crossings.push_back({ceil_div(T - kSubpixelHalf, kSubpixelOne), e.dir});
    }
    std::sort(
        s.crossings.begin(), s.crossings.end(),
        [](const FillScratch::Crossing& a, const FillScratch::Crossing& b) { return a.i < b.i; });
    int winding = 0;
    bool inside = false;
    int64_t start = 0;
    for (size_t c = 0; c < s.crossings.size();) {
      const int64_t i = s.crossings[c].i;
      while (c < s.crossings.size() && s.crossings[c].i == i) winding += s.crossings[c++].dir;
      const bool now = scene::winding_inside(winding, rule);
      if (now == inside) continue;
      if (now) {
        start = i;
      } else {
        const int64_t x0 = std::max<int64_t>(start, clip.x0), x1 = std::min<int64_t>(i, clip.x1);
        if (x0 < x1) {
          span(j, static_cast<int>(x0), static_cast<int>(x1));
          ++stats.spans;
        }
      }
      inside = now;
    }
  }
  return stats;
}

namespace {

// Calls f(dir) for each edge of the polygon that counts for point p (see polygon_fill.h).
template <class F>
void for_each_counted_edge(Vec2d p, const Polygon& polygon, F&& f) {
  for (const Ring& ring : polygon) {
    for (size_t k = 0, n = ring.size(); k < n; ++k) {
      Vec2d a = ring[k], b = ring[(k + 1) % n];
      int dir = -1;  // as in build_edges
      if (a.y == b.y) continue;
      if (a.y > b.y) {
        std::swap(a, b);
        dir = 1;
      }
      if (!(a.y <= p.y && p.y < b.y)) continue;
      if ((p.x - a.x) * (b.y - a.y) >= (p.y - a.y) * (b.x - a.x)) f(dir);
    }
  }
}

}  // namespace

int crossing_number(Vec2d p, const Polygon& polygon) {
  int n = 0;
  for_each_counted_edge(p, polygon, [&](int) { ++n; });
  return n;
}

int winding_number(Vec2d p, const Polygon& polygon) {
  int w = 0;
  for_each_counted_edge(p, polygon, [&](int dir) { w += dir; });
  return w;
}

}  // namespace candela::draw2d
