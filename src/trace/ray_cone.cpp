// Ray-cone texture level of detail (see ray_cone.h).
#include "trace/ray_cone.h"

#include <algorithm>
#include <cmath>

namespace candela::trace {

// Grazing hits: |cos| is clamped here so that lambda stays finite (about 20 levels past the
// footprint of a head-on hit, beyond any mip chain).
constexpr float kMinCos = 1e-6f;

CameraCone make_camera_cone(const CameraRays& c) {
  CameraCone cone;
  if (c.orthographic) {
    cone.ortho_width = 2 * c.rays.inv_p11 / c.height;  // the window's height / image height
    return cone;
  }
  cone.spread = std::atan(2 * c.rays.inv_p11 / c.height);
  cone.eye = {c.world_from_view.m[0][3], c.world_from_view.m[1][3], c.world_from_view.m[2][3]};
  return cone;
}

float cone_texture_lod(const scene::Texture& tex, Vec3 dpdu, Vec3 dpdv, float width,
                       float cos_theta) {
  if (tex.levels.empty() || !(width > 0)) return 0;
  const float top = static_cast<float>(tex.levels.size() - 1);
  const float world_per_uv = length(cross(dpdu, dpdv));
  if (!(world_per_uv > 0) || !std::isfinite(world_per_uv)) return top;
  const float texels =
      static_cast<float>(tex.levels[0].width) * static_cast<float>(tex.levels[0].height);
  const float delta = 0.5f * std::log2(texels / world_per_uv);
  return delta + std::log2(width / std::max(std::fabs(cos_theta), kMinCos));
}

}  // namespace candela::trace
