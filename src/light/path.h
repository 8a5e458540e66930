// Unidirectional path tracing (Kajiya 1986, "The rendering equation"; pbrt-v3 section 14.5).
// In: a camera ray, the prepared scene and its lights, a per-sample random stream. Out: one
// estimate of the radiance along the ray. At every vertex with a non-delta lobe one light is
// sampled (next-event estimation) and the BSDF is sampled for the next direction; emission found
// by either strategy is weighted by the power heuristic (Veach and Guibas 1995, "Optimally
// combining sampling techniques"), so each light path is counted once. Delta lights and delta
// lobes take their full weight. An escaping ray reads the environment, weighted against the
// environment's own light sample by the same heuristic. Paths end on escape or by Russian
// roulette after rr_depth bounces (survival = max throughput, up to 1); max_depth is only a
// safety cap (kGiMaxBounces by default, shared with the photon mapper), high enough that it
// does not cut light in a bright closed room.
// Surfaces come from find_surface (surface_shading.h): Mask cut-outs are skipped and a Blend
// surface is passed with probability 1 - alpha, drawn from the sample's own stream. Textures are
// filtered at the camera ray's cone while the path has only taken delta bounces, at level 0
// after a diffuse or glossy bounce (its footprint is no longer a narrow cone). An emitter hit
// gives its textured emission there (SurfaceShading::emission), weighted against the light
// sample of that point on that triangle (light_pdf).
#pragma once
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "light/light_sampler.h"
#include "light/sobol.h"
#include "trace/ray_cone.h"
#include "trace/surface_shading.h"
#include "trace/trace_scene.h"

namespace candela::light {

// Russian roulette (Arvo and Kirk 1990; pbrt-v4): a path survives with probability
// q = min(1, max component of its throughput) and is reweighted by 1/q, so the estimate stays
// unbiased. A path still carrying full throughput (white walls) always survives: capping q
// below 1 would add variance there and end no path that matters; the bounce cap stops it.
// The random number is drawn either way, so the sample's stream does not depend on q.
// False: terminate.
inline bool survive_russian_roulette(Color& beta, float u) {
  const float q = std::fmin(1.0f, max_component(beta));
  if (!(u < q)) return false;
  if (q < 1) beta = beta / q;
  return true;
}
inline bool survive_russian_roulette(Color& beta, SampleRng& rng) {
  return survive_russian_roulette(beta, rng.next());
}

// The default safety cap on bounces for the path tracer and the photon mapper (both of their
// paths and photons end by Russian roulette long before it in any scene that absorbs light).
constexpr int kGiMaxBounces = 64;

}  // namespace candela::light

namespace candela::light {

// --debug-pixel: one record per path vertex (and one for the escape), in path order.
struct PathEvent {
  int depth = 0;
  bool hit = false;  // false: the ray escaped and read the environment
  trace::Ray ray;
  uint32_t instance = trace::kNoHit, triangle = trace::kNoHit;
  float t = 0;
  scene::MaterialId material = 0;
  Color beta;     // the path throughput arriving here
  Color emitted;  // emission (escaped: environment) added here, weighted
  Color direct;   // light sampled here (path: next-event estimation; photon: direct + maps)
  bool sampled = false, delta = false;  // the next direction: sampled, from a delta lobe
  Vec3 wi;
  float pdf = 0;
  const char* end = "";  // why the path ended here, "" when it went on
};

struct PathSettings {
  int max_depth = kGiMaxBounces;  // safety cap; Russian roulette ends paths
  int rr_depth = 3;
  bool nee = true;  // false: BSDF sampling alone finds the lights (to measure what NEE buys)
  std::vector<PathEvent>* events = nullptr;  // when set, every vertex appends its record
};

struct PathCounts {
  uint64_t camera = 0, bounce = 0, shadow = 0;
  uint64_t alpha = 0;      // surfaces passed through (Mask cut-outs, Blend layers)
  uint64_t nonfinite = 0;  // estimates replaced by black (should stay 0)
  uint64_t total() const { return camera + bounce + shadow; }
  void add(const PathCounts& o) {
    camera += o.camera, bounce += o.bounce, shadow += o.shadow, alpha += o.alpha,
        nonfinite += o.nonfinite;
  }
};

// What every GI integrator reads: the scene prepared for rays and its lights (the environment,
// the radiance of escaping rays, is one of them).
struct GiScene {
  const trace::TraceScene* trace = nullptr;
  LightSet lights;
};

// ray.d unit; cone: the camera ray's (ray_cone.h). Every vertex draws its light sample, BSDF
// sample and roulette from the sampler's stratified pairs (sobol.h).
Color path_radiance(const GiScene& g, const PathSettings& settings, trace::Ray ray,
                    trace::RayCone cone, PathSampler& sampler, PathCounts& counts);

// Direct lighting at a surface by one light sample with MIS against the BSDF (shared with the
// photon mapper): the NEE term of the path tracer.
struct Bsdf;
// u0 picks the light, (u1, u2) the point on it.
Color direct_light(const GiScene& g, const trace::SurfacePoint& sp, const Bsdf& b, Vec3 wo,
                   float u0, float u1, float u2, PathCounts& counts, bool mis);
inline Color direct_light(const GiScene& g, const trace::SurfacePoint& sp, const Bsdf& b, Vec3 wo,
                          SampleRng& rng, PathCounts& counts, bool mis) {
  const float u0 = rng.next(), u1 = rng.next(), u2 = rng.next();
  return direct_light(g, sp, b, wo, u0, u1, u2, counts, mis);
}

}  // namespace candela::light
