// Stage 6a, triangle setup: three counter-clockwise WindowVertex in, a TriangleSetup out:
// integer edge functions with the top-left fill-rule bias folded in, the pixel bounding box
// clipped to the viewport (the scissor), and plane equations for depth, 1/w and varyings/w.
//
// Coverage rule (the one place it lives): pixel (i, j) is covered iff for all three edges
//   E(X, Y) = a*X + b*Y + c >= 0, with X = pixel_center_fixed(i), Y = pixel_center_fixed(j),
// where c already holds the bias: an edge that is not top-left has its c lowered by one, so a
// centre exactly on it (E == 0 before bias) is excluded. For counter-clockwise triangles in
// window coordinates with y up, an edge v0->v1 is
//   top:  horizontal with the interior below it, i.e. dy == 0 and dx < 0;
//   left: going down, i.e. dy < 0.
// This way two triangles sharing an edge never both cover a pixel and never leave a gap.
#pragma once
#include <cstdint>

#include "core/fixed.h"
#include "raster/geometry/viewport.h"

namespace candela::raster {

struct EdgeFunction {
  int64_t a = 0, b = 0, c = 0;  // E(X, Y) = a*X + b*Y + c, X and Y in fixed point
  int64_t at(int64_t x_fixed, int64_t y_fixed) const { return a * x_fixed + b * y_fixed + c; }
};

// An attribute as a plane over pixel indices: the value at the centre of pixel (i, j) is
//   (c + b*(j - y0)) + a*(i - x0)   (float, evaluated in exactly this order),
// with (x0, y0) the lower-left pixel of the triangle's bounding box (TriangleSetup::plane_x0/y0)
// so that c is the value at that pixel's centre and no evaluation extrapolates further than the
// triangle's own size. A row's c + b*(j - y0) is computed once and reused along the row with
// bit-identical results, which every rasterizer's fragment loop does.
struct PlaneEq {
  float a = 0, b = 0, c = 0;
};

struct TriangleSetup {
  EdgeFunction edge[3];
  int32_t x[3], y[3];                  // the snapped vertices, counter-clockwise
  int32_t min_x, min_y, max_x, max_y;  // covered pixels lie in [min, max], inclusive
  int32_t plane_x0, plane_y0;          // origin of the plane equations (see PlaneEq)
  PlaneEq z;                           // window depth, linear in screen space
  PlaneEq inv_w;                       // 1/w, linear in screen space
  // Varying k for k < num_varyings. Not affine: the plane of varying/w (perspective-correct),
  // so a fragment computes var / inv_w. Affine: the plane of the plain varying. Fragment code:
  //   value = affine ? eval(var[k]) : eval(var[k]) / eval(inv_w).
  PlaneEq var[kMaxVaryings];
  // The triangle's plane in view space, n.p = d (set by the pipeline when the depth or
  // distance AOV is wanted): intersected with each pixel's ray for exact depths, free of the
  // sub-pixel snapping that moves the rasterized triangle by up to 1/512 pixel.
  Vec3 view_normal;
  float view_d = 0;
  uint32_t draw = 0;       // which draw call (material, shading) it belongs to
  uint32_t primitive = 0;  // the triangle's index in its mesh (the triangle_id AOV)
  uint8_t num_varyings = 0;
  bool front_facing = true;  // false: a back face kept (two-sided or cull none)
  bool affine = false;       // equal inv_w (bit-exact) at all three vertices
};

// v0, v1, v2 must be counter-clockwise with non-zero area (cull.h classify_face). Edge i runs
// from vertex i to vertex (i+1)%3: a = -dy, b = dx (positive inside), bias in c. The bounding box
// holds the pixels whose centres lie within the vertices' extent, clipped to the viewport.
// Returns false when it is empty (nothing to draw). Sets draw = 0 and front_facing = true; the
// caller sets them. `margin` widens the box by that many pixels on every side (before the
// clip to the viewport): multisampling passes 1, since its samples lie within half a pixel of
// the centres.
bool setup_triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                    int num_varyings, Viewport vp, TriangleSetup& out, int margin = 0);

// Whether the centre of pixel (i, j) is covered: the reference for every rasterizer.
inline bool covers(const TriangleSetup& t, int i, int j) {
  const int64_t X = pixel_center_fixed(i), Y = pixel_center_fixed(j);
  return t.edge[0].at(X, Y) >= 0 && t.edge[1].at(X, Y) >= 0 && t.edge[2].at(X, Y) >= 0;
}

// Plane value at the centre of pixel (i, j).
inline float eval_plane_row(const PlaneEq& p, const TriangleSetup& t, int j) {
  return p.c + p.b * static_cast<float>(j - t.plane_y0);
}
inline float eval_plane_at(const PlaneEq& p, const TriangleSetup& t, float row, int i) {
  return row + p.a * static_cast<float>(i - t.plane_x0);
}
inline float eval_plane(const PlaneEq& p, const TriangleSetup& t, int i, int j) {
  return eval_plane_at(p, t, eval_plane_row(p, t, j), i);
}

}  // namespace candela::raster
