// Watertight ray-triangle intersection (Woop, Benthin and Wald 2013, "Watertight ray/triangle
// intersection", JCGT 2(1)). The ray is sheared so that it runs along +z through the origin;
// the 2D edge functions U, V, W of the sheared triangle are then evaluated in float and, when
// one is exactly zero, again in double, so an edge shared by two triangles gives both the same
// value of opposite sign: a ray never slips between them. Both faces are hit. A hit needs
// 0 < t < t_max. U, V, W / det are the barycentrics of p0, p1, p2.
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
  return r;
}

struct TriangleHit {
  float t = kInfinity;
  float b0 = 0, b1 = 0, b2 = 0;
};

[[gnu::always_inline]] inline bool intersect_triangle(const TriangleRay& r, Vec3 p0, Vec3 p1, Vec3 p2, float t_max,
                               TriangleHit& hit) {
  const Vec3 a = p0 - r.o, b = p1 - r.o, c = p2 - r.o;
  const float az0 = a[r.kz], bz0 = b[r.kz], cz0 = c[r.kz];
  const float ax = a[r.kx] - r.sx * az0, ay = a[r.ky] - r.sy * az0;
  const float bx = b[r.kx] - r.sx * bz0, by = b[r.ky] - r.sy * bz0;
  const float cx = c[r.kx] - r.sx * cz0, cy = c[r.ky] - r.sy * cz0;
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0 || v == 0 || w == 0) {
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

}  // namespace candela::trace
