// Light selection by power, area-light point sampling and photon emission (see light_sampler.h).
#include "light/light_sampler.h"

#include <algorithm>
#include <cmath>

#include "color/color_space.h"
#include "light/bsdf.h"
#include "shading/texture.h"
#include "trace/accel/intersect_shapes.h"

namespace candela::light {
namespace {

// Appends a triangle; false (nothing added) when it has no area.
bool add_triangle(AreaLight& a, Vec3 p0, Vec3 p1, Vec3 p2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const float area = 0.5f * length(cross(e1, e2));
  if (!(area > 0)) return false;
  a.v0.push_back(p0), a.e1.push_back(e1), a.e2.push_back(e2);
  a.area += area;
  return true;
}

float triangle_area(const AreaLight& a, size_t i) {
  return 0.5f * length(cross(a.e1[i], a.e2[i]));
}

Vec3 sample_sphere(float u1, float u2) {
  const float z = 1 - 2 * u1, r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Barycentric (b1, b2) of a uniform point of a triangle from (r, u2): r = 0 gives the first
// corner (Turk 1990; pbrt-v3 section 13.6.5 with the square root on r).
Vec2 uniform_triangle(float r, float u2) {
  const float s = std::sqrt(r);
  return {1 - s, u2 * s};
}

// Where a point sample_area_point chose lies, for the radiance there.
struct AreaPoint {
  Vec3 q, n;
  size_t triangle = 0;  // index into a.v0 (triangles only)
  float b1 = 0, b2 = 0;
};

// A point of area light a: uniform in area over shapes, by the power CDF over mesh triangles.
AreaPoint sample_area_point(const AreaLight& a, float u1, float u2) {
  AreaPoint p;
  if (a.sphere) {
    p.n = sample_sphere(u1, u2);
    p.q = a.center + p.n * a.radius;
    return p;
  }
  if (a.disk) {
    // An affine image of a uniform disk point is uniform on the ellipse: density 1 / area.
    const Vec2 d = sample_concentric_disk(u1, u2);
    p.q = a.center + a.axis_u * d.x + a.axis_v * d.y;
    p.n = a.normal;
    return p;
  }
  const float total = a.cdf.back();
  const float target = u1 * total;
  const size_t i =
      std::min(size_t(std::lower_bound(a.cdf.begin(), a.cdf.end(), target) - a.cdf.begin()),
               a.cdf.size() - 1);
  const float lo = i == 0 ? 0 : a.cdf[i - 1];
  const float span = a.cdf[i] - lo;
  const float r = span > 0 ? std::clamp((target - lo) / span, 0.0f, 1.0f) : 0.5f;  // reused
  const Vec2 b = uniform_triangle(r, u2);
  p.triangle = i;
  p.b1 = b.x, p.b2 = b.y;
  p.q = a.v0[i] + a.e1[i] * b.x + a.e2[i] * b.y;
  p.n = normalize(cross(a.e1[i], a.e2[i]));
  return p;
}

// The emissive texture's value at uv (level 0: what a ray after a diffuse bounce sees).
Color emissive_texel(const AreaLight& a, Vec2 uv) {
  const scene::Texel t = shading::sample(
      *a.texture, a.texture_ref, shading::apply_uv_transform(a.texture_ref.transform, uv), 0.0f);
  return {t.r, t.g, t.b};
}

// uv of mesh triangle t at barycentrics (b1, b2) of its second and third corners.
Vec2 mesh_uv(const scene::Mesh& m, size_t t, float b1, float b2) {
  if (m.uvs.size() != m.positions.size()) return {};
  const uint32_t* idx = &m.indices[3 * t];
  return m.uvs[idx[0]] * (1 - b1 - b2) + m.uvs[idx[1]] * b1 + m.uvs[idx[2]] * b2;
}

// uv of the analytic shape's world point q with outward normal n (shape_surface's mapping, from
// a ray that meets q along -n at t = 1).
Vec2 shape_uv(const AreaLight& a, Vec3 q, Vec3 n) {
  const Vec3 o = transform_point(a.object_from_world, q + n);
  const Vec3 d = transform_vector(a.object_from_world, -n);
  return trace::shape_surface(a.shape, o, d, 1).uv;
}

// The radiance the light emits at a sampled point (both sides alike; area_emission picks).
Color radiance_at(const AreaLight& a, const AreaPoint& p) {
  if (!a.texture) return a.radiance;
  const Vec2 uv =
      a.mesh ? mesh_uv(*a.mesh, a.mesh_triangle[p.triangle], p.b1, p.b2) : shape_uv(a, p.q, p.n);
  return a.radiance * emissive_texel(a, uv);
}

// The mean luminance of a textured mesh triangle's emission: kTrianglePowerSamples lookups on
// a stratified grid over the triangle, each at the mip level whose texels are as large as its
// share of the triangle's uv footprint (so together they cover it).
float triangle_mean_luminance(const AreaLight& a, size_t t) {
  const scene::Mesh& m = *a.mesh;
  const uint32_t* idx = &m.indices[3 * size_t(a.mesh_triangle[t])];
  const auto uv_of = [&](uint32_t k) {
    return m.uvs.size() == m.positions.size()
               ? shading::apply_uv_transform(a.texture_ref.transform, m.uvs[k])
               : shading::apply_uv_transform(a.texture_ref.transform, Vec2{});
  };
  const Vec2 t0 = uv_of(idx[0]), t1 = uv_of(idx[1]), t2 = uv_of(idx[2]);
  const scene::MipLevel& l0 = a.texture->levels.front();
  const float uv_area =
      0.5f * std::fabs((t1.x - t0.x) * (t2.y - t0.y) - (t2.x - t0.x) * (t1.y - t0.y));
  const float texels = uv_area * static_cast<float>(l0.width) * static_cast<float>(l0.height);
  const float lod =
      texels > kTrianglePowerSamples ? 0.5f * std::log2(texels / kTrianglePowerSamples) : 0.0f;
  constexpr int kSide = 4;
  static_assert(kSide * kSide == kTrianglePowerSamples);
  float sum = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const Vec2 b = uniform_triangle((static_cast<float>(j) + 0.5f) / kSide,
                                      (static_cast<float>(i) + 0.5f) / kSide);
      const Vec2 uv = t0 * (1 - b.x - b.y) + t1 * b.x + t2 * b.y;
      const scene::Texel e = shading::sample(*a.texture, a.texture_ref, uv, lod);
      sum += color::luminance(a.radiance * Color{e.r, e.g, e.b});
    }
  const float mean = sum / kTrianglePowerSamples;
  return std::isfinite(mean) ? std::max(mean, 0.0f) : 0.0f;
}

// The mean luminance of a textured shape's emission, from stratified uniform points.
float shape_mean_luminance(const AreaLight& a) {
  constexpr int kSide = 16;
  static_assert(kSide * kSide == kShapePowerSamples);
  float sum = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      sum += color::luminance(
          radiance_at(a, sample_area_point(a, (static_cast<float>(j) + 0.5f) / kSide,
                                           (static_cast<float>(i) + 0.5f) / kSide)));
  const float mean = sum / kShapePowerSamples;
  return std::isfinite(mean) ? std::max(mean, 0.0f) : 0.0f;
}

// The triangle CDF, densities and power of a light whose triangles are in place.
void finish_area_light(AreaLight& a, size_t mesh_triangles) {
  const float sides = a.two_sided ? 2.0f : 1.0f;
  if (a.sphere || a.disk || !a.mesh) {  // shapes: uniform in area
    a.cdf.clear();
    float sum = 0;
    for (size_t i = 0; i < a.v0.size(); ++i) a.cdf.push_back(sum += triangle_area(a, i));
    const float mean = a.texture ? shape_mean_luminance(a) : color::luminance(a.radiance);
    a.power = kPi * a.area * sides * mean;
    return;
  }
  std::vector<float> weight(a.v0.size());
  float brightest = 0;
  for (size_t i = 0; i < a.v0.size(); ++i) {
    weight[i] = a.texture ? triangle_mean_luminance(a, i) : color::luminance(a.radiance);
    brightest = std::max(brightest, weight[i]);
  }
  float total = 0;
  a.cdf.clear();
  for (size_t i = 0; i < a.v0.size(); ++i) {
    weight[i] = triangle_area(a, i) * std::max(weight[i], kTrianglePowerFloor * brightest);
    a.cdf.push_back(total += weight[i]);
  }
  a.power = kPi * total * sides;
  a.area_density.assign(mesh_triangles, 0.0f);
  if (!(total > 0)) {  // black: sampled by area, so the densities stay defined
    a.cdf.clear();
    total = 0;
    for (size_t i = 0; i < a.v0.size(); ++i) a.cdf.push_back(total += triangle_area(a, i));
    for (size_t i = 0; i < a.v0.size(); ++i) a.area_density[a.mesh_triangle[i]] = 1 / a.area;
    return;
  }
  for (size_t i = 0; i < a.v0.size(); ++i)
    a.area_density[a.mesh_triangle[i]] = weight[i] / (total * triangle_area(a, i));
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
  if (m.emissive_texture.valid() && m.emissive_texture.texture < s.scene->textures.size()) {
    const scene::Texture& tex = s.scene->textures[m.emissive_texture.texture];
    if (!tex.levels.empty() && scene::level_ok(tex.levels[0])) {
      a.texture = &tex;
      a.texture_ref = m.emissive_texture;
    }
  }
  a.shape = ti.shape;
  a.object_from_world = ti.object_from_world;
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
    // A built-in box is sampled through its triangles but hit as a shape (no triangle index):
    // shapes keep the uniform density and their own uv.
    const scene::Mesh& mesh = s.scene->meshes[ti.mesh];
    if (ti.accel != trace::kNoHit) a.mesh = &mesh;
    const size_t n = mesh.positions.size();
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      if (i0 >= n || i1 >= n || i2 >= n) continue;  // the accel drops these too
      if (add_triangle(a, transform_point(w, mesh.positions[i0]),
                       transform_point(w, mesh.positions[i1]),
                       transform_point(w, mesh.positions[i2])))
        a.mesh_triangle.push_back(static_cast<uint32_t>(t / 3));
    }
  }
  finish_area_light(a, a.mesh ? a.mesh->triangle_count() : 0);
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
    if (!(a.area > 0) || !std::isfinite(a.area)) continue;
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
  if (k < l.area.size()) return l.area[k].power;
  return l.environment ? disk * color::luminance(l.environment->mean) : 0.0f;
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
  const AreaPoint ap = sample_area_point(a, u1, u2);
  out.point = ap.q, out.normal = ap.n;
  const Vec3 to = out.point - p;
  const float d2 = dot(to, to);
  if (!(d2 > 0)) return false;
  out.dist = std::sqrt(d2);
  out.wi = to / out.dist;
  const float cos_l = std::fabs(dot(out.normal, out.wi));
  if (!(cos_l > 0) || !(a.two_sided || dot(out.normal, out.wi) < 0)) return false;
  out.li = radiance_at(a, ap);
  if (!(max_component(out.li) > 0)) return false;
  out.delta = false;
  const float density =
      a.area_density.empty() ? 1 / a.area : a.area_density[a.mesh_triangle[ap.triangle]];
  out.pdf = pick * density * d2 / cos_l;
  return out.pdf > 0;
}

float light_pdf(const LightSet& l, uint32_t index, uint32_t triangle, Vec3 p, Vec3 q, Vec3 n) {
  const AreaLight& a = l.area[index];
  const Vec3 to = q - p;
  const float d2 = dot(to, to);
  const float cos_l = std::fabs(dot(n, to)) / std::sqrt(d2);
  if (!(cos_l > 0) || !(a.area > 0)) return 0;
  float density = 1 / a.area;
  if (!a.area_density.empty())
    density = triangle < a.area_density.size() ? a.area_density[triangle] : 0.0f;
  return pick_probability(l, l.delta.size() + index) * density * d2 / cos_l;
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
  const AreaPoint ap = sample_area_point(a, u1, u2);
  e.p = ap.q, e.n = ap.n;
  const float density =
      a.area_density.empty() ? 1 / a.area : a.area_density[a.mesh_triangle[ap.triangle]];
  if (!(density > 0)) return e;
  float sides = 1;
  if (a.two_sided) {
    sides = 2;
    if (u3 < 0.5f)
      e.n = -e.n, u3 *= 2;
    else
      u3 = (u3 - 0.5f) * 2;
  }
  e.d = sample_cosine_hemisphere(e.n, u3, u4);
  // Flux L cos / (p(point) p(direction)) with p(direction) = cos / pi (pbrt-v3 section 16.1).
  e.power = radiance_at(a, ap) * (kPi * sides / density * inv_pick);
  return e;
}

}  // namespace candela::light
