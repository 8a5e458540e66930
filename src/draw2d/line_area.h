// Anti-aliased lines by area averaging: each pixel is shaded by the fraction of its area that
// the ideal line, a rectangle of the given width around the segment (butt ends), covers.
// In: a segment in pixel space, width, paint; out: blended into the canvas (scissored). The
// rectangle's coverage is computed exactly by signed-area accumulation (coverage_accumulate.h:
// a convex ring, so no overlap), so the total intensity of a line is its area whatever its
// slope, unlike Wu's method (line_wu.h). The scratch's row buffers are reused; nothing is
// allocated per line.
#pragma once
#include "draw2d/canvas.h"
#include "draw2d/coverage_fill.h"

namespace candela::draw2d {

void draw_line_area(Canvas& c, Vec2d a, Vec2d b, double width, const CanvasRgba& paint,
                    CoverageScratch& scratch);

}  // namespace candela::draw2d
