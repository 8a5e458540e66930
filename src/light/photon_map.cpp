// Jensen's two-pass photon mapping (see photon_map.h).
#include "light/photon_map.h"

#include <algorithm>
#include <cmath>

#include "light/bsdf.h"
#include "light/render_gi.h"
#include "trace/ray_offset.h"
#include "trace/surface_shading.h"

namespace candela::light {
namespace {

constexpr int kGatherDeltaBounces = 4;  // delta bounces a final-gather ray may follow

// Traces photons [begin, end) of one emission; caustic: store only L S+ D paths.
void trace_photons(const GiScene& g, const PhotonSettings& ps, uint32_t map_id, uint64_t seed,
                   float inv_n, size_t begin, size_t end, bool caustic, std::vector<Photon>& out) {
  for (size_t i = begin; i < end; ++i) {
    SampleRng rng =
        SampleRng::make(static_cast<uint32_t>(i), map_id, static_cast<uint32_t>(i >> 32), seed);
    const float u0 = rng.next(), u1 = rng.next(), u2 = rng.next(), u3 = rng.next(), u4 = rng.next();
    const EmittedPhoton e = emit_photon(g.lights, u0, u1, u2, u3, u4);
    Color power = e.power * inv_n;
    if (!(max_component(power) > 0)) continue;
    trace::Ray ray;
    ray.o = trace::offset_ray_origin(e.p, e.n, e.d);
    ray.d = e.d;
    bool specular_only = true;
    for (int bounce = 0; bounce < ps.max_bounces; ++bounce) {
      trace::SurfaceHit h;
      uint64_t passes = 0;
      if (!find_surface(*g.trace, ray, trace::RayCone{}, &rng, h, passes))
        break;  // photons: level 0
      const trace::SurfacePoint sp = trace::surface_point(*g.trace, h.segment, h.hit);
      const trace::SurfaceShading sh = trace::shade_surface(*g.trace, sp, ray.d, 0);
      const Vec3 wo = -normalize(ray.d);
      const Bsdf b = surface_bsdf(*g.trace, sp, sh, wo);
      if (b.black()) break;
      if (b.has_smooth()) {
        if (!caustic || (bounce > 0 && specular_only)) out.push_back({sp.p, wo, power});
        if (caustic) break;
      }
      const float ul = rng.next(), v1 = rng.next(), v2 = rng.next();
      const std::optional<BsdfSample> bs = bsdf_sample(b, wo, ul, v1, v2);
      if (!bs) break;
      specular_only = specular_only && bs->delta;
      if (caustic && !specular_only) break;
      const float q = std::min(1.0f, max_component(bs->weight));
      if (!(rng.next() < q)) break;
      power = power * bs->weight / q;
      ray.o = trace::offset_ray_origin(sp.p, sp.p_error, b.ng, bs->wi);
      ray.d = bs->wi;
      ray.t_max = trace::kInfinity;
    }
  }
}

PhotonKdTree shoot(const GiScene& g, const PhotonSettings& ps, uint32_t map_id, uint64_t seed,
                   int count, bool caustic, parallel::Executor& ex) {
  constexpr size_t kChunk = 4096;
  const size_t n = static_cast<size_t>(std::max(0, count));
  const size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::vector<Photon>> parts(chunks);
  const float inv_n = n ? 1.0f / static_cast<float>(n) : 0;
  ex.parallel_for(chunks, 1, [&](size_t b, size_t e) {
    for (size_t c = b; c < e; ++c)
      trace_photons(g, ps, map_id, seed, inv_n, c * kChunk, std::min(n, (c + 1) * kChunk), caustic,
                    parts[c]);
  });
  std::vector<Photon> all;
  for (auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return build_photon_kdtree(std::move(all));
}

}  // namespace

PhotonMaps build_photon_maps(const GiScene& g, const PhotonSettings& ps, const PathSettings&,
                             uint64_t seed, parallel::Executor& ex) {
  PhotonMaps maps;
  maps.radius = ps.max_radius > 0 ? ps.max_radius : 0.05f * g.lights.scene_radius;
  maps.global = shoot(g, ps, 1, seed, ps.global_photons, false, ex);
  maps.caustic = shoot(g, ps, 2, seed, ps.caustic_photons, true, ex);
  return maps;
}

Color photon_estimate(const PhotonKdTree& map, const PhotonSettings& ps, float radius,
                      const Bsdf& b, Vec3 p, Vec3 wo) {
  if (map.size() == 0) return {};
  thread_local std::vector<PhotonNeighbour> found;
  float max_d2 = radius * radius;
  nearest_photons(map, p, static_cast<size_t>(std::max(1, ps.k_nearest)), max_d2, found);
  if (found.empty()) return {};
  float r2 = 0;
  for (const PhotonNeighbour& f : found) r2 = std::max(r2, f.d2);
  if (found.size() < static_cast<size_t>(ps.k_nearest)) r2 = radius * radius;
  if (!(r2 > 0)) return {};
  const float r = std::sqrt(r2);
  Color sum;
  for (const PhotonNeighbour& f : found) {
    const Photon& ph = map.photons[f.index];
    if (dot(ph.wi, b.ng) <= 0) continue;  // arrived at the other side
    // Disc check (Jensen 2001, section 7.1): photons off the tangent plane lie on another surface.
    if (std::fabs(dot(ph.p - p, b.ng)) > 0.1f * r) continue;
    const float w = 1 - std::sqrt(f.d2) / r;  // cone filter, k = 1
    sum += bsdf_eval(b, wo, ph.wi) * ph.power * w;
  }
  return sum * (1 / ((1 - 2.0f / 3.0f) * kPi * r2));
}

Color photon_radiance(const GiScene& g, const PhotonMaps& maps, const PhotonSettings& ps,
                      const PathSettings& path, trace::Ray ray, trace::RayCone cone,
                      PathSampler& sampler, PathCounts& counts) {
  SampleRng& rng = sampler.rng;  // alpha-blended surfaces, bounces inside a gather ray
  const trace::TraceScene& s = *g.trace;
  Color L, beta{1, 1, 1};
  ++counts.camera;
  PathEvent* e = nullptr;  // --debug-pixel's record of this vertex
  for (int depth = 0; depth <= path.max_depth; ++depth) {
    if (path.events) {
      e = &path.events->emplace_back();
      e->depth = depth, e->ray = ray, e->beta = beta;
    }
    trace::SurfaceHit h;
    if (!find_surface(s, ray, cone, &rng, h, counts.alpha)) {
      // Without an environment the camera sees the background, which lights nothing.
      const Color escaped = g.lights.environment || depth > 0
                                ? beta * escaped_radiance(g.lights, normalize(ray.d))
                                : s.scene->image.background;
      L += escaped;
      if (e) e->emitted = escaped, e->end = "escaped";
      break;
    }
    const trace::SurfacePoint sp = trace::surface_point(s, h.segment, h.hit);
    const trace::SurfaceShading sh = trace::shade_surface(s, sp, ray.d, cone.at(h.distance));
    const Vec3 wo = -normalize(ray.d);
    if (e) {
      e->hit = true, e->instance = h.hit.instance, e->triangle = h.hit.triangle, e->t = h.hit.t;
      e->material = sp.material;
    }
    if (const uint32_t a = g.lights.area_of_instance[h.hit.instance]; a != trace::kNoHit) {
      const Color emitted = beta * area_emission(g.lights.area[a], sp.ng, wo, sh.emission);
      L += emitted;
      if (e) e->emitted = emitted;
    }
    const Bsdf b = surface_bsdf(s, sp, sh, wo);
    cone = trace::continue_cone(cone, h.distance);  // used only if a delta lobe continues the path
    if (b.black()) break;
    // Stratified pairs, drawn whether or not they are used: (light pick, continuation lobe),
    // the light point, the continuation direction, then a (lobe, unused) and a direction pair
    // per gather ray.
    const Vec2 picks = sampler.next2d(), light_uv = sampler.next2d(), dir_uv = sampler.next2d();
    if (b.has_smooth()) {
      const float p_smooth = b.p_diffuse + b.p_glossy;
      Color here = direct_light(g, sp, b, wo, picks.x, light_uv.x, light_uv.y, counts, false);
      here += photon_estimate(maps.caustic, ps, maps.radius, b, sp.p, wo);
      if (ps.gather_rays <= 0) {
        here = photon_estimate(maps.global, ps, maps.radius, b, sp.p, wo);  // the map alone
      } else {
        for (int k = 0; k < ps.gather_rays; ++k) {
          // A gather ray from the non-delta lobes only (rescaled so that u covers them).
          const float ul = sampler.next1d() * p_smooth;
          const Vec2 u = sampler.next2d();
          const std::optional<BsdfSample> bs = bsdf_sample(b, wo, ul, u.x, u.y);
          if (!bs || bs->delta) continue;
          Color w = bs->weight * p_smooth;  // the lobe pick was forced into the smooth lobes
          trace::Ray gr{trace::offset_ray_origin(sp.p, sp.p_error, b.ng, bs->wi), bs->wi,
                        trace::kInfinity};
          for (int d = 0; d <= kGatherDeltaBounces; ++d) {
            trace::SurfaceHit gh;
            ++counts.bounce;
            // An escaping gather ray adds nothing: the environment is a light, so its direct
            // part is direct_light's and its caustics are the caustic map's.
            if (!find_surface(s, gr, trace::RayCone{}, &rng, gh, counts.alpha))
              break;  // after a diffuse bounce: level 0
            const trace::SurfacePoint gp = trace::surface_point(s, gh.segment, gh.hit);
            const trace::SurfaceShading gsh = trace::shade_surface(s, gp, gr.d, 0);
            const Vec3 gwo = -normalize(gr.d);
            const Bsdf gb = surface_bsdf(s, gp, gsh, gwo);
            if (gb.black()) break;
            if (gb.has_smooth()) {
              here += w * photon_estimate(maps.global, ps, maps.radius, gb, gp.p, gwo) *
                      (1.0f / static_cast<float>(ps.gather_rays));
              break;
            }
            const std::optional<BsdfSample> gs =
                bsdf_sample(gb, gwo, rng.next(), rng.next(), rng.next());
            if (!gs) break;
            w = w * gs->weight;
            gr = trace::Ray{trace::offset_ray_origin(gp.p, gp.p_error, gb.ng, gs->wi), gs->wi,
                            trace::kInfinity};
          }
        }
      }
      L += beta * here;
      if (e) e->direct = beta * here;
      // Delta lobes of a mixed material continue the camera path; smooth ones were gathered.
      if (p_smooth >= 1) break;
      const float ul = p_smooth + picks.y * (1 - p_smooth);
      const std::optional<BsdfSample> bs = bsdf_sample(b, wo, ul, dir_uv.x, dir_uv.y);
      if (!bs) break;
      beta = beta * bs->weight * (1 - p_smooth);
      ray = trace::Ray{trace::offset_ray_origin(sp.p, sp.p_error, b.ng, bs->wi), bs->wi,
                       trace::kInfinity};
      ++counts.bounce;
      continue;
    }
    const std::optional<BsdfSample> bs = bsdf_sample(b, wo, picks.y, dir_uv.x, dir_uv.y);
    if (!bs) break;
    beta = beta * bs->weight;
    ray = trace::Ray{trace::offset_ray_origin(sp.p, sp.p_error, b.ng, bs->wi), bs->wi,
                     trace::kInfinity};
    ++counts.bounce;
    if (depth >= path.rr_depth && !survive_russian_roulette(beta, rng)) break;
  }
  if (!is_finite(L)) {
    ++counts.nonfinite;
    return {};
  }
  return L;
}

}  // namespace candela::light
