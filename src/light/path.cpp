// Path tracer with next-event estimation and MIS (see path.h).
#include "light/path.h"

#include <algorithm>
#include <cmath>

#include "light/bsdf.h"
#include "trace/ray_offset.h"
#include "trace/surface_shading.h"

namespace candela::light {
namespace {

float power_heuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0 ? a2 / (a2 + b2) : 0;
}

}  // namespace

Color direct_light(const GiScene& g, const trace::SurfacePoint& sp, const Bsdf& b, Vec3 wo,
                   float u0, float u1, float u2, PathCounts& counts, bool mis) {
  LightSample ls;
  if (!sample_light(g.lights, sp.p, u0, u1, u2, ls)) return {};
  const float cos_i = dot(ls.wi, b.n);
  if (cos_i <= 0) return {};
  const Color f = bsdf_eval(b, wo, ls.wi);
  if (!(max_component(f) > 0)) return {};
  trace::Ray shadow;
  if (std::isfinite(ls.dist)) {  // both ends offset by the one rule (ray_offset.h)
    shadow = trace::ray_between(sp.p, sp.p_error, b.ng, ls.point, ls.normal);
  } else {
    shadow.o = trace::offset_ray_origin(sp.p, sp.p_error, b.ng, ls.wi);
    shadow.d = ls.wi;
  }
  ++counts.shadow;
  if (occluded(*g.trace, shadow)) return {};
  const float w = ls.delta || !mis ? 1.0f : power_heuristic(ls.pdf, bsdf_pdf(b, wo, ls.wi));
  return f * ls.li * (cos_i * w / ls.pdf);
}

Color path_radiance(const GiScene& g, const PathSettings& settings, trace::Ray ray,
                    trace::RayCone cone, PathSampler& sampler, PathCounts& counts) {
  SampleRng& rng = sampler.rng;  // alpha-blended surfaces
  const trace::TraceScene& s = *g.trace;
  Color L, beta{1, 1, 1};
  // The last bounce was a delta lobe (or the camera), or no light is sampled: no MIS on emission.
  bool specular = true;
  float prev_pdf = 0;
  Vec3 prev_p;
  ++counts.camera;
  PathEvent* e = nullptr;
  const auto end = [&](const char* why) {
    if (e) e->end = why;
  };
  for (int depth = 0;; ++depth) {
    if (settings.events) {
      e = &settings.events->emplace_back();
      e->depth = depth, e->ray = ray, e->beta = beta;
    }
    trace::SurfaceHit h;
    if (!find_surface(s, ray, cone, &rng, h, counts.alpha)) {
      if (g.lights.environment) {
        const Vec3 w = normalize(ray.d);
        const float mis =
            specular ? 1.0f : power_heuristic(prev_pdf, environment_light_pdf(g.lights, w));
        L += beta * escaped_radiance(g.lights, w) * mis;
        if (e) e->emitted = beta * escaped_radiance(g.lights, w) * mis;
      } else if (depth == 0) {
        L += s.scene->image.background;  // seen by the camera only: it lights nothing
      }
      end("escaped");
      break;
    }
    const trace::SceneHit& hit = h.hit;
    const trace::SurfacePoint sp = trace::surface_point(s, h.segment, hit);
    const trace::SurfaceShading sh = trace::shade_surface(s, sp, ray.d, cone.at(h.distance));
    const Vec3 wo = -normalize(ray.d);
    if (e) {
      e->hit = true, e->instance = hit.instance, e->triangle = hit.triangle, e->t = hit.t;
      e->material = sp.material;
    }
    if (const uint32_t a = g.lights.area_of_instance[hit.instance]; a != trace::kNoHit) {
      const Color le = area_emission(g.lights.area[a], sp.ng, wo, sh.emission);
      if (max_component(le) > 0) {
        const float w = specular ? 1.0f
                                 : power_heuristic(prev_pdf, light_pdf(g.lights, a, hit.triangle,
                                                                       prev_p, sp.p, sp.ng));
        L += beta * le * w;
        if (e) e->emitted = beta * le * w;
      }
    }
    if (depth >= settings.max_depth) {
      end("max depth");
      break;
    }
    const Bsdf b = surface_bsdf(s, sp, sh, wo);
    if (b.black()) {
      end("black BSDF");
      break;
    }
    // Four stratified pairs per vertex: (light pick, lobe pick), the light point, the BSDF
    // direction, (roulette, unused); drawn whether or not they are used, so every vertex of
    // every sample of a pixel reads the same pairs for the same purpose.
    const Vec2 picks = sampler.next2d(), light_uv = sampler.next2d(), dir_uv = sampler.next2d();
    const float u_roulette = sampler.next1d();
    if (settings.nee && b.has_smooth()) {
      const Color d =
          beta * direct_light(g, sp, b, wo, picks.x, light_uv.x, light_uv.y, counts, true);
      L += d;
      if (e) e->direct = d;
    }
    const std::optional<BsdfSample> bs = bsdf_sample(b, wo, picks.y, dir_uv.x, dir_uv.y);
    if (!bs) {
      end("no BSDF sample");
      break;
    }
    if (e) e->sampled = true, e->wi = bs->wi, e->pdf = bs->pdf, e->delta = bs->delta;
    beta = beta * bs->weight;
    specular = bs->delta || !settings.nee;
    prev_pdf = bs->pdf;
    prev_p = sp.p;
    ray.o = trace::offset_ray_origin(sp.p, sp.p_error, b.ng, bs->wi);
    ray.d = bs->wi;
    ray.t_max = trace::kInfinity;
    cone = bs->delta ? trace::continue_cone(cone, h.distance) : trace::RayCone{};
    ++counts.bounce;
    if (depth + 1 >= settings.rr_depth && !survive_russian_roulette(beta, u_roulette)) {
      end("Russian roulette");
      break;
    }
  }
  if (!is_finite(L)) {
    ++counts.nonfinite;
    return {};
  }
  return L;
}

}  // namespace candela::light
