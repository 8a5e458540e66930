// Xiaolin Wu's anti-aliased line (Wu 1991, "An efficient antialiasing technique"): two
// endpoints in pixel space in, plot(x, y, coverage) out for the two pixels straddling the ideal
// line in every major-axis column, coverage split by the distance of the line to each pixel
// centre (coverages of a column sum to 1, endpoints weighted by their horizontal overlap).
// The comparison method for the area-coverage lines of line_area.h: cheaper, but a 1-pixel
// line's intensity varies with slope (it sums to 1 per column, not to the line's true area).
// Pixels outside clip are not plotted; non-finite endpoints draw nothing.
#pragma once
#include <functional>

#include "raster/draw2d/polygon.h"

namespace candela::raster::draw2d {

void wu_line(Vec2d a, Vec2d b, const PixelRect& clip,
             const std::function<void(int x, int y, float coverage)>& plot);

}  // namespace candela::raster::draw2d
