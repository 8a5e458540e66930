// Phong and Blinn-Phong local illumination (Phong 1975; Blinn 1977).
#include "shading/phong.h"

#include <algorithm>
#include <cmath>

namespace candela::shading {

std::vector<ShadingLight> prepare_lights(std::span<const scene::Light> lights,
                                         const Mat4& space_from_world) {
  std::vector<ShadingLight> out;
  out.reserve(lights.size());
  for (const scene::Light& light : lights) {
    ShadingLight s;
    if (const auto* d = std::get_if<scene::DirectionalLight>(&light)) {
      s.kind = ShadingLight::Kind::Directional;
      s.to_light = normalize(-transform_vector(space_from_world, d->direction));
      s.radiance = d->color * d->intensity;
    } else if (const auto* p = std::get_if<scene::PointLight>(&light)) {
      s.kind = ShadingLight::Kind::Point;
      s.position = transform_point(space_from_world, p->position);
      s.radiance = p->color * p->intensity;
      s.attenuation = p->attenuation;
    } else if (const auto* sp = std::get_if<scene::SpotLight>(&light)) {
      s.kind = ShadingLight::Kind::Spot;
      s.position = transform_point(space_from_world, sp->position);
      s.spot_axis = normalize(transform_vector(space_from_world, sp->direction));
      s.radiance = sp->color * sp->intensity;
      s.attenuation = sp->attenuation;
      const float inner = std::min(sp->inner_angle_deg, sp->outer_angle_deg);
      s.cos_inner = std::cos(radians(inner));
      s.cos_outer = std::cos(radians(sp->outer_angle_deg));
    }
    out.push_back(s);
  }
  return out;
}

namespace {

// One body for both entry points; inlined into each, so the material's own terms compile to
// what they did before per-point terms existed.
[[gnu::always_inline]] inline Color phong_lit(float ka, float kd, Color specular_color, float ks,
                                              float shininess, bool blinn, Color base, Vec3 p,
                                              Vec3 n, Vec3 v, std::span<const ShadingLight> lights,
                                              Color ambient) {
  Color result = ambient * base * ka;
  for (const ShadingLight& light : lights) {
    Vec3 l;
    float scale;
    if (!light_incidence(light, p, l, scale)) continue;
    const float n_dot_l = dot(n, l);
    if (n_dot_l <= 0) continue;
    Color c = base * (kd * n_dot_l);
    if (ks > 0) {
      float s;
      if (blinn) {
        s = std::max(0.0f, dot(n, normalize(l + v)));
      } else {
        const Vec3 r = n * (2 * n_dot_l) - l;
        s = std::max(0.0f, dot(r, v));
      }
      if (s > 0) c += specular_color * (ks * std::pow(s, shininess));
    }
    result += c * light.radiance * scale;
  }
  return result;
}

}  // namespace

Color phong(const scene::PhongModel& m, Color base, Vec3 p, Vec3 n, Vec3 v,
            std::span<const ShadingLight> lights, Color ambient) {
  return phong_lit(m.ka, m.kd, m.specular_color, m.ks, m.shininess, m.blinn, base, p, n, v, lights,
                   ambient);
}

Color phong(const scene::PhongModel& m, const SpecularTerms& spec, float occlusion, Color base,
            Vec3 p, Vec3 n, Vec3 v, std::span<const ShadingLight> lights, Color ambient) {
  return phong_lit(m.ka * occlusion, m.kd, spec.specular_color, spec.ks, spec.shininess, m.blinn,
                   base, p, n, v, lights, ambient);
}

}  // namespace candela::shading
