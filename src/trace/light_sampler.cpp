// Light selection, area-light point sampling and photon emission (see light_sampler.h).
#include "trace/light_sampler.h"

#include <algorithm>
#include <cmath>

#include "trace/bsdf.h"

namespace candela::trace {
namespace {

constexpr float kPi = 3.14159265358979f;


void add_triangle(AreaLight& a, Vec3 p0, Vec3 p1, Vec3 p2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const float area = 0.5f * length(cross(e1, e2));
  if (!(area > 0)) return;
  a.v0.push_back(p0), a.e1.push_back(e1), a.e2.push_back(e2);
  a.area += area;
  a.cdf.push_back(a.area);
}

Vec3 sample_sphere(float u1, float u2) {
  const float z = 1 - 2 * u1, r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A uniform point on area light a: position and unit normal.
void sample_area_point(const AreaLight& a, float u1, float u2, Vec3& q, Vec3& n) {
  if (a.sphere) {
    n = sample_sphere(u1, u2);
    q = a.center + n * a.radius;
    return;
  }
  const float target = u1 * a.area;
  const size_t i = std::min(size_t(std::lower_bound(a.cdf.begin(), a.cdf.end(), target) - a.cdf.begin()),
                            a.cdf.size() - 1);
  const float lo = i == 0 ? 0 : a.cdf[i - 1];
  const float span = a.cdf[i] - lo;
  float r = span > 0 ? std::clamp((target - lo) / span, 0.0f, 1.0f) : 0.5f;  // reused coordinate
  const float s = std::sqrt(r);
  const float b1 = 1 - s, b2 = u2 * s;
  q = a.v0[i] + a.e1[i] * b1 + a.e2[i] * b2;
  n = normalize(cross(a.e1[i], a.e2[i]));
}

}  // namespace

LightSet build_light_set(const TraceScene& s) {
  LightSet l;
  l.delta = s.lights;
  l.area_of_instance.assign(s.instances.size(), kNoHit);
  for (uint32_t i = 0; i < s.instances.size(); ++i) {
    const TraceInstance& ti = s.instances[i];
    const scene::Material& m = s.scene->materials[ti.material];
    if (!(max_component(m.emissive) > 0)) continue;
    AreaLight a;
    a.instance = i;
    a.radiance = m.emissive;
    a.two_sided = m.two_sided;
    const Mat4& w = ti.world_from_object;
    if (ti.accel == kNoHit && ti.shape.kind == scene::AnalyticKind::Sphere) {
      a.sphere = true;
      a.center = transform_point(w, Vec3{0, 0, 0});
      a.radius = ti.shape.size.x * length(transform_vector(w, Vec3{1, 0, 0}));
      a.area = 4 * kPi * a.radius * a.radius;
    } else if (ti.accel == kNoHit && ti.shape.kind == scene::AnalyticKind::Plane) {
      const float x = ti.shape.size.x / 2, z = ti.shape.size.z / 2;
      const Vec3 p00 = transform_point(w, Vec3{-x, 0, -z}), p01 = transform_point(w, Vec3{-x, 0, z});
      const Vec3 p11 = transform_point(w, Vec3{x, 0, z}), p10 = transform_point(w, Vec3{x, 0, -z});
      add_triangle(a, p00, p01, p11);
      add_triangle(a, p00, p11, p10);
    } else {
      const scene::Mesh& mesh = s.scene->meshes[ti.mesh];
      for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        add_triangle(a, transform_point(w, mesh.positions[mesh.indices[t]]),
                     transform_point(w, mesh.positions[mesh.indices[t + 1]]),
                     transform_point(w, mesh.positions[mesh.indices[t + 2]]));
    }
    if (!(a.area > 0)) continue;
    l.area_of_instance[i] = static_cast<uint32_t>(l.area.size());
    l.area.push_back(std::move(a));
  }
  return l;
}

Color area_emission(const AreaLight& a, Vec3 n, Vec3 w) {
  return (a.two_sided || dot(n, w) > 0) ? a.radiance : Color{};
}

bool sample_light(const LightSet& l, Vec3 p, float u0, float u1, float u2, LightSample& out) {
  const size_t count = l.count();
  if (count == 0) return false;
  const size_t k = std::min(static_cast<size_t>(u0 * static_cast<float>(count)), count - 1);
  const float pick = 1.0f / static_cast<float>(count);
  if (k < l.delta.size()) {
    const shading::ShadingLight& d = l.delta[k];
    out.delta = true;
    out.pdf = pick;
    if (d.kind == shading::ShadingLight::Kind::Directional) {
      out.wi = d.to_light;
      out.dist = kInfinity;
      out.li = d.radiance;
      return true;
    }
    const Vec3 to = d.position - p;
    const float d2 = dot(to, to);
    if (!(d2 > 0)) return false;
    out.dist = std::sqrt(d2);
    out.wi = to / out.dist;
    float scale = 1 / d2;
    if (d.kind == shading::ShadingLight::Kind::Spot) {
      const float c = dot(-out.wi, d.spot_axis);
      if (c <= d.cos_outer) return false;
      if (c < d.cos_inner) {
        const float t = (c - d.cos_outer) / (d.cos_inner - d.cos_outer);
        scale *= t * t * (3 - 2 * t);
      }
    }
    out.li = d.radiance * scale;
    out.point = d.position;
    return true;
  }
  const AreaLight& a = l.area[k - l.delta.size()];
  sample_area_point(a, u1, u2, out.point, out.normal);
  const Vec3 to = out.point - p;
  const float d2 = dot(to, to);
  if (!(d2 > 0)) return false;
  out.dist = std::sqrt(d2);
  out.wi = to / out.dist;
  const float cos_l = std::fabs(dot(out.normal, out.wi));
  out.li = area_emission(a, out.normal, -out.wi);
  if (!(cos_l > 0) || !(max_component(out.li) > 0)) return false;
  out.delta = false;
  out.pdf = pick * d2 / (cos_l * a.area);
  return true;
}

float light_pdf(const LightSet& l, const AreaLight& a, Vec3 p, Vec3 q, Vec3 n) {
  const Vec3 to = q - p;
  const float d2 = dot(to, to);
  const float cos_l = std::fabs(dot(n, to)) / std::sqrt(d2);
  if (!(cos_l > 0) || !(a.area > 0)) return 0;
  return d2 / (cos_l * a.area * static_cast<float>(l.count()));
}

EmittedPhoton emit_photon(const LightSet& l, float u0, float u1, float u2, float u3, float u4,
                          float scene_radius, Vec3 scene_center) {
  EmittedPhoton e;
  const size_t count = l.count();
  if (count == 0) return e;
  const size_t k = std::min(static_cast<size_t>(u0 * static_cast<float>(count)), count - 1);
  const float n_lights = static_cast<float>(count);
  if (k < l.delta.size()) {
    const shading::ShadingLight& d = l.delta[k];
    if (d.kind == shading::ShadingLight::Kind::Directional) {
      // A disk of the scene's radius, upstream of the scene, perpendicular to the light.
      Vec3 t, b;
      orthonormal_basis(-d.to_light, t, b);
      const float r = scene_radius * std::sqrt(u1), phi = 2 * kPi * u2;
      e.p = scene_center + d.to_light * scene_radius + (t * std::cos(phi) + b * std::sin(phi)) * r;
      e.d = -d.to_light;
      e.n = e.d;
      e.power = d.radiance * (kPi * scene_radius * scene_radius * n_lights);
      return e;
    }
    e.p = d.position;
    if (d.kind == shading::ShadingLight::Kind::Spot) {
      const float cos_a = 1 - u1 * (1 - d.cos_outer), sin_a = std::sqrt(std::max(0.0f, 1 - cos_a * cos_a));
      Vec3 t, b;
      orthonormal_basis(d.spot_axis, t, b);
      e.d = normalize(t * (sin_a * std::cos(2 * kPi * u2)) + b * (sin_a * std::sin(2 * kPi * u2)) +
                      d.spot_axis * cos_a);
      float scale = 1;
      if (cos_a < d.cos_inner) {
        const float s = (cos_a - d.cos_outer) / (d.cos_inner - d.cos_outer);
        scale = s * s * (3 - 2 * s);
      }
      e.power = d.radiance * (scale * 2 * kPi * (1 - d.cos_outer) * n_lights);
    } else {
      e.d = sample_sphere(u1, u2);
      e.power = d.radiance * (4 * kPi * n_lights);
    }
    e.n = e.d;
    return e;
  }
  const AreaLight& a = l.area[k - l.delta.size()];
  sample_area_point(a, u1, u2, e.p, e.n);
  float sides = 1;
  if (a.two_sided) {
    sides = 2;
    if (u3 < 0.5f) e.n = -e.n, u3 *= 2;
    else u3 = (u3 - 0.5f) * 2;
  }
  e.d = sample_cosine_hemisphere(e.n, u3, u4);
  e.power = a.radiance * (kPi * a.area * sides * n_lights);
  return e;
}

}  // namespace candela::trace
