// The item buffer (see item_buffer.h): clip -> window -> setup -> scan the bounding box with
// incremental edge functions -> depth less -> id.
#include "raster/item_buffer.h"

#include <cassert>

#include "core/fixed.h"
#include "raster/geometry/clip.h"
#include "raster/geometry/cull.h"
#include "raster/geometry/viewport.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {
namespace {

// One window-space triangle: orient, set up (no varyings), scan its box. Stepping one pixel
// right adds a * kSubpixelOne to an edge function: the same integers `covers` evaluates.
void draw_window_triangle(ItemBuffer& buf, const WindowVertex& a, const WindowVertex& b,
                          const WindowVertex& c, uint32_t id) {
  const int64_t area = signed_area_fixed(a, b, c);
  if (area == 0) return;  // degenerate after snapping: covers nothing
  TriangleSetup t;
  const Viewport vp{buf.width, buf.height};
  if (!setup_triangle(a, area > 0 ? b : c, area > 0 ? c : b, 0, vp, t)) return;
  const EdgeFunction& e0 = t.edge[0];
  const EdgeFunction& e1 = t.edge[1];
  const EdgeFunction& e2 = t.edge[2];
  const int64_t step0 = e0.a * kSubpixelOne, step1 = e1.a * kSubpixelOne,
                step2 = e2.a * kSubpixelOne;
  const int64_t x0 = pixel_center_fixed(t.min_x);
  for (int j = t.min_y; j <= t.max_y; ++j) {
    const int64_t y = pixel_center_fixed(j);
    int64_t w0 = e0.at(x0, y), w1 = e1.at(x0, y), w2 = e2.at(x0, y);
    const float z_row = eval_plane_row(t.z, t, j);
    const size_t row = size_t(j) * size_t(buf.width);
    for (int i = t.min_x; i <= t.max_x; ++i, w0 += step0, w1 += step1, w2 += step2) {
      if ((w0 | w1 | w2) < 0) continue;  // some edge function negative: outside
      ++buf.fragments;
      const float z = eval_plane_at(t.z, t, z_row, i);
      float& stored = buf.depth[row + size_t(i)];
      if (z < stored) stored = z, buf.id[row + size_t(i)] = id;
    }
  }
}

}  // namespace

void clear_item_buffer(ItemBuffer& buf, int width, int height) {
  assert(width > 0 && width <= kMaxImageSize && height > 0 && height <= kMaxImageSize);
  buf.width = width, buf.height = height;
  const size_t n = size_t(width) * size_t(height);
  buf.id.assign(n, 0);
  buf.depth.assign(n, 1.0f);
  buf.fragments = 0;
}

void draw_item_triangle(ItemBuffer& buf, const Vec4& a, const Vec4& b, const Vec4& c, uint32_t id) {
  if (!is_finite(a) || !is_finite(b) || !is_finite(c)) return;
  const uint8_t oa = clip_outcode(a), ob = clip_outcode(b), oc = clip_outcode(c);
  if (oa & ob & oc) return;  // all three outside one plane
  const Viewport vp{buf.width, buf.height};
  ClipVertex cv[3];
  cv[0].pos = a, cv[1].pos = b, cv[2].pos = c;
  WindowVertex win[kMaxClippedVertices];
  if ((oa | ob | oc) == 0 && to_window(cv[0], vp, 0, win[0]) && to_window(cv[1], vp, 0, win[1]) &&
      to_window(cv[2], vp, 0, win[2])) {
    draw_window_triangle(buf, win[0], win[1], win[2], id);
    return;
  }
  ClippedPolygon poly;
  clip_triangle(cv[0], cv[1], cv[2], 0, oa | ob | oc, poly);
  if (poly.count < 3) return;
  for (int k = 0; k < poly.count; ++k)
    if (!to_window(poly.v[k], vp, 0, win[k])) return;
  for (int k = 1; k + 1 < poly.count; ++k)
    draw_window_triangle(buf, win[0], win[k], win[k + 1], id);
}

}  // namespace candela::raster
