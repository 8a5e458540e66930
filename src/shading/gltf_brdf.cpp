// The glTF 2.0 metal-roughness BRDF and its sampling (see gltf_brdf.h).
#include "shading/gltf_brdf.h"

#include <algorithm>
#include <cmath>

namespace candela::shading {
namespace {

float mean(Color c) {
  return (c.x + c.y + c.z) / 3;
}

Vec3 reflect_about(Vec3 v, Vec3 h) {
  return h * (2 * dot(v, h)) - v;
}

// The diffuse lobe's density at cosine n_l (cosine-weighted hemisphere).
float diffuse_pdf(float n_l) {
  return n_l / kPi;
}

// The specular lobe's density at l with half vector h (visible normals, Heitz 2018 eq. 17).
float specular_pdf(float alpha, float n_v, float n_h) {
  return smith_masking(alpha, n_v) * ggx_distribution(alpha, n_h) / (4 * n_v);
}

}  // namespace

GltfBrdf gltf_brdf(Color base, float metallic, float roughness) {
  GltfBrdf b;
  const float m = std::clamp(metallic, 0.0f, 1.0f), r = std::clamp(roughness, 0.0f, 1.0f);
  b.c_diff = lerp(base, Color{}, m);
  b.f0 = lerp(Color{0.04f, 0.04f, 0.04f}, base, m);
  b.alpha = r * r;
  return b;
}

float ggx_distribution(float alpha, float n_h) {
  if (n_h <= 0) return 0;
  const float a2 = alpha * alpha;
  const float d = n_h * n_h * (a2 - 1) + 1;
  return a2 / (kPi * d * d);
}

float smith_visibility(float alpha, float n_l, float n_v) {
  const float a2 = alpha * alpha;
  const float gv = n_l * std::sqrt(n_v * n_v * (1 - a2) + a2);
  const float gl = n_v * std::sqrt(n_l * n_l * (1 - a2) + a2);
  const float s = gv + gl;
  return s > 0 ? 0.5f / s : 0.0f;
}

float smith_masking(float alpha, float n_w) {
  const float a2 = alpha * alpha;
  return 2 * n_w / (n_w + std::sqrt(a2 + (1 - a2) * n_w * n_w));
}

Color schlick_fresnel(Color f0, float v_h) {
  const float c = 1 - std::clamp(std::fabs(v_h), 0.0f, 1.0f);
  const float c5 = (c * c) * (c * c) * c;
  return f0 + (Color{1, 1, 1} - f0) * c5;
}

Color gltf_brdf_eval(const GltfBrdf& b, Vec3 n, Vec3 v, Vec3 l) {
  const float n_l = dot(n, l), n_v = dot(n, v);
  if (n_l <= 0 || n_v <= 0) return {};
  const Vec3 hsum = v + l;
  const float len = length(hsum);
  if (!(len > 0)) return {};
  const Vec3 h = hsum / len;
  const Color F = schlick_fresnel(b.f0, dot(v, h));
  Color f = (Color{1, 1, 1} - F) * b.c_diff * (1 / kPi);
  if (!b.delta())
    f += F * (ggx_distribution(b.alpha, dot(n, h)) * smith_visibility(b.alpha, n_l, n_v));
  return f;
}

float gltf_specular_probability(const GltfBrdf& b, float n_v) {
  const Color F = schlick_fresnel(b.f0, n_v);
  const float s = mean(F), d = mean((Color{1, 1, 1} - F) * b.c_diff);
  return s + d > 0 ? s / (s + d) : 1.0f;
}

float gltf_brdf_pdf(const GltfBrdf& b, Vec3 n, Vec3 v, Vec3 l) {
  const float n_l = dot(n, l), n_v = dot(n, v);
  if (n_l <= 0 || n_v <= 0) return 0;
  const float ps = gltf_specular_probability(b, n_v);
  float pdf = (1 - ps) * diffuse_pdf(n_l);
  if (!b.delta()) {
    const Vec3 h = normalize(v + l);
    pdf += ps * specular_pdf(b.alpha, n_v, dot(n, h));
  }
  return pdf;
}

Vec3 sample_ggx_vndf(Vec3 v, float alpha, float u1, float u2) {
  // The view direction stretched to the hemisphere configuration (alpha = 1).
  const Vec3 vh = normalize(Vec3{alpha * v.x, alpha * v.y, v.z});
  const float lensq = vh.x * vh.x + vh.y * vh.y;
  const Vec3 t1 = lensq > 0 ? Vec3{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3{1, 0, 0};
  const Vec3 t2 = cross(vh, t1);
  // A uniform disk point, warped onto the projected visible hemisphere.
  const float r = std::sqrt(u1), phi = 2 * kPi * u2;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1 + vh.z);
  p2 = (1 - s) * std::sqrt(std::max(0.0f, 1 - p1 * p1)) + s * p2;
  const Vec3 nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0f, 1 - p1 * p1 - p2 * p2));
  // Back to the ellipsoid configuration.
  return normalize(Vec3{alpha * nh.x, alpha * nh.y, std::max(0.0f, nh.z)});
}

std::optional<GltfSample> gltf_brdf_sample(const GltfBrdf& b, Vec3 n, Vec3 v, float u_lobe,
                                           float u1, float u2) {
  const float n_v = dot(n, v);
  if (n_v <= 0) return std::nullopt;
  const float ps = gltf_specular_probability(b, n_v);
  GltfSample s;
  Vec3 t, bt;
  orthonormal_basis(n, t, bt);
  if (u_lobe < ps) {
    if (b.delta()) {
      s.l = reflect_about(v, n);
      s.delta = true;
      s.pdf = ps;
      s.weight = schlick_fresnel(b.f0, n_v) * (1 / ps);
      return s;
    }
    const Vec3 v_local{dot(v, t), dot(v, bt), n_v};
    const Vec3 h_local = sample_ggx_vndf(v_local, b.alpha, u1, u2);
    const Vec3 h = t * h_local.x + bt * h_local.y + n * h_local.z;
    s.l = normalize(reflect_about(v, h));
  } else {
    // Cosine-weighted (Malley: a uniform disk point lifted), the disk point by polar mapping.
    const float r = std::sqrt(u1), phi = 2 * kPi * u2;
    const float x = r * std::cos(phi), y = r * std::sin(phi);
    s.l = normalize(t * x + bt * y + n * std::sqrt(std::max(0.0f, 1 - x * x - y * y)));
  }
  const float n_l = dot(n, s.l);
  if (n_l <= 0) return std::nullopt;
  s.pdf = gltf_brdf_pdf(b, n, v, s.l);
  if (!(s.pdf > 0)) return std::nullopt;
  s.weight = gltf_brdf_eval(b, n, v, s.l) * (n_l / s.pdf);
  return s;
}

Color gltf_shade(const GltfBrdf& b, Color base, float occlusion, Vec3 p, Vec3 n, Vec3 v,
                 std::span<const ShadingLight> lights, Color ambient) {
  Color result = ambient * occlusion * base;
  for (const ShadingLight& light : lights) {
    Vec3 l;
    float scale;
    if (!light_incidence(light, p, l, scale)) continue;
    const float n_l = dot(n, l);
    if (n_l <= 0) continue;
    result += gltf_brdf_eval(b, n, v, l) * light.radiance * (n_l * scale);
  }
  return result;
}

}  // namespace candela::shading
