// Line clipping in 2D against an axis-aligned rectangle (raster/geometry/clip_line.h does the same
// in homogeneous clip space, for 3D lines).
// Cohen-Sutherland (Cohen & Sutherland 1967): 4-bit outcodes, trivial accept
// when both codes are 0, trivial reject when they share a bit, otherwise the outside endpoint
// is moved to the first boundary it violates in the fixed order left, right, bottom, top and
// the codes recomputed.
// Liang-Barsky (Liang & Barsky 1984): the segment as p(t) = a + t (b - a), t in [0, 1]; each
// boundary gives p*t <= q; entering boundaries raise t0, leaving ones lower t1, and a division
// happens only for a boundary the segment actually crosses (p != 0).
// In: a segment and the window; out: false when nothing is left, else the endpoints replaced
// by the visible part (an endpoint already inside is returned bit-identical). NaN coordinates
// are rejected. The two algorithms agree to rounding (tests/raster/test_draw2d_clip.cpp).
#pragma once
#include <cstdint>

#include "core/vec.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

// Closed clip rectangle [x0, x1] x [y0, y1] in the segment's coordinates.
struct ClipRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

enum Outcode2 : uint8_t { kOutLeft = 1, kOutRight = 2, kOutBottom = 4, kOutTop = 8 };
// "Bottom" is y < y0 and "top" y > y1, whatever way y points on screen. NaN: all four bits.
uint8_t outcode_2d(Vec2d p, const ClipRect& r);

bool clip_line_cohen_sutherland(Vec2d& a, Vec2d& b, const ClipRect& r);
bool clip_line_liang_barsky(Vec2d& a, Vec2d& b, const ClipRect& r);

}  // namespace candela::draw2d
