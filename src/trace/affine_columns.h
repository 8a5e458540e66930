// Affine instance transforms as four columns (trace_scene.h's AffineColumns): the point and
// vector transforms of core/mat4.h with their operations in their order, four lanes at once,
// and the rounding error a transformed point carries (pbrt-v3 section 3.9: a transformed point
// with error e has error (gamma(3) + 1) |M| e + gamma(3) |M| |p|). Shared by the queries
// (trace_scene.cpp) and hit reconstruction (surface_point.cpp).
#pragma once
#include <cmath>

#include "core/mat4.h"
#include "trace/ray_offset.h"
#include "trace/trace_scene.h"

namespace candela::trace {

inline bool affine_matrix(const Mat4& m) {
  return m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0 && m.m[3][3] == 1;
}

inline AffineColumns affine_columns(const Mat4& m) {
  AffineColumns a;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) a.c[j][i] = i < 3 ? m.m[i][j] : 0;
  return a;
}

// transform_point and transform_vector (core/mat4.h) of an affine matrix, inline and with their
// operations in their order (row i: m0 x + m1 y + m2 z + m3 w), four lanes at once: for a finite
// point the fourth row gives w = 1 and no division.
[[gnu::always_inline]] inline Vec3 affine_point(const AffineColumns& m, Vec3 p) {
  alignas(16) float r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = m.c[0][i] * p.x + m.c[1][i] * p.y + m.c[2][i] * p.z + m.c[3][i] * 1.0f;
  return {r[0], r[1], r[2]};
}
[[gnu::always_inline]] inline Vec3 affine_vector(const AffineColumns& m, Vec3 v) {
  alignas(16) float r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = m.c[0][i] * v.x + m.c[1][i] * v.y + m.c[2][i] * v.z + m.c[3][i] * 0.0f;
  return {r[0], r[1], r[2]};
}

inline Vec3 transform_point_error(const Mat4& m, Vec3 p, Vec3 e) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const float* r = m.m[i];
    out[i] =
        (gamma(3) + 1) * (std::fabs(r[0]) * e.x + std::fabs(r[1]) * e.y + std::fabs(r[2]) * e.z) +
        gamma(3) * (std::fabs(r[0] * p.x) + std::fabs(r[1] * p.y) + std::fabs(r[2] * p.z) +
                    std::fabs(r[3]));
  }
  return out;
}

}  // namespace candela::trace
