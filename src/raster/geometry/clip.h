// Stage 4, clipping in homogeneous clip space before the divide by w (Sutherland-Hodgman, one
// plane at a time, against the six planes -w <= x, y, z <= w).
// In: a triangle of ClipVertex (clip position + varyings). Out: a convex polygon of up to nine
// vertices (each plane adds at most one), which the pipeline fans back into triangles.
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

constexpr int kMaxClippedVertices = 9;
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

// Clips triangle (a, b, c) against the planes in `planes` (a mask of ClipPlane bits; the
// pipeline passes the union of the vertices' outcodes). Copies only the first num_varyings
// varyings. out.count is 0 when nothing is left, else 3..9, in the input's winding order.
void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int num_varyings,
                   uint8_t planes, ClippedPolygon& out);

}  // namespace candela::raster
