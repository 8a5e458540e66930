// Stage 4, homogeneous clipping (Sutherland and Hodgman, "Reentrant polygon clipping", 1974;
// in clip space before the divide, as Blinn and Newell, "Clipping using homogeneous
// coordinates", 1978).
// In: a triangle of ClipVertex in clip space and a mask of planes to clip against.
// Out: a convex polygon of 0 or 3..9 vertices in the input's winding, every vertex inside the
// selected planes up to round-off.
// Rules:
//  - inside means d >= 0 (a vertex on a plane is kept); a NaN distance is outside, and
//    clip_outcode marks a point with any NaN coordinate outside all six planes;
//  - a new vertex is interpolated from the inside vertex toward the outside one with
//    t = d_in / (d_in - d_out) (Masked Occlusion Culling's symmetric clip), so two triangles
//    sharing an edge get bit-identical vertices whichever way they traverse it;
//  - the new vertex is then put exactly on a frustum plane (x = -w for the left plane, ...), so
//    the clipped coordinate is exactly +-1 in NDC; on an additional plane it stays where the
//    interpolation put it (within rounding of the plane), which is the same in both triangles;
//  - additional planes (indices 6..13 here) are clipped after the frustum's, in their order, by
//    the same pass, their distances the double dot product of clip.h;
//  - a triangle with a non-finite position is degenerate data and is dropped (count 0).
// For a perspective projection with near > 0, w + z >= 0 is equivalent to w >= near, so every
// vertex leaving the near clip has w > 0, including triangles that cross the eye plane.
#include "raster/geometry/clip.h"

#include <cassert>
#include <cmath>

namespace candela::raster {

namespace {

void copy_vertex(const ClipVertex& from, int num_varyings, ClipVertex& to) {
  to.pos = from.pos;
  for (int k = 0; k < num_varyings; ++k) to.var[k] = from.var[k];
}

// Frustum planes 0..5 (clip_distance, exact in double), then additional plane index - 6.
double plane_distance(const Vec4& p, int index, const UserClipPlanes& user) {
  return index < 6 ? double{clip_distance(p, index)} : user_clip_distance(user.plane[index - 6], p);
}

// The point where the edge from `in` (d_in > 0) to `out` (d_out < 0) meets plane `index`.
// Evaluated in double and rounded once, so its only inputs are the two endpoints: the same
// edge gives the same bits in every triangle that owns it.
ClipVertex intersect(const ClipVertex& in, double d_in, const ClipVertex& out, double d_out,
                     int index, int num_varyings) {
  const double t = d_in / (d_in - d_out);
  const auto lerp = [t](float a, float b) {
    return static_cast<float>(a + (static_cast<double>(b) - a) * t);
  };
  ClipVertex r;
  r.pos = {lerp(in.pos.x, out.pos.x), lerp(in.pos.y, out.pos.y), lerp(in.pos.z, out.pos.z),
           lerp(in.pos.w, out.pos.w)};
  // On a frustum plane exactly: c = -w for w + c >= 0, c = w for w - c >= 0.
  const float on_plane = (index % 2 == 0) ? -r.pos.w : r.pos.w;
  if (index / 2 == 0)
    r.pos.x = on_plane;
  else if (index / 2 == 1)
    r.pos.y = on_plane;
  else if (index / 2 == 2)
    r.pos.z = on_plane;
  for (int k = 0; k < num_varyings; ++k) r.var[k] = lerp(in.var[k], out.var[k]);
  return r;
}

// One Sutherland-Hodgman pass: polygon `src` (n vertices) against plane `index` into `dst`.
int clip_against_plane(const ClipVertex* src, int n, int index, const UserClipPlanes& user,
                       int num_varyings, ClipVertex* dst) {
  int m = 0;
  const auto emit = [&](const ClipVertex& v) {
    // A convex polygon gains at most one vertex per plane: 3 + 6 + 8 = kMaxClippedVertices.
    assert(m < kMaxClippedVertices);
    dst[m++] = v;
  };
  for (int i = 0; i < n; ++i) {
    const ClipVertex& cur = src[i];
    const ClipVertex& next = src[i + 1 == n ? 0 : i + 1];
    const double d_cur = plane_distance(cur.pos, index, user);
    const double d_next = plane_distance(next.pos, index, user);
    const bool in_cur = d_cur >= 0, in_next = d_next >= 0;
    if (in_cur) emit(cur);
    // A crossing whose inside end lies on the plane (d == 0) is that end itself, already
    // emitted (or about to be); skipping it keeps duplicates out.
    if (in_cur && !in_next && d_cur > 0)
      emit(intersect(cur, d_cur, next, d_next, index, num_varyings));
    else if (!in_cur && in_next && d_next > 0)
      emit(intersect(next, d_next, cur, d_cur, index, num_varyings));
  }
  return m;
}

}  // namespace

void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int num_varyings,
                   uint8_t planes, const UserClipPlanes& user, uint8_t user_planes,
                   ClippedPolygon& out) {
  assert(num_varyings >= 0 && num_varyings <= kMaxVaryings);
  out.count = 0;
  if (!is_finite(a.pos) || !is_finite(b.pos) || !is_finite(c.pos)) return;

  // Ping-pong between out.v and a scratch buffer; the last pass must land in out.v.
  ClipVertex scratch[kMaxClippedVertices];
  int passes = 0;
  // Planes 0..5 the frustum's (mask `planes`), 6..13 the additional ones (mask `user_planes`).
  assert(user.count >= 0 && user.count <= kMaxUserClipPlanes);
  const uint32_t user_mask = user_planes & ((1u << user.count) - 1);
  const uint32_t all = (planes & kClipAll) | (user_mask << 6);
  for (int i = 0; i < 6 + kMaxUserClipPlanes; ++i) passes += (all >> i) & 1;
  ClipVertex* src = (passes % 2 == 0) ? out.v : scratch;
  ClipVertex* dst = (passes % 2 == 0) ? scratch : out.v;

  copy_vertex(a, num_varyings, src[0]);
  copy_vertex(b, num_varyings, src[1]);
  copy_vertex(c, num_varyings, src[2]);
  int n = 3;
  for (int i = 0; i < 6 + kMaxUserClipPlanes && n > 0; ++i) {
    if (!(all & (1u << i))) continue;
    n = clip_against_plane(src, n, i, user, num_varyings, dst);
    ClipVertex* t = src;
    src = dst;
    dst = t;
  }
  // Early exit (n == 0) may leave the result in the scratch buffer; it is empty then anyway.
  out.count = n >= 3 ? n : 0;
  assert(out.count == 0 || src == out.v);
}

}  // namespace candela::raster
