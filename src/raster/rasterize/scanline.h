// Stage 6b, the scanline rasterizer (the readable reference): sort the vertices by y, walk the
// left and right edges down the scanlines and fill each span from x_first to x_last. Each
// edge's crossing with a row of pixel centres is computed exactly in fixed point (integer
// floor/ceil division), so the spans are exactly the pixels `covers` accepts.
#pragma once
#include <cstdint>
#include <vector>

#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct Span {
  int32_t y, x_first, x_last;  // pixels x_first..x_last (inclusive) of row y
};

// Appends the non-empty spans of t, rows in increasing y, clipped to t's bounding box.
void scanline_spans(const TriangleSetup& t, std::vector<Span>& out);

}  // namespace candela::raster
