// The one rule by which the ray tracers honour additional clipping planes (scene/clip_planes.h):
// a ray o + t d keeps the t where every plane's a x + b y + c z + d >= 0, a single interval
// (the planes' kept sides are half-spaces; their intersection is convex). Every ray is cut
// this way, camera, shadow and secondary rays alike, so a cut-away part neither shows nor
// shadows nor reflects (docs/clip-planes.md).
// In: world-space planes, the ray, and the interval [t0, t1] to narrow. Out: false when nothing
// is left. Sums in double; a ray parallel to a plane is kept or dropped whole by its origin.
#pragma once
#include <algorithm>

#include "core/vec.h"

namespace candela::trace {

inline bool clip_ray_interval(const Vec4* planes, int count, Vec3 o, Vec3 d, float& t0, float& t1) {
  for (int k = 0; k < count; ++k) {
    const Vec4& p = planes[k];
    const double at_origin = double{p.x} * o.x + double{p.y} * o.y + double{p.z} * o.z + p.w;
    const double rate = double{p.x} * d.x + double{p.y} * d.y + double{p.z} * d.z;
    if (rate == 0) {
      if (!(at_origin >= 0)) return false;
      continue;
    }
    const auto t = static_cast<float>(-at_origin / rate);
    if (rate > 0)
      t0 = std::max(t0, t);  // entering the kept side at t
    else
      t1 = std::min(t1, t);  // leaving it at t
  }
  return t0 < t1;
}

}  // namespace candela::trace
