// Stage 9, shading a fragment from its interpolated varyings (layouts in draw_state.h):
// colour-carrying modes return the interpolated colour; Phong renormalises the interpolated
// normal and evaluates the Phong model per pixel, with the material's specular terms or, under
// a metal-roughness texture, the per-fragment ones (shading/metal_roughness.h), and the ambient
// term times the occlusion texture's factor; a glTF material (MetalRoughnessModel without
// transmission) by the glTF BRDF instead. Also the face colour of flat shading.
#pragma once
#include <algorithm>
#include <cmath>
#include <span>

#include "raster/draw_state.h"
#include "raster/geometry/vertex_transform.h"
#include "shading/gltf_brdf.h"
#include "shading/normal_map.h"
#include "shading/phong.h"

namespace candela::raster {

// The interpolated view-space normal, renormalised, flipped for the back of a two-sided surface,
// facing the viewer when degenerate.
inline Vec3 fragment_normal(const DrawState& d, const float* var, bool front_facing) {
  const VaryingLayout& l = d.layout;
  const Vec3 p{var[l.position], var[l.position + 1], var[l.position + 2]};
  Vec3 n = normalize(Vec3{var[l.normal], var[l.normal + 1], var[l.normal + 2]});
  if (!front_facing) n = -n;
  if (!(dot(n, n) > 0.5f)) n = view_direction(p, d.orthographic);
  return n;
}

// Normal mapping without stored tangents: the tangent frame from the screen-space derivatives
// of position and uv (the "cotangent frame" of Schueler 2006 / Mikkelsen's surface gradient),
// the tangent-space texel in [0, 1]^3 mapped to [-1, 1]^3.
inline Vec3 perturb_normal(Vec3 n, Vec3 dp_dx, Vec3 dp_dy, Vec2 duv_dx, Vec2 duv_dy, Vec3 texel) {
  const Vec3 dp2perp = cross(dp_dy, n), dp1perp = cross(n, dp_dx);
  const Vec3 t = dp2perp * duv_dx.x + dp1perp * duv_dy.x;
  const Vec3 b = dp2perp * duv_dx.y + dp1perp * duv_dy.y;
  const float scale2 = std::max(dot(t, t), dot(b, b));
  if (!(scale2 > 0)) return n;  // no uv variation: no frame
  return shading::apply_normal_map(t, b, n, 1.0f / std::sqrt(scale2), texel);
}

// Per-pixel Phong (or toon) at the interpolated position with shading normal n; `base` is the
// interpolated base colour already multiplied by any colour texture.
inline Color shade_phong_fragment(const DrawState& d, const float* var, Color base, Vec3 n,
                                  std::span<const shading::ShadingLight> lights, Color ambient) {
  const VaryingLayout& l = d.layout;
  const Vec3 p{var[l.position], var[l.position + 1], var[l.position + 2]};
  return lit_color(d, base, p, n, view_direction(p, d.orthographic), lights, ambient);
}

// The same with per-fragment specular terms and ambient occlusion (metal-roughness and
// occlusion textures).
inline Color shade_phong_fragment(const DrawState& d, const float* var, Color base, Vec3 n,
                                  const shading::SpecularTerms& spec, float occlusion,
                                  std::span<const shading::ShadingLight> lights, Color ambient) {
  const VaryingLayout& l = d.layout;
  const Vec3 p{var[l.position], var[l.position + 1], var[l.position + 2]};
  return shading::phong(d.phong, spec, occlusion, base, p, n, view_direction(p, d.orthographic),
                        lights, ambient);
}

// Per-pixel glTF BRDF (shading/gltf_brdf.h: gltf_shade) at the interpolated position.
inline Color shade_gltf_fragment(const DrawState& d, const float* var, const shading::GltfBrdf& b,
                                 Color base, Vec3 n, float occlusion,
                                 std::span<const shading::ShadingLight> lights, Color ambient) {
  const VaryingLayout& l = d.layout;
  const Vec3 p{var[l.position], var[l.position + 1], var[l.position + 2]};
  return shading::gltf_shade(b, base, occlusion, p, n, view_direction(p, d.orthographic), lights,
                             ambient);
}

// One normal per face (from the view-space corners), lit at the centroid. The normal faces the
// viewer for two-sided materials seen from behind.
Color flat_face_color(const DrawState& d, Vec3 p0, Vec3 p1, Vec3 p2, Color base,
                      std::span<const shading::ShadingLight> lights, Color ambient);

}  // namespace candela::raster
