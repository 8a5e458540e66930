// The lights of light transport: in a TraceScene, out every light a path can sample directly:
// the scene's point, spot and directional lights (delta lights, physical inverse-square falloff;
// their attenuation coefficients are a Phong-renderer feature and are ignored here) and every
// instance whose material is emissive (area lights: quads, boxes, spheres, any triangle mesh).
// A light is picked uniformly; an area light's point is uniform in area over its triangles (by
// an area CDF) or over its sphere, so its density is 1 / area, turned into solid angle by
// d^2 / cos (pbrt-v3 section 14.2). Spheres assume a uniform scale in their transform.
#pragma once
#include <cstdint>
#include <vector>

#include "trace/trace_scene.h"

namespace candela::trace {

struct AreaLight {
  uint32_t instance = 0;
  Color radiance;              // emitted radiance (the material's emissive)
  bool two_sided = false;
  bool sphere = false;
  Vec3 center;                 // sphere
  float radius = 0;
  std::vector<Vec3> v0, e1, e2;  // world-space triangles: v0 + a e1 + b e2
  std::vector<float> cdf;        // cumulative triangle areas, normalised to end at 1
  float area = 0;
};

struct LightSet {
  std::vector<shading::ShadingLight> delta;  // point, spot, directional
  std::vector<AreaLight> area;
  std::vector<uint32_t> area_of_instance;    // index into area, kNoHit when not emissive
  size_t count() const { return delta.size() + area.size(); }
};

LightSet build_light_set(const TraceScene& s);

// A point on a light as seen from p.
struct LightSample {
  Vec3 wi;            // unit, from p toward the light
  float dist = kInfinity;
  Color li;           // incident radiance (area) or radiance-equivalent irradiance (delta) / pdf-free
  float pdf = 0;      // solid-angle density including the light pick (delta: the pick probability)
  bool delta = false;
  Vec3 point, normal;  // on the light (area)
};
// u0 picks the light, (u1, u2) the point. Returns false when the light faces away or is black.
bool sample_light(const LightSet& l, Vec3 p, float u0, float u1, float u2, LightSample& out);

// Radiance leaving an area light's point with unit normal n toward unit direction w.
Color area_emission(const AreaLight& a, Vec3 n, Vec3 w);

// The density sample_light would have given the point `q` with normal `n` on area light a, seen
// from p (for multiple importance sampling of BSDF-sampled hits).
float light_pdf(const LightSet& l, const AreaLight& a, Vec3 p, Vec3 q, Vec3 n);

// Emitted power of an area light (pi * area * radiance, times 2 when two-sided) and a point,
// normal and cosine-distributed direction on it (photon emission); and of a delta light.
struct EmittedPhoton {
  Vec3 p, n, d;
  Color power;  // flux carried, before dividing by the photon count
};
EmittedPhoton emit_photon(const LightSet& l, float u0, float u1, float u2, float u3, float u4,
                          float scene_radius, Vec3 scene_center);

}  // namespace candela::trace
