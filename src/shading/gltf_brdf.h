// The glTF 2.0 metal-roughness BRDF (glTF 2.0 specification, Appendix B), for the renderers
// that shade glTF materials by the specification (the path tracer's sampled BSDF; the
// lecture notes' Phong lobes stay for PhongModel materials, shading/phong.h).
// In: base colour (linear), metallic and roughness in [0, 1]; unit directions in world space
// pointing away from the surface (v toward the viewer, l toward the light), n the unit shading
// normal on v's side. Out: f(v, l) (1/sr, without the cosine) and its importance sampling.
// The model, as Appendix B states it:
//   alpha = roughness^2; c_diff = lerp(base, 0, metallic); F0 = lerp(0.04, base, metallic);
//   F = F0 + (1 - F0) (1 - |v.h|)^5 (Schlick);
//   D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2) (Trowbridge-Reitz / GGX);
//   V = G2 / (4 |n.l| |n.v|), G2 the height-correlated Smith masking-shadowing (Heitz 2014,
//       "Understanding the masking-shadowing function", eq. 99; the form of the specification's
//       sample viewer): V = 0.5 / (n.l sqrt((n.v)^2 (1 - a^2) + a^2) + n.v sqrt((n.l)^2 (1 -
//       a^2) + a^2));
//   f = (1 - F) c_diff / pi + F D V  (the specification's mix of the metal and dielectric
//       BRDFs, which is this sum: both share D and V, and F0 carries the metal's colour).
// It is single-scattering: energy lost between microfacets is not returned, so a white rough
// metal reflects less than 1 (the white-furnace test states how much).
// Sampling: the specular lobe by the distribution of visible normals (Heitz 2018, "Sampling the
// GGX distribution of visible normals", JCGT 7(4)), density D_v(h) / (4 v.h) = G1(v) D(h) /
// (4 n.v); the diffuse lobe cosine-weighted; the lobe picked in proportion to F(n.v) against
// (1 - F(n.v)) c_diff (by luminance), one mixture density for both. Below kDeltaAlpha the
// specular lobe is a perfect mirror with weight F(n.v) (the limit of the GGX lobe, where D is a
// delta): gltf_brdf_eval and gltf_brdf_pdf then cover the diffuse lobe only.
#pragma once
#include <optional>

#include "core/vec.h"
#include "shading/phong.h"

namespace candela::shading {

// Below this alpha (= roughness^2) the GGX lobe is narrower than float directions resolve
// (D at its peak exceeds 1e13): it is treated as the mirror it tends to.
constexpr float kDeltaAlpha = 1e-4f;

struct GltfBrdf {
  Color c_diff, f0;
  float alpha = 1;
  bool delta() const { return alpha < kDeltaAlpha; }
};

GltfBrdf gltf_brdf(Color base, float metallic, float roughness);

float ggx_distribution(float alpha, float n_h);
// V = G2 / (4 n.l n.v) (height-correlated Smith), for n.l, n.v > 0.
float smith_visibility(float alpha, float n_l, float n_v);
// Smith masking G1 of one direction at cosine n_w to the normal.
float smith_masking(float alpha, float n_w);
Color schlick_fresnel(Color f0, float v_h);

// f(v, l); 0 when l or v is below n. For a delta BRDF the diffuse part only.
Color gltf_brdf_eval(const GltfBrdf& b, Vec3 n, Vec3 v, Vec3 l);
// The solid-angle density gltf_brdf_sample gives l from its non-delta lobes.
float gltf_brdf_pdf(const GltfBrdf& b, Vec3 n, Vec3 v, Vec3 l);
// The probability with which gltf_brdf_sample picks the specular lobe at n.v.
float gltf_specular_probability(const GltfBrdf& b, float n_v);

// A visible normal about +z for direction v (unit, local frame with n = +z, v.z > 0), from
// (u1, u2) in [0, 1)^2 (Heitz 2018, listing 1, isotropic alpha).
Vec3 sample_ggx_vndf(Vec3 v_local, float alpha, float u1, float u2);

struct GltfSample {
  Vec3 l;
  Color weight;   // f cos / pdf (delta: F(n.v) / the lobe's probability)
  float pdf = 0;  // solid-angle density of the mixture (delta: the lobe's probability)
  bool delta = false;
};
// u_lobe picks the lobe, (u1, u2) the direction; empty when the direction falls below n.
std::optional<GltfSample> gltf_brdf_sample(const GltfBrdf& b, Vec3 n, Vec3 v, float u_lobe,
                                           float u1, float u2);

// Direct lighting by the glTF BRDF for the rasterizer and Whitted: radiance toward v at p
// (normal n, facing v) from punctual lights, as KHR_lights_punctual defines it: the sum of
// f(v, l) (n.l) times each light's colour x intensity (attenuated and cone-faded as for Phong,
// shading/phong.h: light_incidence). The environment is approximated by the scene's uniform
// ambient light as the Phong mapping lit it (ka = 1): ambient x occlusion x base colour (a
// metal's albedo under uniform light when no energy is lost, a dielectric's to within F0).
Color gltf_shade(const GltfBrdf& b, Color base, float occlusion, Vec3 p, Vec3 n, Vec3 v,
                 std::span<const ShadingLight> lights, Color ambient);

}  // namespace candela::shading
