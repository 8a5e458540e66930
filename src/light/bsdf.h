// Scattering functions for light transport (path tracer, photon mapper): in a material and a
// surface point, out a Bsdf that evaluates f(wo, wi), its sampling density and importance
// samples wi. A Bsdf is a mixture of up to four lobes, each with its own albedo:
//   Lambert (rho / pi), normalized Phong gloss (Lafortune and Willems 1994, "Using the modified
//   Phong reflectance model for physically based rendering": ks (n + 2) / (2 pi) cos^n alpha,
//   alpha between wi and the mirror direction of wo), a perfect mirror and a smooth dielectric
//   (Fresnel-weighted reflection or refraction, total internal reflection; pbrt-v3 section 8.2).
// Lobe albedos sum to at most 1 per channel, so every material conserves energy. One lobe is
// picked with probability proportional to its albedo; the non-delta lobes share one mixture
// density (so eval/pdf cover both). Directions are unit, world space, pointing away from p.
// A glTF material (MetalRoughnessModel without transmission) is instead the glTF 2.0 BRDF
// (shading/gltf_brdf.h): its diffuse lobe and GGX lobe are the two non-delta lobes, picked as
// gltf_brdf_sample picks them; at roughness 0 the GGX lobe is the mirror lobe with albedo
// F(n.wo). surface_bsdf picks which a hit gets.
#pragma once
#include <optional>

#include "core/vec.h"
#include "scene/scene.h"
#include "shading/gltf_brdf.h"
#include "shading/metal_roughness.h"
#include "trace/surface_shading.h"

namespace candela::light {

struct Bsdf {
  Vec3 n;                                     // shading normal on the side of wo
  Vec3 ng;                                    // geometric normal on the side of wo
  Color diffuse, glossy, mirror, dielectric;  // lobe albedos (dielectric: the transmission tint)
  float exponent = 32;                        // Phong exponent of the glossy lobe
  float eta = 1;  // n_incident / n_transmitted on wo's side (dielectric)
  float n_i = 1, n_t = 1.5f;
  float p_diffuse = 0, p_glossy = 0, p_mirror = 0, p_dielectric = 0;  // lobe selection, sum 1 or 0
  bool gltf = false;  // the lobes are brdf's (p_glossy: its GGX lobe, p_mirror at roughness 0)
  shading::GltfBrdf brdf;
  bool has_smooth() const { return p_diffuse + p_glossy > 0; }  // any non-delta lobe
  bool black() const { return p_diffuse + p_glossy + p_mirror + p_dielectric <= 0; }
};

// base: the material's colour at the point (shade_surface); ng and ns the surface's unit normals
// (same orientation, outward); wo the unit direction back toward the viewer.
Bsdf make_bsdf(const scene::PhongModel& m, Color base, Vec3 ng, Vec3 ns, Vec3 wo);
// The same with per-hit specular terms (SurfaceShading::spec: a metal-roughness texel) in place
// of the material's specular_color, ks, shininess and reflectivity.
Bsdf make_bsdf(const scene::PhongModel& m, const shading::SpecularTerms& spec, Color base, Vec3 ng,
               Vec3 ns, Vec3 wo);

// The glTF 2.0 BRDF of base colour, metallic and roughness at a point.
Bsdf make_gltf_bsdf(Color base, float metallic, float roughness, Vec3 ng, Vec3 ns, Vec3 wo);
// The BSDF of a hit: the glTF BRDF for a MetalRoughnessModel without transmission (with the
// hit's metallic and roughness), else make_bsdf of the material's Phong terms.
Bsdf surface_bsdf(const trace::TraceScene& s, const trace::SurfacePoint& sp,
                  const trace::SurfaceShading& sh, Vec3 wo);

// f(wo, wi) of the non-delta lobes (0 for transmission and for the delta lobes).
Color bsdf_eval(const Bsdf& b, Vec3 wo, Vec3 wi);
// Solid-angle density with which bsdf_sample returns wi from a non-delta lobe.
float bsdf_pdf(const Bsdf& b, Vec3 wo, Vec3 wi);

struct BsdfSample {
  Vec3 wi;
  Color weight;   // f cos / pdf (delta lobes: albedo / selection probability)
  float pdf = 0;  // solid-angle density (delta: the lobe's selection probability)
  bool delta = false;
  bool transmitted = false;  // crossed the surface (refraction)
};
// u_lobe picks the lobe, (u1, u2) the direction; empty when the sample is absorbed or falls
// below the surface.
std::optional<BsdfSample> bsdf_sample(const Bsdf& b, Vec3 wo, float u_lobe, float u1, float u2);

// Sampling helpers: cosine-weighted hemisphere about n (Malley's method), density cos / pi.
// A uniform point of the unit disk by the concentric mapping (Shirley and Chiu 1997).
Vec2 sample_concentric_disk(float u1, float u2);
Vec3 sample_cosine_hemisphere(Vec3 n, float u1, float u2);

}  // namespace candela::light
