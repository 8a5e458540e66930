// glTF's metal-roughness parameters mapped onto the Phong model's terms: the one rule every
// renderer applies to a MetalRoughnessModel's factors (phong_model, once per material) and per
// fragment / per hit where a metallicRoughnessTexture gives metallic and roughness per texel.
// In: base colour (linear), metallic and roughness in [0, 1]. Out: specular_color, ks,
// shininess and the ray tracers' mirror reflectivity; ka = kd = 1 (the Phong model has no
// environment light, so a metal keeps its base colour as diffuse instead of going black),
// transparency = transmission, ior = ior.
// Rule: F0 = lerp(0.04, base, metallic) (the glTF BRDF's reflectance at normal incidence);
// specular_color = F0 / max(F0). Shininess is the Blinn-Phong equivalent of the GGX lobe:
// alpha = roughness^2, shininess = 2 / alpha^2 - 2, clamped to [1, 4096]; ks = max(F0) times
// the energy-normalised lobe's peak (n + 8) / (8 pi), at most 1; reflectivity =
// metallic * (1 - roughness).
#pragma once
#include "core/vec.h"
#include "scene/scene.h"

namespace candela::shading {

// The specular part of a Phong material (scene::Material's fields of the same names).
struct SpecularTerms {
  Color specular_color{1, 1, 1};
  float ks = 0;
  float shininess = 32;
  float reflectivity = 0;
};

SpecularTerms metal_roughness_specular(Color base, float metallic, float roughness);

// The Phong terms a material is shaded with: a PhongModel as it is; a MetalRoughnessModel by
// the rule above applied to its factors and the material's colour.
scene::PhongModel phong_model(const scene::Material& m);

// The specular part of a Phong model.
inline SpecularTerms specular_terms(const scene::PhongModel& p) {
  return {p.specular_color, p.ks, p.shininess, p.reflectivity};
}

// glTF occlusion: ao = 1 + strength * (R - 1), R the occlusion texel's red channel.
inline float occlusion_factor(float r, float strength) {
  return 1 + strength * (r - 1);
}

}  // namespace candela::shading
