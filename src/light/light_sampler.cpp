// Light selection by power, area-light point sampling and photon emission (see light_sampler.h).
#include "light/light_sampler.h"

#include <algorithm>
#include <cmath>

#include "color/color_space.h"
#include "light/bsdf.h"
#include "trace/accel/intersect_shapes.h"

namespace candela::light {
namespace {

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
  if (a.disk) {
    // An affine image of a uniform disk point is uniform on the ellipse: density 1 / area.
    const Vec2 d = sample_concentric_disk(u1, u2);
    q = a.center + a.axis_u * d.x + a.axis_v * d.y;
    n = a.normal;
    return;
  }
  const float target = u1 * a.area;
  const size_t i =
      std::min(size_t(std::lower_bound(a.cdf.begin(), a.cdf.end(), target) - a.cdf.begin()),
               a.cdf.size() - 1);
  const float lo = i == 0 ? 0 : a.cdf[i - 1];
  const float span = a.cdf[i] - lo;
  float r = span > 0 ? std::clamp((target - lo) / span, 0.0f, 1.0f) : 0.5f;  // reused coordinate
  const float s = std::sqrt(r);
  const float b1 = 1 - s, b2 = u2 * s;
  q = a.v0[i] + a.e1[i] * b1 + a.e2[i] * b2;
  n = normalize(cross(a.e1[i], a.e2[i]));
}

// The bounding sphere of the instances' world-space boxes (directional and environment photons
// start outside it; their power is counted over its cross-section).
void bound_scene(const trace::TraceScene& s, LightSet& l) {
  Bounds3 box;
  for (const trace::TraceInstance& ti : s.instances) {
    const Bounds3 ob =
        ti.accel != trace::kNoHit ? s.meshes[ti.accel].bounds : trace::shape_bounds(ti.shape);
    if (ob.empty()) continue;
    for (int c = 0; c < 8; ++c)
      box.extend(transform_point(
          ti.world_from_object,
          Vec3{c & 1 ? ob.hi.x : ob.lo.x, c & 2 ? ob.hi.y : ob.lo.y, c & 4 ? ob.hi.z : ob.lo.z}));
  }
  if (box.empty()) box.extend({-1, -1, -1}), box.extend({1, 1, 1});
  l.scene_center = (box.lo + box.hi) * 0.5f;
  l.scene_radius = std::max(0.5f * length(box.hi - box.lo), 1e-6f);
}

AreaLight make_area_light(const trace::TraceScene& s, uint32_t i) {
  const trace::TraceInstance& ti = s.instances[i];
  const scene::Material& m = s.scene->materials[ti.material];
  AreaLight a;
  a.instance = i;
  a.radiance = m.emissive;
  a.two_sided = m.two_sided;
  const Mat4& w = ti.world_from_object;
  if (ti.accel == trace::kNoHit && ti.shape.kind == scene::AnalyticKind::Sphere) {
    a.sphere = true;
    a.center = transform_point(w, Vec3{0, 0, 0});
    a.radius = ti.shape.size.x * length(transform_vector(w, Vec3{1, 0, 0}));
    a.area = 4 * kPi * a.radius * a.radius;
  } else if (ti.accel == trace::kNoHit && ti.shape.kind == scene::AnalyticKind::Disk) {
    a.disk = true;
    const float r = ti.shape.size.x;
    a.center = transform_point(w, Vec3{0, 0, 0});
    a.axis_u = transform_vector(w, Vec3{r, 0, 0});
    a.axis_v = transform_vector(w, Vec3{0, 0, r});
    // The hit normal's rule (trace_scene.cpp), so both strategies see the same front side.
    a.normal = normalize(transform_vector(ti.normal_from_object, Vec3{0, 1, 0}));
    a.area = kPi * length(cross(a.axis_u, a.axis_v));
  } else if (ti.accel == trace::kNoHit && ti.shape.kind == scene::AnalyticKind::Plane) {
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
  return a;
}

}  // namespace

LightSet build_light_set(const trace::TraceScene& s, LightPick pick) {
  LightSet l;
  l.delta = s.lights;
  bound_scene(s, l);
  l.area_of_instance.assign(s.instances.size(), trace::kNoHit);
  for (uint32_t i = 0; i < s.instances.size(); ++i) {
    const scene::Material& m = s.scene->materials[s.instances[i].material];
    if (!(max_component(m.emissive) > 0)) continue;
    AreaLight a = make_area_light(s, i);
    if (!(a.area > 0)) continue;
    l.area_of_instance[i] = static_cast<uint32_t>(l.area.size());
    l.area.push_back(std::move(a));
  }
  if (s.scene->environment_map) {
    l.environment = make_environment(*s.scene->environment_map);
  } else if (s.scene->environment && max_component(*s.scene->environment) > 0) {
    l.environment = make_environment(*s.scene->environment);
  }
  std::vector<float> weight(l.count(), 1.0f);
  if (pick == LightPick::Power)
    for (size_t k = 0; k < weight.size(); ++k) weight[k] = light_power(l, k);
  l.pick = make_distribution1d(weight);
  return l;
}

float light_power(const LightSet& l, size_t k) {
  const float disk = kPi * l.scene_radius * l.scene_radius;
  if (k < l.delta.size()) {
    const shading::ShadingLight& d = l.delta[k];
    const float lum = color::luminance(d.radiance);
    switch (d.kind) {
      case shading::ShadingLight::Kind::Directional:
        return disk * lum;
      case shading::ShadingLight::Kind::Spot:
        // The smooth falloff from inner to outer integrates to half the band (in cos).
        return 2 * kPi * (1 - 0.5f * (d.cos_inner + d.cos_outer)) * lum;
      default:
        return 4 * kPi * lum;
    }
  }
  k -= l.delta.size();
  if (k < l.area.size()) {
    const AreaLight& a = l.area[k];
    return kPi * a.area * (a.two_sided ? 2.0f : 1.0f) * color::luminance(a.radiance);
  }
  return l.environment ? disk * color::luminance(l.environment->mean) : 0.0f;
}

Color area_emission(const AreaLight& a, Vec3 n, Vec3 w) {
  return (a.two_sided || dot(n, w) > 0) ? a.radiance : Color{};
}

bool sample_light(const LightSet& l, Vec3 p, float u0, float u1, float u2, LightSample& out) {
  if (l.count() == 0) return false;
  float pick = 0;
  const size_t k = sample_discrete(l.pick, u0, pick);
  if (!(pick > 0)) return false;
  if (k < l.delta.size()) {
    const shading::ShadingLight& d = l.delta[k];
    out.delta = true;
    out.pdf = pick;
    if (d.kind == shading::ShadingLight::Kind::Directional) {
      out.wi = d.to_light;
      out.dist = trace::kInfinity;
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
  if (k == l.environment_light()) {
    EnvironmentSample es;
    if (!sample_environment(*l.environment, u1, u2, es) || !(max_component(es.radiance) > 0))
      return false;
    out.delta = false;
    out.wi = es.wi;
    out.dist = trace::kInfinity;
    out.li = es.radiance;
    out.pdf = pick * es.pdf;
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

float light_pdf(const LightSet& l, uint32_t index, Vec3 p, Vec3 q, Vec3 n) {
  const AreaLight& a = l.area[index];
  const Vec3 to = q - p;
  const float d2 = dot(to, to);
  const float cos_l = std::fabs(dot(n, to)) / std::sqrt(d2);
  if (!(cos_l > 0) || !(a.area > 0)) return 0;
  return pick_probability(l, l.delta.size() + index) * d2 / (cos_l * a.area);
}

float environment_light_pdf(const LightSet& l, Vec3 w) {
  if (!l.environment) return 0;
  return pick_probability(l, l.environment_light()) * environment_pdf(*l.environment, w);
}

EmittedPhoton emit_photon(const LightSet& l, float u0, float u1, float u2, float u3, float u4) {
  EmittedPhoton e;
  if (l.count() == 0) return e;
  float pick = 0;
  const size_t k = sample_discrete(l.pick, u0, pick);
  if (!(pick > 0)) return e;
  const float inv_pick = 1 / pick;
  const float R = l.scene_radius;
  // A point of the disk of radius R through the scene's centre, perpendicular to unit d, moved
  // upstream by R so it lies outside the scene.
  const auto upstream_disk = [&](Vec3 d, float v1, float v2) {
    Vec3 t, b;
    orthonormal_basis(d, t, b);
    const Vec2 q = sample_concentric_disk(v1, v2);
    return l.scene_center - d * R + (t * q.x + b * q.y) * R;
  };
  if (k < l.delta.size()) {
    const shading::ShadingLight& d = l.delta[k];
    if (d.kind == shading::ShadingLight::Kind::Directional) {
      e.d = -d.to_light;
      e.p = upstream_disk(e.d, u1, u2);
      e.n = e.d;
      e.power = d.radiance * (kPi * R * R * inv_pick);
      return e;
    }
    e.p = d.position;
    if (d.kind == shading::ShadingLight::Kind::Spot) {
      const float cos_a = 1 - u1 * (1 - d.cos_outer),
                  sin_a = std::sqrt(std::max(0.0f, 1 - cos_a * cos_a));
      Vec3 t, b;
      orthonormal_basis(d.spot_axis, t, b);
      e.d = normalize(t * (sin_a * std::cos(2 * kPi * u2)) + b * (sin_a * std::sin(2 * kPi * u2)) +
                      d.spot_axis * cos_a);
      float scale = 1;
      if (cos_a < d.cos_inner) {
        const float s = (cos_a - d.cos_outer) / (d.cos_inner - d.cos_outer);
        scale = s * s * (3 - 2 * s);
      }
      e.power = d.radiance * (scale * 2 * kPi * (1 - d.cos_outer) * inv_pick);
    } else {
      e.d = sample_sphere(u1, u2);
      e.power = d.radiance * (4 * kPi * inv_pick);
    }
    e.n = e.d;
    return e;
  }
  if (k == l.environment_light()) {
    // Flux through the disk from direction wi: L(wi) pi R^2 / p(wi) (pbrt-v3 section 16.2.2).
    EnvironmentSample es;
    if (!sample_environment(*l.environment, u1, u2, es)) return e;
    e.d = -es.wi;
    e.p = upstream_disk(e.d, u3, u4);
    e.n = e.d;
    e.power = es.radiance * (kPi * R * R / es.pdf * inv_pick);
    return e;
  }
  const AreaLight& a = l.area[k - l.delta.size()];
  sample_area_point(a, u1, u2, e.p, e.n);
  float sides = 1;
  if (a.two_sided) {
    sides = 2;
    if (u3 < 0.5f)
      e.n = -e.n, u3 *= 2;
    else
      u3 = (u3 - 0.5f) * 2;
  }
  e.d = sample_cosine_hemisphere(e.n, u3, u4);
  e.power = a.radiance * (kPi * a.area * sides * inv_pick);
  return e;
}

}  // namespace candela::light
