// Scanline polygon fill with an edge table and an active edge list (the classic algorithm of
// the lecture notes; Foley et al., "Computer Graphics", 3.6). In: a polygon of one or more
// rings in pixel space (x right, y down; holes and self-intersections allowed), a fill rule,
// the clip rectangle (canvas or scissor). Out: span(y, x_begin, x_end) for each maximal run of
// covered pixels of a row, x_end exclusive, rows in increasing order.
// Coverage rule, the one of the 3D rasterizer (raster/rasterize/triangle_setup.h) in 2D form:
// vertices are snapped to 1/256 pixel (core/fixed.h); pixel (i, j) is covered iff its centre
// (i + 1/2, j + 1/2) has a winding number the rule keeps (scene::winding_inside; the sign
// convention of scene/drawing.h: +1 inside a ring of positive signed_area), where an edge counts
// when it spans the centre's row half-open, y0 <= yc < y1, and crosses it at or to the left of the
// centre, x_cross <= xc. So a centre exactly on an edge belongs to the region to the right of it,
// and one exactly on a horizontal boundary to the region below it: on screen (rows top first) the
// top-left rule, as the triangle rasterizer applies it; polygons sharing edges neither overlap nor
// leave gaps. All arithmetic after snapping is exact in 64-bit integers (crossing = ceiling of an
// exact quotient). Rings reaching more than kFillKeepMargin pixels beyond the clip rectangle are
// first clipped to it grown by 2 pixels (polygon_clip.h clip_rings_rect), which keeps every winding
// number.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "draw2d/polygon.h"

namespace candela::draw2d {

// Reused buffers, so filling many small polygons allocates nothing after the first.
struct FillScratch {
  struct Edge {
    int64_t x0, y0, dx, dy;  // fixed point, dy > 0
    int j_first, j_end;      // rows whose centre lies in [y0, y0 + dy)
    int dir;                 // -1 when the ring runs down (increasing y) here, +1 up
  };
  struct Crossing {
    int64_t i;  // first pixel whose centre is at or right of the crossing
    int dir;
  };
  std::vector<Edge> edges;
  std::vector<uint32_t> active;
  std::vector<Crossing> crossings;
};

struct FillStats {
  size_t rings_dropped = 0;  // non-finite or beyond kMaxFillCoordinate
  size_t spans = 0;
};

using SpanFn = std::function<void(int y, int x_begin, int x_end)>;

FillStats scanline_fill(const Polygon& polygon, FillRule rule, const PixelRect& clip,
                        FillScratch& scratch, const SpanFn& span);

// Reference inside tests at a point, with the same half-open conventions as the fill
// (exact for coordinates on the 1/256 grid): the crossing count and the winding number
// (+1 inside a ring of positive signed_area) of the polygon around p.
int crossing_number(Vec2d p, const Polygon& polygon);
int winding_number(Vec2d p, const Polygon& polygon);

}  // namespace candela::draw2d
