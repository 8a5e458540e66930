// Stages 2 and 3, culling.
// Object culling: the six planes of the view volume are read off the rows r0..r3 of
// clip_from_space (Gribb and Hartmann, "Fast extraction of viewing frustum planes from the
// world-view-projection matrix", 2001): left r3 + r0, right r3 - r0, bottom r3 + r1,
// top r3 - r1, near r3 + r2, far r3 - r2, each normalised so n.p + d is a distance in that
// space. A bounding sphere is Outside when it lies wholly behind one plane (d < -r), Inside
// when wholly in front of all six (d >= r), else Intersecting. The test is conservative: a
// sphere near a frustum corner may be called Intersecting although it misses the volume.
// Triangle culling: twice the signed area of the snapped window triangle, exact in int64
// (positive: counter-clockwise, y up). Zero area is degenerate and always dropped; the sign
// with the front-face convention gives the facing, and the cull mode drops one side unless
// the material is two-sided. Small triangles are never culled for being small.
#include "raster/geometry/cull.h"

#include <cmath>

namespace candela::raster {

Frustum frustum_planes(const Mat4& clip_from_space) {
  const auto& m = clip_from_space.m;
  Frustum f;
  for (int i = 0; i < 6; ++i) {
    const int row = i / 2;
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    double p[4];
    for (int k = 0; k < 4; ++k) p[k] = static_cast<double>(m[3][k]) + sign * m[row][k];
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    // A zero normal (a degenerate projection) cannot be normalised; the plane then tests only
    // the sign of d, for every point alike.
    const double s = len > 0 ? 1.0 / len : 1.0;
    f[i].n = {static_cast<float>(p[0] * s), static_cast<float>(p[1] * s),
              static_cast<float>(p[2] * s)};
    f[i].d = static_cast<float>(p[3] * s);
  }
  return f;
}

Containment classify_sphere(const Frustum& frustum, const Sphere& s) {
  if (!is_finite(s.center) || !std::isfinite(s.radius)) return Containment::Intersecting;
  bool inside = true;
  for (const Plane& p : frustum) {
    const float dist = dot(p.n, s.center) + p.d;
    if (dist < -s.radius) return Containment::Outside;
    if (!(dist >= s.radius)) inside = false;  // NaN (non-finite planes) proves nothing
  }
  return inside ? Containment::Inside : Containment::Intersecting;
}

int64_t signed_area_fixed(const WindowPos& a, const WindowPos& b, const WindowPos& c) {
  const int64_t abx = int64_t{b.x} - a.x, aby = int64_t{b.y} - a.y;
  const int64_t acx = int64_t{c.x} - a.x, acy = int64_t{c.y} - a.y;
  return abx * acy - aby * acx;
}

FaceResult classify_face(const WindowPos& a, const WindowPos& b, const WindowPos& c, CullMode cull,
                         FrontFace front_face, bool two_sided) {
  const int64_t area = signed_area_fixed(a, b, c);
  if (area == 0) return FaceResult::Degenerate;
  const bool ccw = area > 0;
  const bool front = (front_face == FrontFace::CounterClockwise) ? ccw : !ccw;
  if (!two_sided && ((cull == CullMode::Back && !front) || (cull == CullMode::Front && front)))
    return FaceResult::Culled;
  return front ? FaceResult::Front : FaceResult::Back;
}

}  // namespace candela::raster
