// An item buffer (Weghorst, Hooper and Greenberg 1984, "Improved computational methods for ray
// tracing"): which triangle is nearest at each pixel centre, and nothing else.
// In: clip-space triangles (three Vec4 corners and one 32-bit id each; no varyings, no shading,
// no culling: both sides are drawn and hide what lies behind them). Out: per pixel the nearest
// triangle's id (0: none) and its window depth (1: none).
// The same stages and rules as the full pipeline (pipeline.h), minus everything colour needs:
// outcodes and homogeneous clipping (clip.h), divide + viewport + snap (viewport.h), the
// snapped-area degeneracy test (cull.h), triangle setup with the top-left rule (coverage is
// `covers` of triangle_setup.h, bit for bit) and depth `less` on the window-depth plane. Pixels
// are stored bottom row first (window y up). One buffer is drawn by one thread in submission
// order, so its content never depends on threads; callers parallelise over buffers.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace candela::raster {

struct ItemBuffer {
  int width = 0, height = 0;
  std::vector<uint32_t> id;  // row-major, row 0 at the bottom
  std::vector<float> depth;
  size_t fragments = 0;  // pixel centres covered (depth-tested) since the clear
};

// Sizes the buffer (reusing its storage) and clears it: id 0, depth 1. width, height in
// [1, kMaxImageSize].
void clear_item_buffer(ItemBuffer& buffer, int width, int height);

// Draws triangle (a, b, c), clip space, either winding, with id (> 0 to be told from empty).
void draw_item_triangle(ItemBuffer& buffer, const Vec4& a, const Vec4& b, const Vec4& c,
                        uint32_t id);

}  // namespace candela::raster
