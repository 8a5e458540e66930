// Lambert + normalized Phong + mirror + dielectric mixture BSDF, or the glTF BRDF (see bsdf.h).
// Lafortune and Willems 1994 for the gloss lobe; pbrt-v3 sections 8.2 and 13.6 for Fresnel and
// sampling.
#include "light/bsdf.h"

#include <algorithm>
#include <cmath>

#include "trace/optics.h"

namespace candela::light {
namespace {

Color clamp01(Color c) {
  return {std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f), std::clamp(c.z, 0.0f, 1.0f)};
}

// The gloss lobe's axis: wo mirrored about n.
Vec3 mirror_of(Vec3 wo, Vec3 n) {
  return n * (2 * dot(wo, n)) - wo;
}

}  // namespace

Vec2 sample_concentric_disk(float u1, float u2) {
  // Shirley and Chiu 1997: squares to rings, so strata stay compact and the density is uniform.
  const float ox = 2 * u1 - 1, oy = 2 * u2 - 1;
  float r = 0, phi = 0;
  if (ox != 0 || oy != 0) {
    if (std::fabs(ox) > std::fabs(oy)) {
      r = ox, phi = (kPi / 4) * (oy / ox);
    } else {
      r = oy, phi = kPi / 2 - (kPi / 4) * (ox / oy);
    }
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

Vec3 sample_cosine_hemisphere(Vec3 n, float u1, float u2) {
  // A concentric-disk point lifted to the hemisphere (Malley's method).
  const Vec2 d = sample_concentric_disk(u1, u2);
  const float x = d.x, y = d.y;
  const float z = std::sqrt(std::max(0.0f, 1 - x * x - y * y));
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  return normalize(t * x + b * y + n * z);
}

Bsdf make_bsdf(const scene::PhongModel& m, Color base, Vec3 ng, Vec3 ns, Vec3 wo) {
  return make_bsdf(m, shading::specular_terms(m), base, ng, ns, wo);
}

Bsdf make_bsdf(const scene::PhongModel& m, const shading::SpecularTerms& st, Color base, Vec3 ng,
               Vec3 ns, Vec3 wo) {
  Bsdf b;
  const bool front = dot(ng, wo) >= 0;
  b.ng = front ? ng : -ng;
  b.n = front ? ns : -ns;
  if (dot(b.n, b.ng) <= 0) b.n = b.ng;
  b.exponent = std::max(0.0f, st.shininess);
  b.n_i = front ? 1.0f : m.ior;
  b.n_t = front ? m.ior : 1.0f;
  b.eta = b.n_i / b.n_t;
  const Color spec = clamp01(st.specular_color);
  switch (m.bsdf) {
    case scene::BsdfKind::Diffuse:
      b.diffuse = clamp01(base);
      break;
    case scene::BsdfKind::Mirror:
      b.mirror = spec;
      break;
    case scene::BsdfKind::Dielectric:
      b.dielectric = spec;
      break;
    case scene::BsdfKind::Glossy:
    case scene::BsdfKind::Auto: {
      float kt = 0, kr = 0;
      if (m.bsdf == scene::BsdfKind::Auto) {
        kt = std::clamp(m.transparency, 0.0f, 1.0f);
        kr = std::clamp(st.reflectivity, 0.0f, 1.0f - kt);
      }
      const float rest = 1 - kt - kr;
      Color d = clamp01(base * m.kd) * rest, g = spec * (std::max(0.0f, st.ks) * rest);
      const float total = max_component(d + g);
      if (total > rest && total > 0) d = d * (rest / total), g = g * (rest / total);
      b.diffuse = d, b.glossy = g;
      b.mirror = spec * kr;
      b.dielectric = Color{1, 1, 1} * kt;
      break;
    }
  }
  const float wd = max_component(b.diffuse), wg = max_component(b.glossy),
              wm = max_component(b.mirror), wt = max_component(b.dielectric);
  const float sum = wd + wg + wm + wt;
  if (sum > 0)
    b.p_diffuse = wd / sum, b.p_glossy = wg / sum, b.p_mirror = wm / sum, b.p_dielectric = wt / sum;
  return b;
}

Bsdf make_gltf_bsdf(Color base, float metallic, float roughness, Vec3 ng, Vec3 ns, Vec3 wo) {
  Bsdf b;
  const bool front = dot(ng, wo) >= 0;
  b.ng = front ? ng : -ng;
  b.n = front ? ns : -ns;
  // The BRDF needs wo above n: where a normal map tilts n away from wo, the surface's own.
  if (dot(b.n, b.ng) <= 0 || dot(b.n, wo) <= 0) b.n = b.ng;
  b.gltf = true;
  b.brdf = shading::gltf_brdf(clamp01(base), metallic, roughness);
  b.diffuse = b.brdf.c_diff;
  const float n_v = dot(b.n, wo);
  if (!(n_v > 0)) return b;  // grazing: black (every p 0)
  const float ps = shading::gltf_specular_probability(b.brdf, n_v);
  b.p_diffuse = 1 - ps;
  if (b.brdf.delta()) {
    b.mirror = shading::schlick_fresnel(b.brdf.f0, n_v);
    b.p_mirror = ps;
  } else {
    b.p_glossy = ps;
  }
  return b;
}

Bsdf surface_bsdf(const trace::TraceScene& s, const trace::SurfacePoint& sp,
                  const trace::SurfaceShading& sh, Vec3 wo) {
  const scene::MetalRoughnessModel* mr = s.scene->materials[sp.material].metal_roughness();
  if (mr && !(mr->transmission > 0))
    return make_gltf_bsdf(sh.base, sh.metallic, sh.roughness, sp.ng, sh.ns, wo);
  return make_bsdf(s.phong[sp.material], sh.spec, sh.base, sp.ng, sh.ns, wo);
}

Color bsdf_eval(const Bsdf& b, Vec3 wo, Vec3 wi) {
  if (b.gltf) return dot(wi, b.ng) > 0 ? shading::gltf_brdf_eval(b.brdf, b.n, wo, wi) : Color{};
  if (dot(wi, b.ng) <= 0 || dot(wi, b.n) <= 0) return {};
  Color f = b.diffuse * (1 / kPi);
  if (b.p_glossy > 0) {
    const float c = dot(wi, mirror_of(wo, b.n));
    if (c > 0) f += b.glossy * ((b.exponent + 2) / (2 * kPi) * std::pow(c, b.exponent));
  }
  return f;
}

float bsdf_pdf(const Bsdf& b, Vec3 wo, Vec3 wi) {
  if (b.gltf) return dot(wi, b.ng) > 0 ? shading::gltf_brdf_pdf(b.brdf, b.n, wo, wi) : 0.0f;
  const float cos_n = dot(wi, b.n);
  if (dot(wi, b.ng) <= 0 || cos_n <= 0) return 0;
  float pdf = b.p_diffuse * cos_n / kPi;
  if (b.p_glossy > 0) {
    const float c = dot(wi, mirror_of(wo, b.n));
    if (c > 0) pdf += b.p_glossy * (b.exponent + 1) / (2 * kPi) * std::pow(c, b.exponent);
  }
  return pdf;
}

std::optional<BsdfSample> bsdf_sample(const Bsdf& b, Vec3 wo, float u, float u1, float u2) {
  BsdfSample s;
  if (b.gltf) {
    if (b.black()) return std::nullopt;
    // gltf_brdf_sample takes its GGX lobe below p_specular; here it lies above p_diffuse.
    const auto g = shading::gltf_brdf_sample(b.brdf, b.n, wo, 1 - u, u1, u2);
    if (!g || dot(g->l, b.ng) <= 0) return std::nullopt;
    s.wi = g->l, s.weight = g->weight, s.pdf = g->pdf, s.delta = g->delta;
    return s;
  }
  if (u < b.p_diffuse + b.p_glossy) {
    if (u < b.p_diffuse) {
      s.wi = sample_cosine_hemisphere(b.n, u1, u2);
    } else {
      const Vec3 axis = mirror_of(wo, b.n);
      const float cos_a = std::pow(u1, 1 / (b.exponent + 1));
      const float sin_a = std::sqrt(std::max(0.0f, 1 - cos_a * cos_a));
      const float phi = 2 * kPi * u2;
      Vec3 t, bt;
      orthonormal_basis(axis, t, bt);
      s.wi = normalize(t * (sin_a * std::cos(phi)) + bt * (sin_a * std::sin(phi)) + axis * cos_a);
    }
    s.pdf = bsdf_pdf(b, wo, s.wi);
    if (!(s.pdf > 0)) return std::nullopt;
    s.weight = bsdf_eval(b, wo, s.wi) * (dot(s.wi, b.n) / s.pdf);
    return s;
  }
  s.delta = true;
  if (u < b.p_diffuse + b.p_glossy + b.p_mirror) {
    s.wi = mirror_of(wo, b.n);
    if (dot(s.wi, b.ng) <= 0) s.wi = mirror_of(wo, b.ng);
    s.pdf = b.p_mirror;
    s.weight = b.mirror * (1 / b.p_mirror);
    return s;
  }
  if (!(b.p_dielectric > 0)) return std::nullopt;
  const float cos_i = std::clamp(dot(wo, b.n), 0.0f, 1.0f);
  const std::optional<Vec3> refracted = trace::refract(-wo, b.n, b.eta);
  const trace::Fresnel f =
      refracted ? trace::fresnel_dielectric(cos_i, b.n_i, b.n_t) : trace::Fresnel{1, 0};
  // Reuse the lobe coordinate to choose reflection (probability F) or refraction.
  const float lo = b.p_diffuse + b.p_glossy + b.p_mirror;
  const float v = (u - lo) / b.p_dielectric;
  s.pdf = b.p_dielectric;
  s.weight = b.dielectric * (1 / b.p_dielectric);
  if (v < f.reflectance || !refracted) {
    s.wi = mirror_of(wo, b.n);
    if (dot(s.wi, b.ng) <= 0) s.wi = mirror_of(wo, b.ng);
    return s;
  }
  s.wi = normalize(*refracted);
  if (dot(s.wi, b.ng) >= 0) return std::nullopt;
  s.transmitted = true;
  return s;
}

}  // namespace candela::light
