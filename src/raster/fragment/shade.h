// Stage 9, shading a fragment from its interpolated varyings (layouts in draw_state.h):
// colour-carrying modes return the interpolated colour; Phong renormalises the interpolated
// normal and evaluates the Phong model per pixel. Also the face colour of flat shading.
#pragma once
#include <span>

#include "raster/draw_state.h"
#include "raster/geometry/vertex_transform.h"
#include "shading/phong.h"

namespace candela::raster {

// Per-pixel Phong from the interpolated position and normal; `base` is the interpolated base
// colour already multiplied by any colour texture.
inline Color shade_phong_fragment(const DrawState& d, const float* var, Color base, bool front_facing,
                                  std::span<const shading::ShadingLight> lights, Color ambient) {
  const VaryingLayout& l = d.layout;
  const Vec3 p{var[l.position], var[l.position + 1], var[l.position + 2]};
  Vec3 n = normalize(Vec3{var[l.normal], var[l.normal + 1], var[l.normal + 2]});
  const Vec3 v = view_direction(p, d.orthographic);
  if (!front_facing) n = -n;  // the back side of a two-sided surface
  if (!(dot(n, n) > 0.5f)) n = v;
  return shading::phong(*d.material, base, p, n, v, lights, ambient);
}

// One normal per face (from the view-space corners), lit at the centroid. The normal faces the
// viewer for two-sided materials seen from behind.
Color flat_face_color(const DrawState& d, Vec3 p0, Vec3 p1, Vec3 p2, Color base,
                      std::span<const shading::ShadingLight> lights, Color ambient);

}  // namespace candela::raster
