// Stage 6a, triangle setup. In: three counter-clockwise WindowVertex (fixed-point x, y; y up),
// non-zero area. Out: a TriangleSetup (see triangle_setup.h for the coverage rule).
//
// Edge i runs from vertex i to vertex (i+1)%3 with (dx, dy) = v[i+1] - v[i]. Its function is the
// 2D cross product of the edge direction with (P - v[i]):
//   E(X, Y) = dx*(Y - y_i) - dy*(X - x_i)  =>  a = -dy, b = dx, c = x_i*y_{i+1} - x_{i+1}*y_i,
// positive to the left of the edge, i.e. inside a counter-clockwise triangle. The top-left rule
// (top: dy == 0 && dx < 0, left: dy < 0) is folded into c: other edges get c -= 1, which, since
// a, b, X, Y are integers, turns E >= 0 into E > 0 for them.
// Plane equations: value(p) = f0 + a*(px - x0) + b*(py - y0) in pixels, solved in double from the
// values at the three (snapped) vertices by Cramer's rule, stored as float.
#include "raster/rasterize/triangle_setup.h"

#include <algorithm>
#include <cassert>

#include "core/fixed.h"

namespace candela::raster {
namespace {

EdgeFunction make_edge(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  const int64_t dx = int64_t{x1} - x0, dy = int64_t{y1} - y0;
  EdgeFunction e;
  e.a = -dy;
  e.b = dx;
  e.c = int64_t{x0} * y1 - int64_t{x1} * y0;
  const bool top = dy == 0 && dx < 0;
  const bool left = dy < 0;
  if (!top && !left) e.c -= 1;
  return e;
}

// Smallest pixel index whose centre is >= lo and largest whose centre is <= hi (fixed point).
int64_t first_center_at_or_above(int64_t lo) {
  return ceil_div(lo - kSubpixelHalf, kSubpixelOne);
}
int64_t last_center_at_or_below(int64_t hi) {
  return floor_div(hi - kSubpixelHalf, kSubpixelOne);
}

}  // namespace

bool setup_triangle(const WindowPos& v0, const float* var0, const WindowPos& v1, const float* var1,
                    const WindowPos& v2, const float* var2, int num_varyings, Viewport vp,
                    TriangleSetup& out, int margin) {
  assert(num_varyings >= 0 && num_varyings <= kMaxVaryings);
  assert(int64_t{v1.x - v0.x} * (v2.y - v0.y) - int64_t{v2.x - v0.x} * (v1.y - v0.y) > 0 &&
         "setup_triangle needs a counter-clockwise triangle with non-zero area");
  const WindowPos* v[3] = {&v0, &v1, &v2};

  // Bounding box of the pixel centres the triangle can cover, clipped to the viewport.
  const int64_t xmin = std::min({v0.x, v1.x, v2.x}), xmax = std::max({v0.x, v1.x, v2.x});
  const int64_t ymin = std::min({v0.y, v1.y, v2.y}), ymax = std::max({v0.y, v1.y, v2.y});
  const int64_t min_x = std::max<int64_t>(first_center_at_or_above(xmin) - margin, 0);
  const int64_t min_y = std::max<int64_t>(first_center_at_or_above(ymin) - margin, 0);
  const int64_t max_x = std::min<int64_t>(last_center_at_or_below(xmax) + margin, vp.width - 1);
  const int64_t max_y = std::min<int64_t>(last_center_at_or_below(ymax) + margin, vp.height - 1);
  if (min_x > max_x || min_y > max_y) return false;
  out.min_x = static_cast<int32_t>(min_x);
  out.min_y = static_cast<int32_t>(min_y);
  out.max_x = static_cast<int32_t>(max_x);
  out.max_y = static_cast<int32_t>(max_y);

  for (int i = 0; i < 3; ++i) {
    const WindowPos& p = *v[i];
    const WindowPos& q = *v[(i + 1) % 3];
    out.x[i] = p.x;
    out.y[i] = p.y;
    out.edge[i] = make_edge(p.x, p.y, q.x, q.y);
  }

  // Plane solve: [dx1 dy1; dx2 dy2] [a; b] = [f1 - f0; f2 - f0], offsets in pixels.
  constexpr double kInvOne = 1.0 / kSubpixelOne;
  const double dx1 = (v1.x - v0.x) * kInvOne, dy1 = (v1.y - v0.y) * kInvOne;
  const double dx2 = (v2.x - v0.x) * kInvOne, dy2 = (v2.y - v0.y) * kInvOne;
  const double inv_det = 1.0 / (dx1 * dy2 - dx2 * dy1);
  // c is the value at the centre of the plane origin (the bounding box's lower-left pixel),
  // from the rounded gradients so that the float plane passes through vertex 0 as closely as
  // float allows.
  // Independent of `margin`, so that multisampled and single-sampled setups of one triangle
  // interpolate bit-identically.
  out.plane_x0 =
      static_cast<int32_t>(std::clamp<int64_t>(first_center_at_or_above(xmin), 0, vp.width - 1));
  out.plane_y0 =
      static_cast<int32_t>(std::clamp<int64_t>(first_center_at_or_above(ymin), 0, vp.height - 1));
  const double ref_x = v0.x * kInvOne - (out.plane_x0 + 0.5),
               ref_y = v0.y * kInvOne - (out.plane_y0 + 0.5);
  auto plane = [&](double f0, double f1, double f2) {
    const double d1 = f1 - f0, d2 = f2 - f0;
    PlaneEq p;
    p.a = static_cast<float>((d1 * dy2 - d2 * dy1) * inv_det);
    p.b = static_cast<float>((dx1 * d2 - dx2 * d1) * inv_det);
    p.c = static_cast<float>(f0 - double{p.a} * ref_x - double{p.b} * ref_y);
    return p;
  };

  out.z = plane(v0.z, v1.z, v2.z);
  out.inv_w = plane(v0.inv_w, v1.inv_w, v2.inv_w);
  // Equal w everywhere (orthographic, or a screen-parallel triangle): 1/w is constant, so the
  // varyings are affine in screen space and the planes hold them undivided.
  out.affine = v0.inv_w == v1.inv_w && v1.inv_w == v2.inv_w;
  for (int k = 0; k < num_varyings; ++k) {
    if (out.affine) {
      out.var[k] = plane(var0[k], var1[k], var2[k]);
    } else {
      out.var[k] =
          plane(double{var0[k]} * v0.inv_w, double{var1[k]} * v1.inv_w, double{var2[k]} * v2.inv_w);
    }
  }
  out.num_varyings = static_cast<uint8_t>(num_varyings);
  out.draw = 0;
  out.front_facing = true;
  return true;
}

}  // namespace candela::raster
