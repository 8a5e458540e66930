// 3D lines for wireframes: a segment in homogeneous clip space in, depth-carrying pixels out.
// The segment is clipped against the view volume -w <= x, y, z <= w in homogeneous coordinates
// (geometry/clip_line.h: Liang-Barsky, or Cohen-Sutherland when asked), divided by w and
// mapped to window coordinates exactly as geometry/viewport.cpp maps triangle vertices
// (x right, y up, pixel centres at half-integers, z_win = (z/w + 1) / 2), then rasterized by the
// sub-pixel DDA of draw2d/line_subpixel.h with z interpolated linearly in screen space (window
// depth is affine in screen space). plot(x, y, z) gets pixel indices in the pipeline's y-up
// framebuffer convention and the window depth at the pixel; the caller depth-tests (for --edges:
// against the shaded surfaces' depth buffer, with a small bias so edges of visible faces win) and
// writes. Returns false when the segment is entirely outside the view volume. With additional
// clip planes (clip-space UserClipPlanes) the segment is cut by them first.
#pragma once
#include <utility>

#include "core/vec.h"
#include "draw2d/line_subpixel.h"
#include "raster/geometry/clip_line.h"

namespace candela::raster {

template <class Plot>
bool draw_clip_space_line(Vec4 a, Vec4 b, int width, int height, LineClip clip,
                          const UserClipPlanes& user, Plot&& plot) {
  if (user.count > 0 && !clip_line_user_planes(user, a, b)) return false;
  if (!clip_line_homogeneous(clip, a, b)) return false;
  if (!(a.w > 0) || !(b.w > 0)) return false;  // only on the eye point itself
  auto window = [&](const Vec4& p, double& z) {
    const double inv_w = 1.0 / p.w;
    z = (p.z * inv_w + 1.0) * 0.5;
    return draw2d::Vec2d{(p.x * inv_w + 1.0) * 0.5 * width, (p.y * inv_w + 1.0) * 0.5 * height};
  };
  double za = 0, zb = 0;
  const draw2d::Vec2d wa = window(a, za), wb = window(b, zb);
  draw2d::subpixel_line_depth(wa, wb, za, zb, draw2d::PixelRect{0, 0, width, height}, plot);
  return true;
}

template <class Plot>
bool draw_clip_space_line(Vec4 a, Vec4 b, int width, int height, LineClip clip, Plot&& plot) {
  return draw_clip_space_line(a, b, width, height, clip, UserClipPlanes{},
                              std::forward<Plot>(plot));
}

}  // namespace candela::raster
