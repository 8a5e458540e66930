// Lines with sub-pixel endpoints: a fixed-point DDA (8 fractional bits, core/fixed.h snapping).
// In: two points in pixel space (any real coordinates; NaN draws nothing), a pixel rectangle
// (the canvas or scissor). Out: plot(x, y) or plot(x, y, z) for every lit pixel inside it.
// Convention (tested against brute force in tests/raster/test_draw2d_lines.cpp): with the major
// axis the one along which the snapped line is longer (x on a tie),
//   - the line lights one pixel in each major-axis row/column whose centre (i + 1/2) lies in the
//     half-open interval [min, max) of the endpoints' major coordinates, so a polyline lights its
//     shared vertices once and a zero-length line lights nothing;
//   - in that column the pixel whose centre is nearest to the ideal line at the column centre,
//     a tie going to the smaller minor coordinate (the rule of line_bresenham.h).
// This is Bresenham's rule generalised to sub-pixel endpoints: for integer-plus-half endpoints it
// lights the Bresenham pixels minus the last one. The arithmetic after snapping is integer only:
// the minor coordinate is carried as an exact quotient and remainder. Endpoints far outside are
// first clipped (Liang-Barsky) to the rectangle grown by kLineGuardPixels, so any coordinate up
// to the double range is safe. The depth variant interpolates z linearly in screen space, which
// is right for window depth.
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>

#include "core/fixed.h"
#include "draw2d/line_clip.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

constexpr double kLineGuardPixels = 2;

constexpr int64_t floor_div(int64_t n, int64_t d) {  // d > 0
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}
constexpr int64_t ceil_div(int64_t n, int64_t d) {  // d > 0
  return n >= 0 ? (n + d - 1) / d : -((-n) / d);
}

template <class Plot>
void subpixel_line_depth(Vec2d a, Vec2d b, double za, double zb, const PixelRect& clip,
                         Plot&& plot) {
  if (clip.empty()) return;
  const Vec2d a0 = a, b0 = b;
  const ClipRect guard{clip.x0 - kLineGuardPixels, clip.y0 - kLineGuardPixels,
                       clip.x1 + kLineGuardPixels, clip.y1 + kLineGuardPixels};
  if (!clip_line_liang_barsky(a, b, guard)) return;
  // Depth at the clipped ends, from the parameter along the original segment.
  const Vec2d d0 = b0 - a0;
  const double len2 = dot(d0, d0);
  if (len2 > 0) {
    const double ta = dot(a - a0, d0) / len2, tb = dot(b - a0, d0) / len2;
    const double z0 = za, z1 = zb;
    za = z0 + ta * (z1 - z0);
    zb = z0 + tb * (z1 - z0);
  }
  int64_t X0 = snap_to_fixed(a.x), Y0 = snap_to_fixed(a.y);
  int64_t X1 = snap_to_fixed(b.x), Y1 = snap_to_fixed(b.y);
  const bool steep = std::abs(Y1 - Y0) > std::abs(X1 - X0);
  if (steep) {
    std::swap(X0, Y0);
    std::swap(X1, Y1);
  }
  if (X0 > X1) {
    std::swap(X0, X1);
    std::swap(Y0, Y1);
    std::swap(za, zb);
  }
  const int64_t DX = X1 - X0, DY = Y1 - Y0;
  if (DX == 0) return;
  const int major_lo = steep ? clip.y0 : clip.x0, major_hi = steep ? clip.y1 : clip.x1;
  const int minor_lo = steep ? clip.x0 : clip.y0, minor_hi = steep ? clip.x1 : clip.y1;
  int64_t i0 = ceil_div(X0 - kSubpixelHalf, kSubpixelOne);
  int64_t i1 = ceil_div(X1 - kSubpixelHalf, kSubpixelOne);  // exclusive
  i0 = i0 < major_lo ? major_lo : i0;
  i1 = i1 > major_hi ? major_hi : i1;
  if (i0 >= i1) return;
  // Minor pixel j = ceil((Y(C) - one) / one), Y(C) = Y0 + (C - X0) DY / DX at the column centre
  // C: the nearest centre, ties down. As a fraction num / den with den = one * DX.
  const int64_t den = kSubpixelOne * DX;
  int64_t num = Y0 * DX + (pixel_center_fixed(static_cast<int>(i0)) - X0) * DY - kSubpixelOne * DX;
  int64_t q = ceil_div(num, den), r = q * den - num;  // num = q*den - r, 0 <= r < den
  const int64_t inc = kSubpixelOne * DY;
  const int64_t inc_q = floor_div(inc, den), inc_r = inc - inc_q * den;  // inc = inc_q*den + inc_r
  const double dz = (zb - za) / static_cast<double>(DX);
  for (int64_t i = i0; i < i1; ++i) {
    if (q >= minor_lo && q < minor_hi) {
      const double z = za + static_cast<double>(pixel_center_fixed(static_cast<int>(i)) - X0) * dz;
      if (steep)
        plot(static_cast<int>(q), static_cast<int>(i), z);
      else
        plot(static_cast<int>(i), static_cast<int>(q), z);
    }
    // num += inc: q*den - r + inc_q*den + inc_r = (q + inc_q)*den - (r - inc_r)
    q += inc_q;
    r -= inc_r;
    if (r < 0) {
      r += den;
      q += 1;
    }
  }
}

template <class Plot>
void subpixel_line(Vec2d a, Vec2d b, const PixelRect& clip, Plot&& plot) {
  subpixel_line_depth(a, b, 0.0, 0.0, clip, [&](int x, int y, double) { plot(x, y); });
}

}  // namespace candela::draw2d
