// The material at a ray hit, shared by every ray-tracing integrator (Whitted, path, photon):
// in a SurfacePoint, the ray's direction and its cone width there (ray_cone.h), out the base
// colour, alpha, shading normal and emission of the rasterizer's material model
// (raster/fragment/output.cpp): base = checker-or-colour x vertex colour x colour texture rgb,
// alpha = opacity x colour texture alpha, emission = emissive x emissive texture, and a
// tangent-space normal map on a frame built from the surface's dP/du, dP/dv orthogonalised
// (Gram-Schmidt) against the interpolated shading normal. Textures are sampled through
// shading/texture.h at the ray cone's level of detail.
// Alpha follows the material's alpha mode: Opaque ignores it, Mask makes the surface absent
// where alpha < alpha_cutoff, Blend lets the integrator mix (Whitted) or pass stochastically
// with probability 1 - alpha (path and photon tracers).
#pragma once
#include <cstdint>

#include "trace/ray_cone.h"
#include "trace/sampling/rng.h"
#include "trace/trace_scene.h"

namespace candela::trace {

// Alpha pass-throughs one ray may make before the surface it reaches counts as opaque.
constexpr int kMaxAlphaLayers = 64;

struct SurfaceShading {
  Color base{1, 1, 1};
  float alpha = 1;
  Vec3 ns;          // unit, on the same side as SurfacePoint::ng (like SurfacePoint::ns)
  Color emission;
  float lod = 0;    // the colour texture's level (0 without one): what the ray cone chose
};

SurfaceShading shade_surface(const TraceScene& s, const SurfacePoint& sp, Vec3 dir, float cone_width);

// Alpha at sp for an alpha-tested shadow query (colour texture at level 0; opacity alone
// without a texture).
float surface_alpha(const TraceScene& s, const SurfacePoint& sp);

// Whether alpha removes the surface for a ray: Mask below the cutoff.
inline bool alpha_cut(const scene::Material& m, float alpha) {
  return m.alpha_mode == scene::AlphaMode::Mask && !(alpha >= m.alpha_cutoff);
}

struct SurfaceHit {
  SceneHit hit;
  SurfacePoint sp;
  SurfaceShading sh;
  Ray segment;          // the ray (or its continuation past cut surfaces) that found sp
  float distance = 0;   // from the first ray's origin to sp (the cone's distance: unit ray.d)
};

// The first surface along `ray` that alpha leaves in place: Mask cut-outs are skipped by a
// continuation ray from the hit (offset_ray_origin); with `rng`, Blend surfaces are skipped with
// probability 1 - alpha (one number drawn per partly transparent Blend hit, none otherwise);
// without it they are returned for the caller to mix. At most kMaxAlphaLayers are skipped; the
// next surface then counts as present. passes counts the skipped surfaces.
bool find_surface(const TraceScene& s, const Ray& ray, const RayCone& cone, SampleRng* rng, SurfaceHit& out,
                  uint64_t& passes);

}  // namespace candela::trace
