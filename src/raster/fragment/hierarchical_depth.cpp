// The tile depth bound and the corner test (hierarchical_depth.h).
#include "raster/fragment/hierarchical_depth.h"

#include "raster/framebuffer.h"

namespace candela::raster {

float tile_max_depth(const float* depth) {
  float m = depth[0];
  for (int i = 1; i < kTilePixels; ++i) m = depth[i] > m ? depth[i] : m;
  return m;
}

bool behind(const TriangleSetup& t, int x0, int y0, int x1, int y1, float z_max, DepthFunc f) {
  const float corners[4] = {eval_plane(t.z, t, x0, y0), eval_plane(t.z, t, x1, y0),
                            eval_plane(t.z, t, x0, y1), eval_plane(t.z, t, x1, y1)};
  for (float z : corners) {
    // A NaN corner proves nothing: both comparisons are false.
    const bool fails = f == DepthFunc::Less ? z >= z_max : z > z_max;
    if (!fails) return false;
  }
  return f == DepthFunc::Less || f == DepthFunc::LessEqual;
}

}  // namespace candela::raster
