// The lights of light transport: in a TraceScene, out every light a path can sample directly:
// the scene's point, spot and directional lights (delta lights, physical inverse-square falloff;
// their attenuation coefficients are a Phong-renderer feature and are ignored here), every
// instance whose material is emissive (area lights: quads, boxes, spheres, disks, any triangle
// mesh) and the environment (uniform colour or map, environment.h).
// A light is picked with probability proportional to its emitted power (pbrt-v3 section 14.6.5,
// a CDF over the lights): area pi * area * luminance(radiance), twice when two-sided; point
// 4 pi * luminance(intensity); spot 2 pi (1 - (cos_inner + cos_outer) / 2) * luminance;
// directional and environment pi * R^2 * luminance (R the radius of the scene's bounding sphere,
// the environment's luminance its mean). LightPick::Uniform picks 1 / count (for comparison).
// An area light's point is uniform in area: over its triangles (an area CDF), its sphere, or its
// disk (concentric mapping, density 1 / area exactly, any affine transform), so its density is
// pick / area, turned into solid angle by d^2 / cos (pbrt-v3 section 14.2). Spheres assume a
// uniform scale in their transform.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "light/distribution2d.h"
#include "light/environment.h"
#include "trace/trace_scene.h"

namespace candela::light {

struct AreaLight {
  uint32_t instance = 0;
  Color radiance;  // emitted radiance (the material's emissive)
  bool two_sided = false;
  bool sphere = false, disk = false;
  Vec3 center;                   // sphere and disk
  float radius = 0;              // sphere
  Vec3 axis_u, axis_v, normal;   // disk: center + a axis_u + b axis_v for a^2 + b^2 <= 1
  std::vector<Vec3> v0, e1, e2;  // world-space triangles: v0 + a e1 + b e2
  std::vector<float> cdf;        // cumulative triangle areas, normalised to end at 1
  float area = 0;
};

enum class LightPick : uint8_t { Power, Uniform };

struct LightSet {
  std::vector<shading::ShadingLight> delta;  // point, spot, directional
  std::vector<AreaLight> area;
  std::vector<uint32_t> area_of_instance;  // index into area, kNoHit when not emissive
  std::optional<Environment> environment;  // the last light when present
  Vec3 scene_center;                       // bounding sphere of the instances' world boxes
  float scene_radius = 1;
  Distribution1D pick;  // over delta, then area, then the environment
  size_t count() const { return delta.size() + area.size() + (environment ? 1 : 0); }
  size_t environment_light() const { return delta.size() + area.size(); }
};

LightSet build_light_set(const trace::TraceScene& s, LightPick pick = LightPick::Power);

// The emitted power by which build_light_set weighs light k (same numbering as pick).
float light_power(const LightSet& l, size_t k);
// The probability that sample_light picks light k.
inline float pick_probability(const LightSet& l, size_t k) {
  return discrete_pmf(l.pick, k);
}

// A point on a light as seen from p.
struct LightSample {
  Vec3 wi;  // unit, from p toward the light
  float dist = trace::kInfinity;
  Color li;       // incident radiance (area) or radiance-equivalent irradiance (delta) / pdf-free
  float pdf = 0;  // solid-angle density including the light pick (delta: the pick probability)
  bool delta = false;
  Vec3 point, normal;  // on the light (area)
};
// u0 picks the light, (u1, u2) the point. Returns false when the light faces away or is black.
bool sample_light(const LightSet& l, Vec3 p, float u0, float u1, float u2, LightSample& out);

// Radiance leaving an area light's point with unit normal n toward unit direction w.
Color area_emission(const AreaLight& a, Vec3 n, Vec3 w);

// The density sample_light would have given the point `q` with normal `n` on area light
// l.area[index], seen from p (for multiple importance sampling of BSDF-sampled hits).
float light_pdf(const LightSet& l, uint32_t index, Vec3 p, Vec3 q, Vec3 n);
// The density sample_light would have given the escaping direction w (0 without environment).
float environment_light_pdf(const LightSet& l, Vec3 w);
// Radiance of an escaping ray along unit w (black without environment).
inline Color escaped_radiance(const LightSet& l, Vec3 w) {
  return l.environment ? environment_radiance(*l.environment, w) : Color{};
}

// Emitted power of a light and a point, normal and direction on it (photon emission): area
// lights cosine-distributed from a uniform point; delta lights from their position (directional:
// from a disk of scene_radius upstream); the environment along a direction sampled like
// sample_light from a disk of scene_radius facing it, beyond the scene.
struct EmittedPhoton {
  Vec3 p, n, d;
  Color power;  // flux carried, before dividing by the photon count
};
EmittedPhoton emit_photon(const LightSet& l, float u0, float u1, float u2, float u3, float u4);

}  // namespace candela::light
