// The one rule for where a secondary ray starts (pbrt-v3 section 3.9.5): a hit point p carries
// a per-axis absolute error bound p_error; the origin moves along the geometric normal n by the
// bound's projection on |n|, to the side the new direction w leaves through, and is then
// rounded one ulp further away. The true surface then lies strictly behind the origin, so no
// t_min is needed and a ray can neither re-hit its own surface nor skip a nearby one.
#pragma once
#include <cmath>

#include "trace/ray.h"

namespace candela::trace {

inline Vec3 offset_ray_origin(Vec3 p, Vec3 p_error, Vec3 n, Vec3 w) {
  const float d = dot(abs(n), p_error);
  Vec3 offset = n * d;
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

}  // namespace candela::trace
