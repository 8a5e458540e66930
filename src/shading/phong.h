// The Phong reflection model, shared by the rasterizer and the ray tracer:
//   I = ka * Ia * C + sum over lights of  L_i * (kd * max(0, N.L) * C + ks * spec * S)
//   spec = max(0, R.V)^n (Phong) or max(0, N.H)^n (Blinn-Phong, H = norm(L + V)).
// All vectors in one space of the caller's choosing (the rasterizer uses view space).
// Lights attenuate as 1 / (c + l*d + q*d^2); spot lights fade smoothly from the inner to the
// outer cone angle.
#pragma once
#include <span>
#include <vector>

#include "core/mat4.h"
#include "core/vec.h"
#include "scene/scene.h"
#include "shading/metal_roughness.h"

namespace candela::shading {

// A light prepared for shading: positions and directions in the shading space, colour times
// intensity, cosines precomputed.
struct ShadingLight {
  enum class Kind : uint8_t { Directional, Point, Spot } kind = Kind::Directional;
  Vec3 position;   // point and spot
  Vec3 to_light;   // directional: unit vector toward the light
  Vec3 spot_axis;  // spot: unit vector along which the light shines
  Color radiance;  // colour * intensity
  scene::Attenuation attenuation;
  float cos_inner = 1, cos_outer = 1;
};

// Prepares the scene's lights in the space of `space_from_world` (rigid or similarity).
std::vector<ShadingLight> prepare_lights(std::span<const scene::Light> lights,
                                         const Mat4& space_from_world);

// The unit direction l from p toward `light` and the factor its radiance arrives with
// (attenuation, spot cone); false where it does not reach p.
inline bool light_incidence(const ShadingLight& light, Vec3 p, Vec3& l, float& scale) {
  l = light.to_light;
  scale = 1;
  if (light.kind == ShadingLight::Kind::Directional) return true;
  const Vec3 d = light.position - p;
  const float dist = length(d);
  if (dist <= 0) return false;
  l = d / dist;
  const scene::Attenuation& a = light.attenuation;
  const float denom = a.constant + a.linear * dist + a.quadratic * dist * dist;
  scale = denom > 0 ? 1.0f / denom : 1.0f;
  if (light.kind == ShadingLight::Kind::Spot) {
    const float c = dot(-l, light.spot_axis);
    if (c <= light.cos_outer) return false;
    if (c < light.cos_inner) {
      const float t = (c - light.cos_outer) / (light.cos_inner - light.cos_outer);
      scale *= t * t * (3 - 2 * t);  // smoothstep between the cones
    }
  }
  return true;
}

// Radiance leaving point p with unit normal n toward the unit direction v (toward the eye) for
// a surface of base colour `base`. Normals facing away from v are used as given: callers of
// two-sided materials flip them first.
Color phong(const scene::PhongModel& m, Color base, Vec3 p, Vec3 n, Vec3 v,
            std::span<const ShadingLight> lights, Color ambient);

// The same with per-point specular terms (a metal-roughness texel) in place of the material's
// and the ambient term times `occlusion` (glTF: occlusion darkens indirect light only).
Color phong(const scene::PhongModel& m, const SpecularTerms& spec, float occlusion, Color base,
            Vec3 p, Vec3 n, Vec3 v, std::span<const ShadingLight> lights, Color ambient);

}  // namespace candela::shading
