// Stage 7, interpolation at pixel centres: screen-linear for depth, perspective-correct for the
// varyings (the planes hold var/w; dividing by the interpolated 1/w recovers var). When all
// three vertices share one w (TriangleSetup::affine) the planes hold var itself.
// Work is split by row: RowInterpolator::begin_row(j) evaluates every plane's row term once,
// and each pixel adds its column term (triangle_setup.h), so values are bit-identical however a
// rasterizer walks the pixels.
#pragma once
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct RowInterpolator {
  const TriangleSetup& t;
  float z_row = 0, inv_w_row = 0;
  float var_row[kMaxVaryings] = {};

  void begin_row(int j) {
    z_row = eval_plane_row(t.z, t, j);
    inv_w_row = eval_plane_row(t.inv_w, t, j);
    for (int k = 0; k < t.num_varyings; ++k) var_row[k] = eval_plane_row(t.var[k], t, j);
  }
  float depth(int i) const { return eval_plane_at(t.z, t, z_row, i); }
  void varyings(int i, float* out) const {
    const int n = t.num_varyings;
    const float fi = static_cast<float>(i - t.plane_x0);
    if (t.affine) {
      for (int k = 0; k < n; ++k) out[k] = var_row[k] + t.var[k].a * fi;
      return;
    }
    const float w = 1.0f / (inv_w_row + t.inv_w.a * fi);
    for (int k = 0; k < n; ++k) out[k] = (var_row[k] + t.var[k].a * fi) * w;
  }
  // Screen-space derivatives of varying k (value v at pixel i of this row), analytic from the
  // planes: with V = v/w and Q = 1/w linear, dv/dx = (dV/dx - v dQ/dx) / Q (and so for y).
  void derivatives(int i, int k, float v, float& d_dx, float& d_dy) const {
    if (t.affine) {
      d_dx = t.var[k].a, d_dy = t.var[k].b;
      return;
    }
    const float q = eval_plane_at(t.inv_w, t, inv_w_row, i);
    d_dx = (t.var[k].a - v * t.inv_w.a) / q;
    d_dy = (t.var[k].b - v * t.inv_w.b) / q;
  }
};

}  // namespace candela::raster
