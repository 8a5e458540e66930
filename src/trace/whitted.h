// Whitted's recursive ray tracing (Whitted 1980, "An improved illumination model for shaded
// display"). In: a world-space ray with a unit direction, its depth and path weight. Out: the
// linear radiance along it. At each hit:
//   L = (1 - kt) Phong(lights not in shadow) + kt Phong_specular(same lights)
//     + kr L(mirror ray) + kt (1 - kr) (F L(reflected ray) + (1 - F) L(refracted ray))
// with kr = reflectivity, kt = transparency, F the unpolarised Fresnel reflectance (optics.h;
// 1 past the critical angle: total internal reflection). The mirror takes its share first and
// the transparent part splits what is left (POV-Ray's conserve_energy), so the secondary rays'
// weights sum to kr + kt (1 - kr) <= 1 on every path, total internal reflection included.
// Phong is shading::phong, the rasterizer's model, evaluated in world space with one shadow ray
// per light, opaque or filtered by the transparent surfaces it crosses (shadow.h). A ray leaving a
// transparent medium is attenuated by exp(-absorption * distance) (Beer-Lambert; media do not
// nest, outside is air). A branch is traced only while depth < max_depth and its path weight
// stays at or above min_weight; a miss returns the background. The material at a hit
// (colour, normal and emissive textures, alpha) comes from shade_surface (surface_shading.h),
// textures filtered at the ray cone's level (ray_cone.h); emission is added after lighting, as
// in the rasterizer. Mask cut-outs are skipped (find_surface); a Blend surface of alpha a gives
// a L(surface) + (1 - a) L(continued ray), the continuation counted as one more layer (at most
// kMaxAlphaLayers per ray).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "trace/ray_cone.h"
#include "trace/shadow.h"
#include "trace/trace_scene.h"

namespace candela::trace {

constexpr int kMaxTraceDepth = 64;  // the largest --max-depth accepted

// --debug-pixel: one record per call of whitted_radiance, in call order (a ray's record comes
// before those of the rays it spawns), filled in when the call returns.
struct WhittedEvent {
  int depth = 0, layer = 0;
  float weight = 1;
  Ray ray;
  bool hit = false;
  uint32_t instance = kNoHit, triangle = kNoHit;
  float t = 0;
  scene::MaterialId material = 0;
  bool front = true;
  Vec3 normal;  // geometric, on the side the ray came from
  Color base, emission;
  float alpha = 1, reflectivity = 0, transparency = 0;
  size_t lights_visible = 0, lights_total = 0;
  Color radiance;  // what the call returned
};

struct WhittedSettings {
  int max_depth = 8;
  float min_weight = 1.0f / 256;
  std::vector<WhittedEvent>* events = nullptr;  // when set, every call appends its record
  ShadowMode shadows = ShadowMode::Opaque;
};

struct RayCounts {
  uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0;
  std::array<uint64_t, kMaxTraceDepth + 1> depth{};  // rays traced (not shadow) per depth
  uint64_t alpha = 0;      // surfaces a ray passed through (Mask cut-outs, Blend layers)
  uint64_t nonfinite = 0;  // radiance values replaced by black (should stay 0)
  uint64_t total() const { return primary + shadow + reflection + refraction; }
  void add(const RayCounts& o);
};

// Per-thread scratch space, reused across calls (no allocation per ray).
struct WhittedScratch {
  std::vector<std::vector<shading::ShadingLight>> visible;  // one list per depth
};

// ray.d unit length (the cone's width grows with t); layer: Blend layers already crossed.
Color whitted_radiance(const TraceScene& s, const WhittedSettings& settings, const Ray& ray,
                       const RayCone& cone, int depth, float weight, RayCounts& counts,
                       WhittedScratch& scratch, int layer = 0);

}  // namespace candela::trace
