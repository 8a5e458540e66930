// Four triangles in one block, the leaf layout of the wide BVH and of every mesh structure
// (Embree's "triangle4"): their vertices as structure of arrays, read at the ray's permuted axes.
// The SIMD test of a block (wide_traverse.cpp) runs, lane by lane, the float operations of the
// scalar watertight test (intersect_triangle.h, Woop, Benthin and Wald 2013) in the same order,
// with no fused multiply-add, and a lane whose edge function is exactly zero is decided by the
// scalar test itself (its double fallback), so every lane's answer is the scalar answer bit for
// bit, on every ISA: still watertight. A block's unused lanes repeat a triangle of the same leaf,
// which changes no answer. triangle4_any_scalar is the twin the tests compare the kernel with.
#pragma once
#include <cstdint>

#include "trace/accel/intersect_triangle.h"

namespace candela::trace {

struct alignas(16) Triangle4 {
  float p[3][3][4];  // p[vertex][axis][lane]
};
static_assert(sizeof(Triangle4) == 144, "four triangles, 36 bytes each");

// The nine floats of a lane's triangle (p0 p1 p2, x y z each), for the scalar test.
inline void triangle4_lane(const Triangle4& t, int lane, float out[9]) {
  for (int v = 0; v < 3; ++v)
    for (int a = 0; a < 3; ++a) out[3 * v + a] = t.p[v][a][lane];
}

inline Vec3 triangle4_vertex(const Triangle4& t, int lane, int v) {
  return {t.p[v][0][lane], t.p[v][1][lane], t.p[v][2][lane]};
}

inline void set_triangle4_lane(Triangle4& t, int lane, Vec3 p0, Vec3 p1, Vec3 p2) {
  const Vec3 p[3] = {p0, p1, p2};
  for (int v = 0; v < 3; ++v)
    for (int a = 0; a < 3; ++a) t.p[v][a][lane] = p[v][a];
}

// Bit c of the result: lane c is hit (0 < t < t_max), by the scalar test.
inline unsigned triangle4_any_scalar(const TriangleRay& r, const Triangle4& q, float t_max) {
  unsigned hit = 0;
  for (int lane = 0; lane < 4; ++lane) {
    float p[9];
    triangle4_lane(q, lane, p);
    TriangleHit h;
    if (intersect_triangle(r, p, t_max, h)) hit |= 1u << lane;
  }
  return hit;
}

}  // namespace candela::trace
