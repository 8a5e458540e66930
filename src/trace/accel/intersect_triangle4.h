// Four watertight ray-triangle tests at once, for any-hit queries (the test of
// intersect_triangle.h, Woop, Benthin and Wald 2013, one triangle per SSE lane; Embree's
// "triangle4" layout). In: a TriangleRay and a Triangle4 (four triangles' vertices as structure
// of arrays, read at the ray's permuted axes; a leaf's last block repeats its last triangle in
// the unused lanes, which changes no any-hit answer). Out: whether some lane's triangle lies at
// 0 < t < t_max. Every lane runs the scalar test's float operations in the same order, and a
// lane whose edge function is exactly zero is decided by the scalar test itself (its double
// fallback), so the answer is the scalar answer bit for bit: still watertight.
#pragma once
#include <emmintrin.h>

#include <cstdint>

#include "trace/accel/intersect_triangle.h"

namespace candela::trace {

struct alignas(16) Triangle4 {
  float p[3][3][4];  // p[vertex][axis][lane]
};
static_assert(sizeof(Triangle4) == 144, "four triangles, 36 bytes each");

// The scalar twin of a lane, for edge cases and tests: the nine floats of the lane's triangle.
inline void triangle4_lane(const Triangle4& t, int lane, float out[9]) {
  for (int v = 0; v < 3; ++v)
    for (int a = 0; a < 3; ++a) out[3 * v + a] = t.p[v][a][lane];
}

// Bit c of the result: lane c is hit (0 < t < t_max).
[[gnu::always_inline]] inline unsigned intersect_triangle4(const TriangleRay& r, const Triangle4& q,
                                                           float t_max) {
  const __m128 ox = _mm_set1_ps(r.ox), oy = _mm_set1_ps(r.oy), oz = _mm_set1_ps(r.oz);
  const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy);
  const auto vx = [&](int v) { return _mm_sub_ps(_mm_load_ps(q.p[v][r.kx]), ox); };
  const auto vy = [&](int v) { return _mm_sub_ps(_mm_load_ps(q.p[v][r.ky]), oy); };
  const auto vz = [&](int v) { return _mm_sub_ps(_mm_load_ps(q.p[v][r.kz]), oz); };
  const __m128 az = vz(0), bz = vz(1), cz = vz(2);
  const __m128 ax = _mm_sub_ps(vx(0), _mm_mul_ps(sx, az)),
               ay = _mm_sub_ps(vy(0), _mm_mul_ps(sy, az));
  const __m128 bx = _mm_sub_ps(vx(1), _mm_mul_ps(sx, bz)),
               by = _mm_sub_ps(vy(1), _mm_mul_ps(sy, bz));
  const __m128 cx = _mm_sub_ps(vx(2), _mm_mul_ps(sx, cz)),
               cy = _mm_sub_ps(vy(2), _mm_mul_ps(sy, cz));
  const __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
  const __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
  const __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
  const __m128 zero = _mm_setzero_ps();
  const __m128 on_edge =
      _mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_cmpeq_ps(v, zero)), _mm_cmpeq_ps(w, zero));
  const __m128 any_neg =
      _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
  const __m128 any_pos =
      _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
  const __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
  const __m128 ts =
      _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(u, az), _mm_mul_ps(v, bz)), _mm_mul_ps(w, cz)),
                 _mm_set1_ps(r.sz));
  const __m128 tmd = _mm_mul_ps(_mm_set1_ps(t_max), det);
  const __m128 pos = _mm_cmpgt_ps(det, zero);
  const __m128 out_pos = _mm_or_ps(_mm_cmple_ps(ts, zero), _mm_cmpge_ps(ts, tmd));
  const __m128 out_neg = _mm_or_ps(_mm_cmpge_ps(ts, zero), _mm_cmple_ps(ts, tmd));
  const __m128 miss = _mm_or_ps(_mm_or_ps(_mm_and_ps(any_neg, any_pos), _mm_cmpeq_ps(det, zero)),
                                _mm_or_ps(_mm_and_ps(pos, out_pos), _mm_andnot_ps(pos, out_neg)));
  const unsigned edge = static_cast<unsigned>(_mm_movemask_ps(on_edge));
  unsigned hit = static_cast<unsigned>(_mm_movemask_ps(miss)) ^ 15u;
  hit &= ~edge;
  for (unsigned e = edge; e != 0; e &= e - 1) [[unlikely]] {
      const int lane = __builtin_ctz(e);
      float p[9];
      triangle4_lane(q, lane, p);
      TriangleHit h;
      if (intersect_triangle(r, p, t_max, h)) hit |= 1u << lane;
    }
  return hit;
}

}  // namespace candela::trace
