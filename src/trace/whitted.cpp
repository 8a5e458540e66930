// Whitted integrator (see whitted.h).
#include "trace/whitted.h"

#include <cmath>

#include "shading/gltf_brdf.h"
#include "shading/toon.h"
#include "trace/optics.h"
#include "trace/ray_offset.h"
#include "trace/shadow.h"
#include "trace/surface_shading.h"

namespace candela::trace {

void RayCounts::add(const RayCounts& o) {
  primary += o.primary, shadow += o.shadow, reflection += o.reflection, refraction += o.refraction;
  for (size_t i = 0; i < depth.size(); ++i) depth[i] += o.depth[i];
  alpha += o.alpha, nonfinite += o.nonfinite;
}

namespace {

// The lights that reach p (one shadow ray each), appended to `out` with the radiance that
// arrives (shadow.h). Lights below the shading normal contribute nothing to Phong and get no ray.
void visible_lights(const TraceScene& s, const SurfacePoint& sp, Vec3 ng, Vec3 ns,
                    ShadowMode shadows, std::vector<shading::ShadingLight>& out,
                    RayCounts& counts) {
  out.clear();
  for (const shading::ShadingLight& light : s.lights) {
    Ray shadow;
    Vec3 l;
    if (light.kind == shading::ShadingLight::Kind::Directional) {
      l = light.to_light;
      shadow.d = l;
      shadow.t_max = kInfinity;
    } else {
      l = light.position - sp.p;
      if (!(dot(l, l) > 0)) continue;
      shadow.t_max = 1;  // the light itself, with d unnormalised
    }
    if (dot(ns, l) <= 0) continue;
    shadow.o = offset_ray_origin(sp.p, sp.p_error, ng, l);
    if (light.kind != shading::ShadingLight::Kind::Directional)
      shadow.d = light.position - shadow.o;
    ++counts.shadow;
    const Color through = shadow_transmittance(s, shadow, shadows);
    if (!(through.x > 0 || through.y > 0 || through.z > 0)) continue;
    out.push_back(light);
    out.back().radiance = light.radiance * through;
  }
}

}  // namespace

Color whitted_radiance(const TraceScene& s, const WhittedSettings& settings, const Ray& ray,
                       const RayCone& cone, int depth, float weight, RayCounts& counts,
                       WhittedScratch& scratch, int layer) {
  ++counts.depth[static_cast<size_t>(depth)];
  size_t event = 0;
  if (settings.events) {
    event = settings.events->size();
    WhittedEvent& e = settings.events->emplace_back();
    e.depth = depth, e.layer = layer, e.weight = weight, e.ray = ray;
    e.lights_total = s.lights.size();
  }
  SurfaceHit h;
  if (!find_surface(s, ray, cone, nullptr, h, counts.alpha)) {
    if (settings.events) (*settings.events)[event].radiance = s.scene->image.background;
    return s.scene->image.background;
  }
  const SceneHit& hit = h.hit;
  const SurfacePoint sp = surface_point(s, h.segment, hit);
  const SurfaceShading sh = shade_surface(s, sp, ray.d, cone.at(h.distance));
  const scene::Material& m = s.scene->materials[sp.material];
  const scene::PhongModel& ph = s.phong[sp.material];
  const bool front = dot(sp.ng, ray.d) < 0;
  const Vec3 ng = front ? sp.ng : -sp.ng;  // both normals on the side the ray comes from
  Vec3 ns = front ? sh.ns : -sh.ns;
  if (m.shading == scene::ShadingMode::Flat) ns = ng;
  const Vec3 v = -ray.d;
  const Color base = sh.base;
  const float kt = ph.transparency, kr = sh.spec.reflectivity;
  // Blend: the surface takes alpha of the result, the ray continuing behind it the rest.
  const bool blend =
      m.alpha_mode == scene::AlphaMode::Blend && sh.alpha < 1 && layer < kMaxAlphaLayers;
  const float coverage = blend ? std::fmax(sh.alpha, 0.0f) : 1.0f;
  const RayCone out_cone = continue_cone(cone, h.distance);

  Color result;
  size_t lights_seen = 0;
  if (m.shading == scene::ShadingMode::Unlit) {
    result = base;
  } else {
    if (scratch.visible.size() <= static_cast<size_t>(depth)) scratch.visible.resize(depth + 1);
    std::vector<shading::ShadingLight>& lights = scratch.visible[static_cast<size_t>(depth)];
    visible_lights(s, sp, ng, ns, settings.shadows, lights, counts);
    lights_seen = lights.size();
    const Color ambient = s.scene->ambient_light;
    if (const scene::ToonModel* toon = m.toon()) {  // banded, with the shadows Whitted casts
      result = shading::toon(*toon, base, sp.p, ns, v, lights, ambient);
    } else if (m.metal_roughness() && !(kt > 0)) {  // glTF: its own BRDF (transmission: Phong's)
      result = shading::gltf_shade(shading::gltf_brdf(base, sh.metallic, sh.roughness), base,
                                   sh.occlusion, sp.p, ns, v, lights, ambient);
    } else if (kt < 1) {
      result =
          shading::phong(ph, sh.spec, sh.occlusion, base, sp.p, ns, v, lights, ambient) * (1 - kt);
    }
    if (kt > 0 && sh.spec.ks > 0) {  // glass keeps its highlights
      scene::PhongModel spec = ph;
      spec.ka = 0, spec.kd = 0;
      result += shading::phong(spec, sh.spec, 1, base, sp.p, ns, v, lights, ambient) * kt;
    }
  }
  result += sh.emission;

  const auto trace = [&](Vec3 dir, float k, uint64_t& counter) -> Color {
    const float w = weight * coverage * k;
    if (!(k > 0) || depth >= settings.max_depth || w < settings.min_weight) return {};
    Ray r;
    r.o = offset_ray_origin(sp.p, sp.p_error, ng, dir);
    r.d = dir;
    ++counter;
    return whitted_radiance(s, settings, r, out_cone, depth + 1, w, counts, scratch) * k;
  };
  const auto mirror = [&] {
    Vec3 r = reflect(ray.d, ns);
    if (dot(r, ng) <= 0) r = reflect(ray.d, ng);  // a shading normal may tip it below the surface
    return r;
  };
  // The mirror takes kr of the light; the transparent part kt of the rest, split by Fresnel
  // (total internal reflection included): the branch weights sum to kr + kt (1 - kr) <= 1.
  const float kt_rest = kt * (1 - kr);
  if (kr > 0) result += trace(mirror(), kr, counts.reflection);
  if (kt_rest > 0) {
    const float n_i = front ? 1.0f : ph.ior, n_t = front ? ph.ior : 1.0f;
    const std::optional<Vec3> refracted = refract(ray.d, ns, n_i / n_t);
    const Fresnel f = refracted ? fresnel_dielectric(dot(v, ns), n_i, n_t) : Fresnel{1, 0};
    result += trace(mirror(), kt_rest * f.reflectance, counts.reflection);
    if (refracted && dot(*refracted, ng) < 0)
      result += trace(*refracted, kt_rest * f.transmittance, counts.refraction);
  }
  if (!front && kt > 0) {  // the ray travelled inside this medium for distance t
    const Color& a = ph.absorption;
    if (a.x > 0 || a.y > 0 || a.z > 0)
      result =
          result * Color{std::exp(-a.x * hit.t), std::exp(-a.y * hit.t), std::exp(-a.z * hit.t)};
  }
  if (blend) {  // after this surface's lights and branches are done with scratch.visible[depth]
    Ray behind = h.segment;
    behind.o = offset_ray_origin(sp.p, sp.p_error, sp.ng, ray.d);
    behind.t_max -= hit.t;
    ++counts.alpha;
    const Color continued = whitted_radiance(s, settings, behind, out_cone, depth,
                                             weight * (1 - coverage), counts, scratch, layer + 1);
    result = result * coverage + continued * (1 - coverage);
  }
  if (!is_finite(result)) {
    ++counts.nonfinite;
    result = {};
  }
  if (settings.events) {
    WhittedEvent& e = (*settings.events)[event];
    e.hit = true, e.instance = hit.instance, e.triangle = hit.triangle, e.t = hit.t;
    e.material = sp.material, e.front = front, e.normal = ng;
    e.base = base, e.emission = sh.emission;
    e.alpha = sh.alpha, e.reflectivity = kr, e.transparency = kt;
    e.lights_visible = lights_seen;
    e.radiance = result;
  }
  return result;
}

}  // namespace candela::trace
