// Line clipping in homogeneous clip space against the view volume -w <= x, y, z <= w (the planes
// and bits of clip.h), before the divide by w: the 3D counterparts of draw2d/line_clip.h.
// Cohen-Sutherland (Cohen & Sutherland 1967) with 6-bit outcodes, the outside endpoint moved to
// the first plane it violates in the order left, right, bottom, top, near, far; Liang-Barsky
// (Liang & Barsky 1984) over the parameter t in [0, 1].
// In: a segment; out: false when nothing is left, else the endpoints replaced by the visible part
// (an endpoint already inside is returned bit-identical). NaN coordinates are rejected. The two
// algorithms agree to rounding (tests/draw2d/test_draw2d_clip.cpp).
// Additional planes (clip.h's UserClipPlanes, glClipPlane's) cut a segment first, by
// Liang-Barsky over t with the triangles' distances (user_clip_distance).
#pragma once
#include <cstdint>

#include "core/vec.h"
#include "raster/geometry/clip.h"

namespace candela::raster {

// The result keeps w > 0 where the input had it; a segment with both ends behind the eye
// (w < 0 and outside near) is rejected by the near plane.
bool clip_line_homogeneous_cohen_sutherland(Vec4& a, Vec4& b);
bool clip_line_homogeneous_liang_barsky(Vec4& a, Vec4& b);

// The part of the segment inside every additional plane: false when nothing is left; an
// endpoint inside them all is returned bit-identical.
bool clip_line_user_planes(const UserClipPlanes& user, Vec4& a, Vec4& b);

// Which of the two clips 3D lines (wireframes and edges; --line-clip): they agree to rounding.
enum class LineClip : uint8_t { LiangBarsky, CohenSutherland };
inline bool clip_line_homogeneous(LineClip clip, Vec4& a, Vec4& b) {
  return clip == LineClip::CohenSutherland ? clip_line_homogeneous_cohen_sutherland(a, b)
                                           : clip_line_homogeneous_liang_barsky(a, b);
}

}  // namespace candela::raster
