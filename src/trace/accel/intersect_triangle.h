// Watertight ray-triangle intersection (Woop, Benthin and Wald 2013, "Watertight ray/triangle
// intersection", JCGT 2(1)). The ray is sheared so that it runs along +z through the origin;
// the 2D edge functions U, V, W of the sheared triangle are then evaluated in float and, when
// one is exactly zero, again in double, so an edge shared by two triangles gives both the same
// value of opposite sign: a ray never slips between them. Both faces are hit. A hit needs
// 0 < t < t_max. U, V, W / det are the barycentrics of p0, p1, p2. The triangle may come as
// three Vec3 or as nine packed floats (p0 p1 p2, x y z each: the accelerators' leaf layout,
// read at the ray's permuted axes directly); both give bit-identical results.
#pragma once
#include <cmath>

#include "trace/ray.h"

namespace candela::trace {

// The per-ray part: the axis of the largest direction component becomes z (kx, ky keep the
// winding), and the shear that maps the direction onto +z.
struct TriangleRay {
  Vec3 o;
  int kx = 0, ky = 1, kz = 2;
  float sx = 0, sy = 0, sz = 1;
  float ox = 0, oy = 0, oz = 0;  // o[kx], o[ky], o[kz]
};

inline TriangleRay make_triangle_ray(Vec3 o, Vec3 d) {
  TriangleRay r;
  r.o = o;
  const Vec3 a = abs(d);
  r.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  if (d[r.kz] < 0) std::swap(r.kx, r.ky);
  r.sx = d[r.kx] / d[r.kz];
  r.sy = d[r.ky] / d[r.kz];
  r.sz = 1.0f / d[r.kz];
  r.ox = o[r.kx], r.oy = o[r.ky], r.oz = o[r.kz];
  return r;
}

struct TriangleHit {
  float t = kInfinity;
  float b0 = 0, b1 = 0, b2 = 0;
};

// The test on the triangle's vertices relative to the origin, in the ray's axis order
// (a = p0 - o etc.: x, y along kx, ky; z along kz).
[[gnu::always_inline]] inline bool intersect_sheared(const TriangleRay& r, float ax0, float ay0,
                                                     float az0, float bx0, float by0, float bz0,
                                                     float cx0, float cy0, float cz0, float t_max,
                                                     TriangleHit& hit) {
  const float ax = ax0 - r.sx * az0, ay = ay0 - r.sy * az0;
  const float bx = bx0 - r.sx * bz0, by = by0 - r.sy * bz0;
  const float cx = cx0 - r.sx * cz0, cy = cy0 - r.sy * cz0;
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0 || v == 0 || w == 0) [[unlikely]] {
    // The edge function is on the edge in float: decide it exactly enough in double.
    u = static_cast<float>(double(cx) * by - double(cy) * bx);
    v = static_cast<float>(double(ax) * cy - double(ay) * cx);
    w = static_cast<float>(double(bx) * ay - double(by) * ax);
  }
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
  const float det = u + v + w;
  if (det == 0) return false;
  const float t_scaled = (u * az0 + v * bz0 + w * cz0) * r.sz;
  if (det > 0 ? (t_scaled <= 0 || t_scaled >= t_max * det)
              : (t_scaled >= 0 || t_scaled <= t_max * det))
    return false;
  const float inv = 1.0f / det;
  hit.t = t_scaled * inv;
  hit.b0 = u * inv;
  hit.b1 = v * inv;
  hit.b2 = w * inv;
  return true;
}

[[gnu::always_inline]] inline bool intersect_triangle(const TriangleRay& r, Vec3 p0, Vec3 p1,
                                                      Vec3 p2, float t_max, TriangleHit& hit) {
  const Vec3 a = p0 - r.o, b = p1 - r.o, c = p2 - r.o;
  return intersect_sheared(r, a[r.kx], a[r.ky], a[r.kz], b[r.kx], b[r.ky], b[r.kz], c[r.kx],
                           c[r.ky], c[r.kz], t_max, hit);
}

// p: nine floats, p0 p1 p2 with x y z each.
[[gnu::always_inline]] inline bool intersect_triangle(const TriangleRay& r, const float* p,
                                                      float t_max, TriangleHit& hit) {
  const int x = r.kx, y = r.ky, z = r.kz;
  return intersect_sheared(r, p[x] - r.ox, p[y] - r.oy, p[z] - r.oz, p[3 + x] - r.ox,
                           p[3 + y] - r.oy, p[3 + z] - r.oz, p[6 + x] - r.ox, p[6 + y] - r.oy,
                           p[6 + z] - r.oz, t_max, hit);
}

}  // namespace candela::trace
