// Cohen-Sutherland and Liang-Barsky line clipping in homogeneous clip space (see clip_line.h).
// Distances to the six planes are inside-positive, as in clip.h, formed in double precision.
#include "raster/geometry/clip_line.h"

#include <cmath>

namespace candela::raster {
namespace {

double homogeneous_distance(const Vec4& p, int i) {
  switch (i) {
    case 0:
      return double{p.w} + p.x;
    case 1:
      return double{p.w} - p.x;
    case 2:
      return double{p.w} + p.y;
    case 3:
      return double{p.w} - p.y;
    case 4:
      return double{p.w} + p.z;
    default:
      return double{p.w} - p.z;
  }
}

Vec4 lerp4(const Vec4& a, const Vec4& b, double t) {
  return {static_cast<float>(a.x + t * (double{b.x} - a.x)),
          static_cast<float>(a.y + t * (double{b.y} - a.y)),
          static_cast<float>(a.z + t * (double{b.z} - a.z)),
          static_cast<float>(a.w + t * (double{b.w} - a.w))};
}

}  // namespace

bool clip_line_homogeneous_cohen_sutherland(Vec4& a, Vec4& b) {
  if (!is_finite(a) || !is_finite(b)) return false;
  uint8_t ca = clip_outcode(a), cb = clip_outcode(b);
  for (int pass = 0; pass < 13; ++pass) {
    if ((ca | cb) == 0) return true;
    if (ca & cb) return false;
    const bool move_a = ca != 0;
    const uint8_t code = move_a ? ca : cb;
    int i = 0;
    while (!(code & (1u << i))) ++i;  // fixed order: left, right, bottom, top, near, far
    Vec4& out = move_a ? a : b;
    const Vec4 in = move_a ? b : a;
    const double d_out = homogeneous_distance(out, i), d_in = homogeneous_distance(in, i);
    if (!std::isfinite(d_out) || !std::isfinite(d_in) || d_in - d_out <= 0) return false;
    out = lerp4(in, out, d_in / (d_in - d_out));
    uint8_t c = clip_outcode(out);
    c &= uint8_t(~(1u << i));  // on the plane up to float rounding: count it as on
    (move_a ? ca : cb) = c;
  }
  return (ca | cb) == 0;
}

// Liang-Barsky's parametric cut of the segment a-b by `count` half-spaces, distance(k, p) >= 0
// inside: shared by the frustum's six planes and the additional clipping planes.
template <class Distance>
bool cut_segment(int count, Distance&& distance, Vec4& a, Vec4& b) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < count; ++k) {
    const double da = distance(k, a), db = distance(k, b);
    if (!(da == da) || !(db == db)) return false;
    if (da < 0 && db < 0) return false;
    if (da >= 0 && db >= 0) continue;
    const double t = da / (da - db);
    if (da < 0)
      t0 = std::fmax(t0, t);
    else
      t1 = std::fmin(t1, t);
    if (t0 > t1) return false;
  }
  const Vec4 a0 = a;
  if (t0 > 0) a = lerp4(a0, b, t0);
  if (t1 < 1) b = lerp4(a0, b, t1);
  return true;
}

bool clip_line_user_planes(const UserClipPlanes& user, Vec4& a, Vec4& b) {
  return cut_segment(
      user.count, [&](int k, const Vec4& p) { return user_clip_distance(user.plane[k], p); }, a, b);
}

bool clip_line_homogeneous_liang_barsky(Vec4& a, Vec4& b) {
  if (!is_finite(a) || !is_finite(b)) return false;
  if (clip_outcode(a) == 0 && clip_outcode(b) == 0) return true;
  return cut_segment(
      6, [](int i, const Vec4& p) { return homogeneous_distance(p, i); }, a, b);
}

}  // namespace candela::raster
