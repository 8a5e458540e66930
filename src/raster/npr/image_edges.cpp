// Depth and normal discontinuities (see image_edges.h).
#include "raster/npr/image_edges.h"

#include <cmath>

namespace candela::raster::npr {

std::vector<uint8_t> detect_image_edges(const Framebuffer& fb, const DepthRow& row,
                                        float depth_threshold, float crease_angle_deg) {
  std::vector<uint8_t> mask(fb.depth.size(), 0);
  // The planar quantity per slot, 0 on background.
  std::vector<float> depth(fb.depth.size());
  for (size_t i = 0; i < depth.size(); ++i)
    depth[i] = fb.depth[i] < 1 ? planar_depth(row, fb.depth[i]) : 0.0f;
  const bool normals = !fb.aov.normal_view[0].empty();
  const float cos_crease = std::cos(radians(crease_angle_deg));
  const int w = fb.width, h = fb.height;
  const auto inv = [&](int x, int y) { return depth[fb.index(x, y)]; };
  const auto normal = [&](int x, int y) {
    const size_t i = fb.index(x, y);
    return Vec3{fb.aov.normal_view[0][i], fb.aov.normal_view[1][i], fb.aov.normal_view[2][i]};
  };
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
  constexpr int kDirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = fb.index(x, y);
      if (!(depth[i] > 0)) continue;
      const float uc = inv(x, y);
      bool edge = false;
      for (const auto& d : kDirs) {
        const int ax = x - d[0], ay = y - d[1], bx = x + d[0], by = y + d[1];
        if (!inside(ax, ay) || !inside(bx, by)) continue;
        if (std::abs(inv(ax, ay) - 2 * uc + inv(bx, by)) > depth_threshold * uc) {
          edge = true;
          break;
        }
      }
      if (!edge && normals && x + 1 < w && y + 1 < h) {
        // Roberts cross over the cell (x, y) .. (x + 1, y + 1), among its surface pixels.
        const auto differ = [&](int x0, int y0, int x1, int y1) {
          if (!(depth[fb.index(x0, y0)] > 0) || !(depth[fb.index(x1, y1)] > 0)) return false;
          return dot(normal(x0, y0), normal(x1, y1)) < cos_crease;
        };
        edge = differ(x, y, x + 1, y + 1) || differ(x + 1, y, x, y + 1);
      }
      mask[i] = edge;
    }
  return mask;
}

size_t paint_mask(Framebuffer& fb, const std::vector<uint8_t>& mask, Color color) {
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) fb.r[i] = color.x, fb.g[i] = color.y, fb.b[i] = color.z, ++n;
  return n;
}

}  // namespace candela::raster::npr
