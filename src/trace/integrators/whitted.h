// Whitted's recursive ray tracing (Whitted 1980, "An improved illumination model for shaded
// display"). In: a world-space ray with a unit direction, its depth and path weight. Out: the
// linear radiance along it. At each hit:
//   L = (1 - kt) Phong(lights not in shadow) + kt Phong_specular(same lights)
//     + kr L(mirror ray) + kt (F L(reflected ray) + (1 - F) L(refracted ray))
// with kr = reflectivity, kt = transparency, F the unpolarised Fresnel reflectance (optics.h;
// 1 past the critical angle: total internal reflection). Phong is shading::phong, the
// rasterizer's model, evaluated in world space with one shadow ray per light. A ray leaving a
// transparent medium is attenuated by exp(-absorption * distance) (Beer-Lambert; media do not
// nest, outside is air). A branch is traced only while depth < max_depth and its path weight
// stays at or above min_weight; a miss returns the background.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "trace/trace_scene.h"

namespace candela::trace {

constexpr int kMaxTraceDepth = 64;  // the largest --max-depth accepted

struct WhittedSettings {
  int max_depth = 8;
  float min_weight = 1.0f / 256;
};

struct RayCounts {
  uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0;
  std::array<uint64_t, kMaxTraceDepth + 1> depth{};  // rays traced (not shadow) per depth
  uint64_t nonfinite = 0;  // radiance values replaced by black (should stay 0)
  uint64_t total() const { return primary + shadow + reflection + refraction; }
  void add(const RayCounts& o);
};

// Per-thread scratch space, reused across calls (no allocation per ray).
struct WhittedScratch {
  std::vector<std::vector<shading::ShadingLight>> visible;  // one list per depth
};

Color whitted_radiance(const TraceScene& s, const WhittedSettings& settings, const Ray& ray,
                       int depth, float weight, RayCounts& counts, WhittedScratch& scratch);

// The material's colour at a point: vertex colour times colour, or the checker's colours.
Color base_color(const scene::Material& m, const SurfacePoint& sp);

}  // namespace candela::trace
