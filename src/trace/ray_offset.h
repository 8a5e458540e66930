// The one rule for where a secondary ray starts (pbrt-v3 section 3.9.5, made never-zero): a hit
// point p carries a per-axis absolute error bound p_error (surface_point folds in the rounding
// of the intersection test and of the world-to-object transform of the next ray's origin); the
// origin moves along the geometric normal n by the bound's projection on |n|, but at least by
// kOffsetFloor relative to p's largest coordinate, to the side the new direction w leaves
// through, and is then rounded one ulp further away. The floor is what keeps a point on a
// coordinate plane (an error bound of exactly 0 on that axis) from starting its ray on its own
// surface, and it covers points with no tracked bound (light samples, photon emission). The
// true surface then lies strictly behind the origin, so no t_min is needed.
// A ray between two surface points (shadow rays to a light sample) offsets both ends by the same
// rule and stops kSegmentMargin short of the far end, relative to the segment's length.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "trace/ray.h"

namespace candela::trace {

constexpr float kOffsetFloor = gamma(16);
constexpr float kSegmentMargin = gamma(16);

// The distance along n that the rule moves p: never zero.
inline float offset_distance(Vec3 p, Vec3 p_error, Vec3 n) {
  const Vec3 a = abs(p);
  const float floor = kOffsetFloor * std::max({a.x, a.y, a.z});
  return std::max({dot(abs(n), p_error), floor, std::numeric_limits<float>::min()});
}

inline Vec3 offset_ray_origin(Vec3 p, Vec3 p_error, Vec3 n, Vec3 w) {
  Vec3 offset = n * offset_distance(p, p_error, n);
  if (dot(w, n) < 0) offset = -offset;
  Vec3 po = p + offset;
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0)
      po[i] = std::nextafter(po[i], kInfinity);
    else if (offset[i] < 0)
      po[i] = std::nextafter(po[i], -kInfinity);
  }
  return po;
}

// A point with no tracked error bound (a sampled light point, a photon's start): the floor alone.
inline Vec3 offset_ray_origin(Vec3 p, Vec3 n, Vec3 w) {
  return offset_ray_origin(p, Vec3{}, n, w);
}

// The ray from surface point p (bound p_error, geometric normal n) to the point q with normal
// qn (no tracked bound), both ends offset toward each other: it hits what lies strictly between.
inline Ray ray_between(Vec3 p, Vec3 p_error, Vec3 n, Vec3 q, Vec3 qn) {
  Ray r;
  r.o = offset_ray_origin(p, p_error, n, q - p);
  r.d = offset_ray_origin(q, qn, p - q) - r.o;
  r.t_max = 1 - kSegmentMargin;
  return r;
}

}  // namespace candela::trace
