// Stage 6b, the scanline rasterizer (reference). In: a TriangleSetup. Out: spans, rows in
// increasing y, each clipped to the bounding box, appended to a vector.
// The textbook walk: sort the vertices by y (bottom v_lo, middle v_mid, top v_hi). The long edge
// v_lo-v_hi bounds every row; below the middle vertex the short edge v_lo-v_mid bounds the other
// side, above it v_mid-v_hi, and a row exactly through v_mid uses all three edges. Each edge
// bounds row Y by solving a*X(i) + b*Y + c >= 0, X(i) = 256*i + 128, exactly in integers:
//   a > 0: i >= ceil(-k / (256a)),  a < 0: i <= floor(k / (-256a)),  a == 0: k >= 0 or nothing,
// with k = b*Y + c + 128a (the fill-rule bias is already in c), so the spans are exactly the
// pixels `covers` accepts.
#include "raster/rasterize/scanline.h"

#include <algorithm>
#include <utility>

#include "core/fixed.h"

namespace candela::raster {
namespace {

// Index of the edge joining vertices p and q (edge i runs from vertex i to vertex i + 1).
int edge_between(int p, int q) {
  return (p + 1) % 3 == q ? p : q;
}

// Narrows [lo, hi] to the pixels of row Y (fixed point) on the inside of edge e.
void clip_to_edge(const EdgeFunction& e, int64_t y_fixed, int64_t& lo, int64_t& hi) {
  const int64_t k = e.b * y_fixed + e.c + e.a * kSubpixelHalf;
  if (e.a > 0) {
    lo = std::max(lo, ceil_div(-k, e.a * kSubpixelOne));
  } else if (e.a < 0) {
    hi = std::min(hi, floor_div(k, -e.a * kSubpixelOne));
  } else if (k < 0) {
    hi = lo - 1;  // a horizontal edge with the row outside it
  }
}

}  // namespace

void scanline_spans(const TriangleSetup& t, std::vector<Span>& out) {
  int lo = 0, mid = 1, hi = 2;
  if (t.y[mid] < t.y[lo]) std::swap(mid, lo);
  if (t.y[hi] < t.y[mid]) std::swap(hi, mid);
  if (t.y[mid] < t.y[lo]) std::swap(mid, lo);
  const EdgeFunction& long_edge = t.edge[edge_between(lo, hi)];
  const EdgeFunction& lower_edge = t.edge[edge_between(lo, mid)];
  const EdgeFunction& upper_edge = t.edge[edge_between(mid, hi)];
  const int64_t y_mid = t.y[mid];

  // The bounding box already limits the rows to [y_lo, y_hi].
  for (int j = t.min_y; j <= t.max_y; ++j) {
    const int64_t Y = pixel_center_fixed(j);
    int64_t x_first = t.min_x, x_last = t.max_x;
    clip_to_edge(long_edge, Y, x_first, x_last);
    if (Y <= y_mid) clip_to_edge(lower_edge, Y, x_first, x_last);
    if (Y >= y_mid) clip_to_edge(upper_edge, Y, x_first, x_last);
    if (x_first <= x_last) {
      out.push_back({j, static_cast<int32_t>(x_first), static_cast<int32_t>(x_last)});
    }
  }
}

}  // namespace candela::raster
