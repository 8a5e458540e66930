// Tangent-space normal maps, shared by both renderers (each builds its own tangent frame: the
// rasterizer from screen-space derivatives, the ray tracer from the surface's dP/du, dP/dv).
// In: a frame (t, b, n) with t and b scaled by tb_scale, and a texel whose rgb in [0, 1]^3 is
// the tangent-space normal stored as 0.5 * (m + 1) (glTF's convention, +y along +v).
// Out: the unit normal m = normalize(x t + y b + z n) for (x, y, z) = 2 rgb - 1, or n when the
// combination degenerates. A flat texel (0.5, 0.5, 1) gives normalize(n) exactly.
#pragma once
#include "core/vec.h"

namespace candela::shading {

inline Vec3 apply_normal_map(Vec3 t, Vec3 b, Vec3 n, float tb_scale, Vec3 texel) {
  const Vec3 m = normalize(t * (tb_scale * (2 * texel.x - 1)) + b * (tb_scale * (2 * texel.y - 1)) +
                           n * (2 * texel.z - 1));
  return dot(m, m) > 0.5f ? m : n;
}

}  // namespace candela::shading
