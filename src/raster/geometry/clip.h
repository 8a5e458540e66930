// Stage 4, clipping in homogeneous clip space before the divide by w (Sutherland-Hodgman, one
// plane at a time, against the six planes -w <= x, y, z <= w, then up to eight additional
// planes of any orientation, glClipPlane's, given in clip space: dot(plane, p_clip) >= 0 kept).
// In: a triangle of ClipVertex (clip position + varyings). Out: a convex polygon of up to
// 3 + 6 + 8 vertices (each plane adds at most one), which the pipeline fans back into triangles.
// New vertices are interpolated at t = d_in / (d_in - d_out), always from the inside vertex
// toward the outside one, so an edge shared by two triangles yields bit-identical vertices.
#pragma once
#include <cassert>
#include <cmath>
#include <cstdint>

#include "core/vec.h"

namespace candela::raster {

// Attributes interpolated across a triangle (colour, normal, view position, uv ...).
constexpr int kMaxVaryings = 16;

struct ClipVertex {
  Vec4 pos;  // clip space
  float var[kMaxVaryings];
};

// Additional planes in clip space: plane_clip = plane_world * world_from_clip (a plane is a row
// vector, so it goes through the inverse of the points' matrix; scene/clip_planes.h).
constexpr int kMaxUserClipPlanes = 8;
struct UserClipPlanes {
  int count = 0;
  Vec4 plane[kMaxUserClipPlanes];
};

constexpr int kMaxFrustumClippedVertices = 3 + 6;  // without additional planes
constexpr int kMaxClippedVertices = kMaxFrustumClippedVertices + kMaxUserClipPlanes;
struct ClippedPolygon {
  int count = 0;
  ClipVertex v[kMaxClippedVertices];
};

// Plane bits: which of the six planes a point is outside of (distance < 0).
enum ClipPlane : uint8_t {
  kClipLeft = 1 << 0,    // w + x >= 0
  kClipRight = 1 << 1,   // w - x >= 0
  kClipBottom = 1 << 2,  // w + y >= 0
  kClipTop = 1 << 3,     // w - y >= 0
  kClipNear = 1 << 4,    // w + z >= 0
  kClipFar = 1 << 5,     // w - z >= 0
};
constexpr uint8_t kClipAll = 0x3f;

// Signed distance of p to plane `index` (0..5, in the order of ClipPlane); inside when >= 0.
inline float clip_distance(const Vec4& p, int index) {
  assert(index >= 0 && index < 6);
  const float c = p[index / 2];
  return (index % 2 == 0) ? p.w + c : p.w - c;
}
// Bit i set when p is outside plane i. A NaN coordinate is outside every plane: it poisons
// every distance that a later transform or lerp would compute. Inline: it runs per vertex
// (and per corner of every item-buffer triangle).
inline uint8_t clip_outcode(const Vec4& p) {
  if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z) || std::isnan(p.w)) return kClipAll;
  uint8_t code = 0;
  for (int i = 0; i < 6; ++i)
    if (!(clip_distance(p, i) >= 0)) code |= static_cast<uint8_t>(1u << i);  // inf - inf too
  return code;
}

// Signed distance of p to an additional plane, inside when >= 0: one fixed sum in double, so a
// vertex has the same distance in every triangle that shares it.
inline double user_clip_distance(const Vec4& plane, const Vec4& p) {
  return double{plane.x} * p.x + double{plane.y} * p.y + double{plane.z} * p.z +
         double{plane.w} * p.w;
}
// Bit k set when p is outside additional plane k (a NaN distance is outside).
inline uint8_t user_clip_outcode(const UserClipPlanes& user, const Vec4& p) {
  uint8_t code = 0;
  for (int k = 0; k < user.count; ++k)
    if (!(user_clip_distance(user.plane[k], p) >= 0)) code |= static_cast<uint8_t>(1u << k);
  return code;
}

// Clips triangle (a, b, c) against the planes in `planes` (a mask of ClipPlane bits; the
// pipeline passes the union of the vertices' outcodes), then against the additional planes in
// `user_planes` (bit k: user.plane[k]), in that fixed order. Copies only the first num_varyings
// varyings. out.count is 0 when nothing is left, else 3..kMaxClippedVertices, in the input's
// winding order.
void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int num_varyings,
                   uint8_t planes, const UserClipPlanes& user, uint8_t user_planes,
                   ClippedPolygon& out);
// The six frustum planes only.
inline void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          int num_varyings, uint8_t planes, ClippedPolygon& out) {
  clip_triangle(a, b, c, num_varyings, planes, UserClipPlanes{}, 0, out);
}

}  // namespace candela::raster
