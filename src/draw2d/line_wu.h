// Xiaolin Wu's anti-aliased line (Wu 1991, "An efficient antialiasing technique"): two
// endpoints in pixel space in, plot(x, y, coverage) out for the two pixels straddling the ideal
// line in every major-axis column, coverage split by the distance of the line to each pixel
// centre (coverages of a column sum to 1, endpoints weighted by their horizontal overlap).
// The comparison method for the area-coverage lines of line_area.h: cheaper, but a 1-pixel
// line's intensity varies with slope (it sums to 1 per column, not to the line's true area).
// Pixels outside clip are not plotted; non-finite endpoints draw nothing.
// Formulation: pixel centres at half-integers; the line's minor coordinate at a column centre,
// minus 1/2, gives the upper pixel by floor and the split by the fractional part. The plot
// callback is a template parameter (header-only), so a per-pixel call inlines into the loop;
// nothing is allocated.
#pragma once
#include <algorithm>
#include <cmath>
#include <utility>

#include "draw2d/line_clip.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

template <class Plot>
void wu_line(Vec2d a, Vec2d b, const PixelRect& clip, Plot&& plot) {
  if (clip.empty()) return;
  const ClipRect guard{clip.x0 - 2.0, clip.y0 - 2.0, clip.x1 + 2.0, clip.y1 + 2.0};
  if (!clip_line_liang_barsky(a, b, guard)) return;
  const bool steep = std::fabs(b.y - a.y) > std::fabs(b.x - a.x);
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  if (a.x > b.x) std::swap(a, b);
  const double dx = b.x - a.x;
  if (dx <= 0) return;
  const double gradient = (b.y - a.y) / dx;
  const int lo = steep ? clip.y0 : clip.x0, hi = steep ? clip.y1 : clip.x1;
  const int minor_lo = steep ? clip.x0 : clip.y0, minor_hi = steep ? clip.x1 : clip.y1;
  auto put = [&](int major, int minor, double c) {
    if (c > 0 && minor >= minor_lo && minor < minor_hi) {
      if (steep)
        plot(minor, major, static_cast<float>(c));
      else
        plot(major, minor, static_cast<float>(c));
    }
  };
  // One column: weight = the overlap of [i, i+1) with [a.x, b.x], minor coordinate at the
  // middle of that overlap.
  auto column = [&](int i, double left, double right) {
    const double weight = right - left;
    if (weight <= 0) return;
    const double y = a.y + ((left + right) * 0.5 - a.x) * gradient - 0.5;
    const double fy = std::floor(y), frac = y - fy;
    const int j = static_cast<int>(fy);
    put(i, j, (1 - frac) * weight);
    put(i, j + 1, frac * weight);
  };
  // Columns whose extent [i, i+1) overlaps [a.x, b.x], limited to the clip's major range
  // (the guard keeps the coordinates within a few pixels of it, so the casts are safe).
  const int i0 = static_cast<int>(std::floor(a.x)), i1 = static_cast<int>(std::floor(b.x));
  const int first = std::max(i0, lo), last = std::min(i1, hi - 1);
  if (first > last) return;
  if (first == i0) column(i0, a.x, std::fmin(b.x, double(i0) + 1));
  // Interior columns: full weight, minor coordinate at the column centre,
  // y = a.y + (i + 1/2 - a.x) * gradient - 1/2 = base + i * gradient.
  const int in0 = std::max(i0 + 1, first), in1 = std::min(i1 - 1, last);
  const double base = a.y + (0.5 - a.x) * gradient - 0.5;
  for (int i = in0; i <= in1; ++i) {
    const double y = base + double(i) * gradient;
    // Truncation, corrected below zero: floor without a library call.
    int j = static_cast<int>(y);
    j -= double(j) > y;
    const double frac = y - j;
    put(i, j, 1 - frac);
    put(i, j + 1, frac);
  }
  if (last == i1 && i1 > i0) column(i1, double(i1), b.x);
}

}  // namespace candela::draw2d
