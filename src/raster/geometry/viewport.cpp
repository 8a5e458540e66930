// Stage 5, the perspective divide and the viewport transform (OpenGL's, glViewport and
// glDepthRange(0, 1)).
// In: a clipped vertex in clip space (w > 0). Out: window coordinates
//   x_win = (x/w + 1) / 2 * width,  y_win = (y/w + 1) / 2 * height  (y up, pixel i's centre at
//   i + 0.5), snapped with snap_to_fixed; z_win = (z/w + 1) / 2 in [0, 1]; inv_w = 1/w.
// Computed in double and rounded once, so the NDC corners land exactly on the window corners.
// Nothing is clamped: clipping keeps vertices inside up to round-off, a tiny fraction of a pixel
// that the fixed-point range absorbs. A vertex that is not finite, has w <= 0, or lies so far
// outside that its snapped coordinate would leave the 24 bits triangle setup relies on (only an
// unclipped vertex can) is reported unusable.
#include "raster/geometry/viewport.h"

#include <cassert>
#include <cmath>

#include "core/fixed.h"

namespace candela::raster {

namespace {
// |window coordinate| below 2 * kMaxImageSize pixels: snapped values stay under 2^23 in
// magnitude (24-bit signed), with a whole image of margin around the viewport.
constexpr double kMaxWindowCoord = 2.0 * kMaxImageSize;
}  // namespace

bool to_window(const Vec4& p, Viewport vp, WindowPos& out) {
  assert(vp.width > 0 && vp.width <= kMaxImageSize && vp.height > 0 && vp.height <= kMaxImageSize);
  if (!is_finite(p) || !(p.w > 0)) return false;
  const double w = p.w;
  const double inv_w = 1.0 / w;
  const double x_win = (p.x * inv_w + 1.0) * 0.5 * vp.width;
  const double y_win = (p.y * inv_w + 1.0) * 0.5 * vp.height;
  const double z_win = (p.z * inv_w + 1.0) * 0.5;
  const float inv_w_f = static_cast<float>(inv_w);
  const float z_f = static_cast<float>(z_win);
  if (!std::isfinite(inv_w_f) || !std::isfinite(z_f)) return false;
  if (!(std::fabs(x_win) < kMaxWindowCoord && std::fabs(y_win) < kMaxWindowCoord)) return false;
  out.x = snap_to_fixed(x_win);
  out.y = snap_to_fixed(y_win);
  out.z = z_f;
  out.inv_w = inv_w_f;
  return true;
}

bool to_window(const ClipVertex& v, Viewport vp, int num_varyings, WindowVertex& out) {
  assert(num_varyings >= 0 && num_varyings <= kMaxVaryings);
  if (!to_window(v.pos, vp, static_cast<WindowPos&>(out))) return false;
  for (int k = 0; k < num_varyings; ++k) out.var[k] = v.var[k];
  return true;
}

}  // namespace candela::raster
