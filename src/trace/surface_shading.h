// The material at a ray hit, shared by every ray-tracing integrator (Whitted, path, photon):
// in a SurfacePoint, the ray's direction and its cone width there (ray_cone.h), out the base
// colour, alpha, shading normal and emission of the rasterizer's material model
// (raster/fragment/output.cpp): base = checker-or-colour x vertex colour x colour texture rgb,
// alpha = opacity x colour texture alpha, emission = emissive x emissive texture, and a
// tangent-space normal map on a frame built from the surface's dP/du, dP/dv orthogonalised
// (Gram-Schmidt) against the interpolated shading normal; the specular terms are the
// material's, or per hit from a metal-roughness texture (shading/metal_roughness.h), and
// occlusion the occlusion texture's ambient factor. Textures are sampled through
// shading/texture.h at the ray cone's level of detail.
// Alpha follows the material's alpha mode: Opaque ignores it, Mask makes the surface absent
// where alpha < alpha_cutoff, Blend lets the integrator mix (Whitted) or pass stochastically
// with probability 1 - alpha (path and photon tracers).
#pragma once
#include <cstdint>

#include "core/rng.h"
#include "shading/checker.h"
#include "shading/metal_roughness.h"
#include "trace/ray_cone.h"
#include "trace/ray_offset.h"
#include "trace/trace_scene.h"

namespace candela::trace {

// Alpha pass-throughs one ray may make before the surface it reaches counts as opaque.
constexpr int kMaxAlphaLayers = 64;

struct SurfaceShading {
  Color base{1, 1, 1};
  float alpha = 1;
  Vec3 ns;  // unit, on the same side as SurfacePoint::ng (like SurfacePoint::ns)
  Color emission;
  float lod = 0;  // the colour texture's level (0 without one): what the ray cone chose
  // The material's specular terms, or under a metal-roughness texture the texel's
  // (shading/metal_roughness.h, base colour = `base` above); every integrator reads these.
  shading::SpecularTerms spec;
  // A MetalRoughnessModel's metallic and roughness here (factors times the texture's B and G),
  // for the integrators that shade it by the glTF BRDF (shading/gltf_brdf.h).
  float metallic = 0, roughness = 1;
  float occlusion = 1;  // the occlusion texture's ambient factor (Whitted's ambient term only)
};

// The material without its textures (what the textured case starts from); phong: its terms
// (TraceScene::phong).
inline SurfaceShading untextured_shading(const scene::Material& m, const scene::PhongModel& phong,
                                         const SurfacePoint& sp) {
  SurfaceShading out;
  out.base = shading::checker_color(m, sp.p_object) * sp.vertex_color;
  out.alpha = m.opacity;
  out.ns = sp.ns;
  out.emission = m.emissive;
  out.spec = shading::specular_terms(phong);
  if (const scene::MetalRoughnessModel* mr = m.metal_roughness())
    out.metallic = mr->metallic, out.roughness = mr->roughness;
  return out;
}

// The textured case, out of line; shade_surface below is inline so that untextured hits (one
// branch) cost what the plain colour did before textures.
SurfaceShading shade_textured(const TraceScene& s, const SurfacePoint& sp, Vec3 dir,
                              float cone_width);

inline SurfaceShading shade_surface(const TraceScene& s, const SurfacePoint& sp, Vec3 dir,
                                    float cone_width) {
  if (sp.textured) return shade_textured(s, sp, dir, cone_width);
  return untextured_shading(s.scene->materials[sp.material], s.phong[sp.material], sp);
}

// Alpha at sp for an alpha-tested shadow query (colour texture at level 0; opacity alone
// without a texture).
float surface_alpha(const TraceScene& s, const SurfacePoint& sp);

// Whether alpha removes the surface for a ray: Mask below the cutoff.
inline bool alpha_cut(const scene::Material& m, float alpha) {
  return m.alpha_mode == scene::AlphaMode::Mask && !(alpha >= m.alpha_cutoff);
}

// Where find_surface stopped. The caller builds the SurfacePoint (surface_point(s, segment,
// hit)) and the SurfaceShading (shade_surface at cone.at(distance)) in place: a hit of an
// opaque material is never shaded twice, and nothing larger than this is initialised per ray.
struct SurfaceHit {
  SceneHit hit;
  Ray segment;         // the ray (or its continuation past skipped surfaces) that found it
  float distance = 0;  // from the first ray's origin to the hit (the cone's distance: unit ray.d)
};

// The first surface along `ray` that alpha leaves in place: Mask cut-outs are skipped by a
// continuation ray from the hit (offset_ray_origin); with `rng`, Blend surfaces are skipped with
// probability 1 - alpha (one number drawn per partly transparent Blend hit, none otherwise);
// without it they are returned for the caller to mix. At most kMaxAlphaLayers are skipped; the
// next surface then counts as present. passes counts the skipped surfaces.
[[gnu::always_inline]] inline bool find_surface(const TraceScene& s, const Ray& ray,
                                                const RayCone& cone, SampleRng* rng,
                                                SurfaceHit& out, uint64_t& passes) {
  out.segment = ray;
  float start = 0;  // distance from ray.o to the segment's origin
  for (int layer = 0;; ++layer) {
    if (!intersect(s, out.segment, out.hit)) return false;
    out.distance = start + out.hit.t;
    const scene::Material& m = s.scene->materials[s.instances[out.hit.instance].material];
    if (m.alpha_mode == scene::AlphaMode::Opaque) return true;  // the common case: no alpha
    const SurfacePoint sp = surface_point(s, out.segment, out.hit);
    const float alpha = shade_surface(s, sp, out.segment.d, cone.at(out.distance)).alpha;
    bool skip = alpha_cut(m, alpha);
    if (!skip && rng && m.alpha_mode == scene::AlphaMode::Blend && alpha < 1)
      skip = !(alpha > 0) || !(rng->next() < alpha);
    if (!skip || layer >= kMaxAlphaLayers) return true;
    ++passes;
    out.segment.o = offset_ray_origin(sp.p, sp.p_error, sp.ng, out.segment.d);
    out.segment.t_max -= out.hit.t;
    start = out.distance;
  }
}

}  // namespace candela::trace
