// Sutherland-Hodgman polygon clipping (Sutherland & Hodgman 1974): a ring (vertex list) in, the
// ring clipped by a convex window out, one window edge at a time. Inside is the closed side of
// each edge (distance >= 0). New vertices are interpolated from the inside vertex toward the
// outside one, so two polygons sharing an edge get bit-identical cut points.
// Concave subjects: the result is one ring whose parts are joined by degenerate edges running
// along the window boundary; they enclose zero area and, traversed both ways, cancel in the
// crossing count and the winding number, so filling the result under either rule colours
// exactly the part of the subject inside the window. For the same reason clipping each ring of
// a multi-ring polygon separately preserves the winding number of every point inside the
// window (used to bring huge coordinates into range before fixed-point snapping).
#pragma once
#include "draw2d/line_clip.h"
#include "draw2d/polygon.h"

namespace candela::draw2d {

// window: a convex ring of either orientation with non-zero area. Empty result: nothing left.
Ring clip_polygon_convex(const Ring& subject, const Ring& window);
// Against the closed rectangle r, without building a window ring (the scissor case).
Ring clip_polygon_rect(const Ring& subject, const ClipRect& r);

// The rings of p prepared for filling inside r: rings with a non-finite coordinate or one
// beyond +-kMaxFillCoordinate (whose differences could overflow) are dropped and counted in
// *dropped; rings entirely inside `keep` (a rectangle containing r) are copied unchanged, so
// ordinary input is never perturbed by cut points; the others are clipped to r; rings left
// with fewer than 3 vertices vanish.
constexpr double kMaxFillCoordinate = 1e100;
Polygon clip_rings_rect(const Polygon& p, const ClipRect& r, const ClipRect& keep,
                        size_t* dropped = nullptr);
// The `keep` rectangle fills use: coordinates within kFillKeepMargin pixels of the clip
// rectangle, where 1/256 fixed point and its edge products stay far inside int64.
constexpr double kFillKeepMargin = 65536;

}  // namespace candela::draw2d
