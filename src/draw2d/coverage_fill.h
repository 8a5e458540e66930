// Anti-aliased polygon fill by area coverage. In: a polygon in pixel space (x right, y down,
// several rings, any fill rule), the clip rectangle. Out: for each touched row,
// row(y, x_begin, x_end, coverage) with coverage[x - x_begin] in [0, 1] the fraction of pixel
// (x, y) inside the polygon.
// Method: kCoverageSubScanlines sample rows per pixel row, at heights j + (s + 1/2) / N; on each
// the exact inside intervals under the fill rule (crossings sorted, winding accumulated as in
// polygon_fill.h), whose exact horizontal overlap with every pixel is added with weight 1/N
// (partial pixels directly, runs of full pixels through a difference array). The coverage is
// so exact in x and sampled with N = 16 levels in y (the error of one row is at most 1/(2N) of a
// pixel's area per crossing edge); both fill rules are exact at self-intersections and overlaps,
// unlike signed-area accumulation. Rings reaching beyond kFillKeepMargin are first clipped to
// the clip rectangle grown by 2 pixels (polygon_clip.h), so huge coordinates are safe.
// Cost: the edge table is bucketed by first pixel row (counting sort, O(edges + rows)); the
// active edge list carries each edge's crossing and stays sorted by x, re-sorted at each sample
// row by sort_crossings: insertion, which is linear while edges cross rarely (the classic AET),
// so a stroke made of thousands of overlapping pieces costs O(sample rows * active edges); when
// the order changes a lot (a path of millions of zigzags, every edge crossing every other),
// insertion would be quadratic, so after a linear budget of moves it hands over to a stable
// merge sort, O(n log n), with the same result.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "draw2d/polygon.h"

namespace candela::draw2d {

constexpr int kCoverageSubScanlines = 16;

struct CoverageScratch {
  struct Edge {
    double x0, y0, slope, y1;  // x at y is x0 + (y - y0) * slope, for y0 <= y < y1
    int dir;
  };
  struct Crossing {  // an active edge and where it crosses the current sample row
    double x;
    int dir;
    uint32_t edge;
  };
  std::vector<Edge> edges;
  std::vector<uint32_t> order, row_start;    // edges bucketed by their first pixel row
  std::vector<Crossing> crossings;           // the active edge list, kept sorted by x
  std::vector<float> area, delta, coverage;  // area and delta stay all zero between calls
};

using CoverageRowFn = std::function<void(int y, int x_begin, int x_end, const float* coverage)>;

// Sorts by x, stably (equal crossings keep their order, as insertion sort leaves them): linear
// for a nearly sorted list, O(n log n) for any other.
void sort_crossings(std::vector<CoverageScratch::Crossing>& crossings);

// Returns the number of rings dropped as non-finite (or beyond kMaxFillCoordinate).
size_t coverage_fill(const Polygon& polygon, FillRule rule, const PixelRect& clip,
                     CoverageScratch& scratch, const CoverageRowFn& row);

}  // namespace candela::draw2d
