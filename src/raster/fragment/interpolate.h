// Stage 7, interpolation at a pixel centre: screen-linear for depth, perspective-correct for
// the varyings (the planes hold var/w; dividing by the interpolated 1/w recovers var). When all
// three vertices share one w (TriangleSetup::affine) the planes hold var itself.
#pragma once
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

inline float interpolate_depth(const TriangleSetup& t, int x, int y) { return eval_plane(t.z, t, x, y); }

inline void interpolate_varyings(const TriangleSetup& t, int x, int y, float* out) {
  const int n = t.num_varyings;
  if (t.affine) {
    for (int k = 0; k < n; ++k) out[k] = eval_plane(t.var[k], t, x, y);
    return;
  }
  const float w = 1.0f / eval_plane(t.inv_w, t, x, y);
  for (int k = 0; k < n; ++k) out[k] = eval_plane(t.var[k], t, x, y) * w;
}

}  // namespace candela::raster
