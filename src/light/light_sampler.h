// The lights of light transport: in a TraceScene, out every light a path can sample directly:
// the scene's point, spot and directional lights (delta lights, physical inverse-square falloff;
// their attenuation coefficients are a Phong-renderer feature and are ignored here), every
// instance whose material is emissive (area lights: quads, boxes, spheres, disks, any triangle
// mesh) and the environment (uniform colour or map, environment.h).
// An area light's radiance at a point is its material's emissive colour (emissiveFactor times
// KHR_materials_emissive_strength for glTF) times its emissive texture there, sampled at level 0
// (what shade_surface gives a ray after a diffuse bounce), from the front side (both with
// two_sided). Light sampling, hits found by BSDF sampling and photon emission all read that one
// function of the point, so the densities and MIS weights below are of one estimator.
// A light is picked with probability proportional to its emitted power (pbrt-v3 section 14.6.5,
// a CDF over the lights): area pi * integral of luminance(radiance) over its area, twice when
// two-sided; point 4 pi * luminance(intensity); spot 2 pi (1 - (cos_inner + cos_outer) / 2) *
// luminance; directional and environment pi * R^2 * luminance (R the radius of the scene's
// bounding sphere, the environment's luminance its mean). LightPick::Uniform picks 1 / count.
// Within a triangle-mesh light a triangle is picked in proportion to its power: area times its
// mean luminance (untextured: the emissive colour's, so the pick is by area; textured: the mean
// of kTrianglePowerSamples stratified lookups over the triangle at the mip level of that spacing,
// floored at kTrianglePowerFloor of the light's brightest triangle so no lit triangle has
// density 0), then a uniform point in it; its density is pick * p(triangle) / area(triangle),
// turned into solid angle by d^2 / cos (pbrt-v3 section 14.2). Spheres, disks and built-in
// planes are sampled uniformly in area (disk: the concentric mapping, density 1 / area exactly,
// any affine transform; spheres assume a uniform scale), their power from kShapePowerSamples
// lookups when textured.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "light/distribution2d.h"
#include "light/environment.h"
#include "trace/trace_scene.h"

namespace candela::light {

constexpr int kTrianglePowerSamples = 16;     // lookups per textured triangle (a 4x4 grid)
constexpr int kShapePowerSamples = 256;       // lookups per textured sphere, disk or plane
constexpr float kTrianglePowerFloor = 1e-4f;  // of the brightest triangle's mean luminance

struct AreaLight {
  uint32_t instance = 0;
  Color radiance;  // the material's emissive colour (times the texture where there is one)
  const scene::Texture* texture = nullptr;  // the emissive texture, or null
  scene::TextureRef texture_ref;
  bool two_sided = false;
  bool sphere = false, disk = false;
  Vec3 center;                  // sphere and disk
  float radius = 0;             // sphere
  Vec3 axis_u, axis_v, normal;  // disk: center + a axis_u + b axis_v for a^2 + b^2 <= 1
  // Triangles (meshes and built-in planes), world space: v0 + a e1 + b e2.
  std::vector<Vec3> v0, e1, e2;
  std::vector<uint32_t> mesh_triangle;  // the mesh's triangle of each (meshes only)
  std::vector<float> cdf;               // cumulative triangle powers (meshes) or areas (planes)
  // Meshes: the point density per unit area on each of the mesh's triangles, p(t) / area(t)
  // (0 for a triangle never sampled); empty for shapes, whose density is 1 / area.
  std::vector<float> area_density;
  const scene::Mesh* mesh = nullptr;  // meshes: for uv at a sampled point
  // Analytic shapes (textured): the shape and its object_from_world, for uv at a point.
  scene::AnalyticShape shape;
  Mat4 object_from_world;
  float area = 0;
  float power = 0;  // pi * integral of luminance over the area (x2 two-sided)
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

// Radiance leaving an area light's point with unit normal n toward unit direction w, given the
// point's emitted radiance `le` (SurfaceShading::emission at a hit): le on the emitting side.
inline Color area_emission(const AreaLight& a, Vec3 n, Vec3 w, Color le) {
  return (a.two_sided || dot(n, w) > 0) ? le : Color{};
}

// The density sample_light would have given the point `q` with normal `n` on mesh triangle
// `triangle` (kNoHit for analytic shapes) of area light l.area[index], seen from p (for multiple
// importance sampling of BSDF-sampled hits).
float light_pdf(const LightSet& l, uint32_t index, uint32_t triangle, Vec3 p, Vec3 q, Vec3 n);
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
