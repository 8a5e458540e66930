// Stage 5, the divide by w and the viewport transform.
// In: a clipped vertex (clip space, w > 0). Out: a WindowVertex in window coordinates: x right,
// y up, the lower-left pixel's centre at (0.5, 0.5), snapped to fixed point with kSubpixelBits
// fractional bits (core/fixed.h); depth z in [0, 1] (near to far); 1/w kept for
// perspective-correct interpolation. Varyings are carried unchanged (not yet divided by w).
#pragma once
#include <cstdint>

#include "raster/geometry/clip.h"

namespace candela::raster {

struct Viewport {
  int width = 0;
  int height = 0;
};

// A vertex's place in the window; the varyings travel beside it (WindowVertex, or the vertex
// stage's arrays).
struct WindowPos {
  int32_t x = 0, y = 0;  // fixed point, kSubpixelBits fractional bits
  float z = 0;           // window depth in [0, 1]
  float inv_w = 1;
};

struct WindowVertex : WindowPos {
  float var[kMaxVaryings];
};

// Divide, map and snap. Returns false (vertex unusable) when the result is not finite or w <= 0,
// which clipping rules out for every vertex it produced.
bool to_window(const Vec4& p_clip, Viewport vp, WindowPos& out);
// The same, with the first num_varyings varyings copied.
bool to_window(const ClipVertex& v, Viewport vp, int num_varyings, WindowVertex& out);

}  // namespace candela::raster
