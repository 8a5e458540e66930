// Cohen-Sutherland and Liang-Barsky line clipping against a rectangle (see line_clip.h).
// Distances to the boundaries are always formed as (inside-positive) signed distances d so both
// algorithms share one notion of "inside" (d >= 0) with the polygon clipper and
// raster/geometry/clip.
#include "draw2d/line_clip.h"

#include <cmath>

namespace candela::draw2d {
namespace {

// Signed distance of p to boundary i of r (0 left, 1 right, 2 bottom, 3 top); inside when >= 0.
double rect_distance(Vec2d p, const ClipRect& r, int i) {
  switch (i) {
    case 0:
      return p.x - r.x0;
    case 1:
      return r.x1 - p.x;
    case 2:
      return p.y - r.y0;
    default:
      return r.y1 - p.y;
  }
}

}  // namespace

uint8_t outcode_2d(Vec2d p, const ClipRect& r) {
  uint8_t code = 0;
  for (int i = 0; i < 4; ++i)
    if (!(rect_distance(p, r, i) >= 0)) code |= uint8_t(1u << i);  // NaN: outside
  return code;
}

namespace {

bool finite(Vec2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

bool clip_line_cohen_sutherland(Vec2d& a, Vec2d& b, const ClipRect& r) {
  if (!finite(a) || !finite(b)) return false;
  uint8_t ca = outcode_2d(a, r), cb = outcode_2d(b, r);
  // Each pass moves one endpoint onto a boundary it violated, clearing that bit for good, so at
  // most 8 passes happen; the bound guards against rounding that would re-set a bit.
  for (int pass = 0; pass < 9; ++pass) {
    if ((ca | cb) == 0) return true;
    if (ca & cb) return false;
    const bool move_a = ca != 0;
    const uint8_t code = move_a ? ca : cb;
    int i = 0;
    while (!(code & (1u << i))) ++i;  // fixed order: left, right, bottom, top
    Vec2d& out = move_a ? a : b;
    const Vec2d in = move_a ? b : a;
    const double d_out = rect_distance(out, r, i), d_in = rect_distance(in, r, i);
    if (!std::isfinite(d_out) || !std::isfinite(d_in)) return false;
    const double t = d_in / (d_in - d_out);  // from the inside end toward the outside one
    Vec2d p = in + (out - in) * t;
    // Land exactly on the boundary so the bit is cleared.
    if (i == 0)
      p.x = r.x0;
    else if (i == 1)
      p.x = r.x1;
    else if (i == 2)
      p.y = r.y0;
    else
      p.y = r.y1;
    out = p;
    (move_a ? ca : cb) = outcode_2d(out, r);
  }
  return (ca | cb) == 0;
}

bool clip_line_liang_barsky(Vec2d& a, Vec2d& b, const ClipRect& r) {
  if (!finite(a) || !finite(b)) return false;
  if (outcode_2d(a, r) == 0 && outcode_2d(b, r) == 0) return true;
  double t0 = 0, t1 = 1;
  int i0 = -1, i1 = -1;  // the boundaries that set t0 and t1
  for (int i = 0; i < 4; ++i) {
    const double da = rect_distance(a, r, i), db = rect_distance(b, r, i);
    if (da < 0 && db < 0) return false;
    if (da >= 0 && db >= 0) continue;  // no crossing: no division
    const double t = da / (da - db);
    if (da < 0 && t > t0)
      t0 = t, i0 = i;  // entering
    else if (da >= 0 && t < t1)
      t1 = t, i1 = i;  // leaving
    if (t0 > t1) return false;
  }
  // A clipped end lands exactly on its boundary (no cancellation for far-away endpoints).
  auto on_boundary = [&](Vec2d p, int i) {
    if (i == 0)
      p.x = r.x0;
    else if (i == 1)
      p.x = r.x1;
    else if (i == 2)
      p.y = r.y0;
    else
      p.y = r.y1;
    return p;
  };
  const Vec2d a0 = a, d = b - a;
  if (i0 >= 0) a = on_boundary(a0 + d * t0, i0);
  if (i1 >= 0) b = on_boundary(a0 + d * t1, i1);
  return true;
}

}  // namespace candela::draw2d
