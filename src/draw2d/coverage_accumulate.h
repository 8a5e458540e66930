// Exact area coverage of a small simple polygon by signed-area accumulation (the cell method
// of font rasterizers: libart, FreeType's "smooth" rasterizer, font-rs). In: the vertices of
// one ring in pixel space (x right, y down; either orientation; implicitly closed), the clip
// rectangle. Out: for each touched row, row(y, x_begin, x_end, coverage) with coverage in [0, 1]
// (CoverageRowFn of coverage_fill.h).
// Method: each edge is cut at pixel-row boundaries; each piece adds, to every cell it passes
// through, its signed height times the part of the cell to its right (the trapezoid, exact for
// a straight piece) and, through a difference array, its whole signed height to every cell
// further right. The running sum along a row is the ring's signed winding area in each pixel;
// |sum| clamped to 1 is the exact coverage when the ring does not overlap itself (a convex
// piece such as a line's rectangle). Self-overlapping rings get the overlap counted twice: use
// coverage_fill for general polygons and fill rules. Cost: per row, every edge is tested, so
// the ring should be small (O(rows * n + cells touched)). Pieces left of the clip rectangle
// add their whole height to its first column; pieces right of it add nothing visible.
// Non-finite rings draw nothing. Buffers: the area and delta arrays of CoverageScratch, which
// are left all zero on return (and so stay reusable by coverage_fill).
#pragma once
#include <cstddef>

#include "draw2d/coverage_fill.h"

namespace candela::draw2d {

void accumulate_fill(const Vec2d* ring, size_t n, const PixelRect& clip, CoverageScratch& scratch,
                     const CoverageRowFn& row);

}  // namespace candela::draw2d
