// Analytic shapes (see intersect_shapes.h). The sphere's quadratic uses the form of pbrt-v4
// section 6.8.1 (the discriminant from the ray's closest point to the centre, and the
// numerically stable pair of roots q / a, c / q), which keeps tangent and distant rays accurate.
#include "trace/accel/intersect_shapes.h"

#include <algorithm>
#include <cmath>

namespace candela::trace {

std::optional<float> intersect_sphere(Vec3 o, Vec3 d, float radius, float t_max) {
  const float a = dot(d, d);
  if (!(a > 0)) return std::nullopt;
  const float b = dot(o, d);  // half of the usual b
  const float c = dot(o, o) - radius * radius;
  const Vec3 f = o - d * (b / a);  // the ray's point closest to the centre
  const float lf = length(f);
  const float disc = a * (radius + lf) * (radius - lf);
  if (disc < 0) return std::nullopt;
  const float root = std::sqrt(disc);
  const float q = -(b + std::copysign(root, b));
  float t0 = q / a, t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 0 && t0 < t_max) return t0;
  if (t1 > 0 && t1 < t_max) return t1;
  return std::nullopt;
}

std::optional<float> intersect_plane(Vec3 o, Vec3 d, float size_x, float size_z, float t_max) {
  if (d.y == 0) return std::nullopt;
  const float t = -o.y / d.y;
  if (!(t > 0 && t < t_max)) return std::nullopt;
  const float x = o.x + t * d.x, z = o.z + t * d.z;
  if (std::fabs(x) > 0.5f * size_x || std::fabs(z) > 0.5f * size_z) return std::nullopt;
  return t;
}

std::optional<float> intersect_disk(Vec3 o, Vec3 d, float radius, float t_max) {
  if (d.y == 0) return std::nullopt;
  const float t = -o.y / d.y;
  if (!(t > 0 && t < t_max)) return std::nullopt;
  const float x = o.x + t * d.x, z = o.z + t * d.z;
  if (x * x + z * z > radius * radius) return std::nullopt;
  return t;
}

std::optional<float> intersect_box(Vec3 o, Vec3 d, Vec3 half, float t_max) {
  float t0 = -kInfinity, t1 = kInfinity;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (std::fabs(o[a]) > half[a]) return std::nullopt;
      continue;
    }
    const float inv = 1.0f / d[a];
    float tn = (-half[a] - o[a]) * inv, tf = (half[a] - o[a]) * inv;
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, tn);
    t1 = std::min(t1, tf);
  }
  if (t0 > t1) return std::nullopt;
  if (t0 > 0 && t0 < t_max) return t0;
  if (t1 > 0 && t1 < t_max) return t1;  // from inside
  return std::nullopt;
}

std::optional<float> intersect_shape(const scene::AnalyticShape& s, Vec3 o, Vec3 d, float t_max) {
  switch (s.kind) {
    case scene::AnalyticKind::Sphere:
      return intersect_sphere(o, d, s.size.x, t_max);
    case scene::AnalyticKind::Plane:
      return intersect_plane(o, d, s.size.x, s.size.z, t_max);
    case scene::AnalyticKind::Box:
      return intersect_box(o, d, s.size * 0.5f, t_max);
    case scene::AnalyticKind::Disk:
      return intersect_disk(o, d, s.size.x, t_max);
    case scene::AnalyticKind::None:
      break;
  }
  return std::nullopt;
}

Bounds3 shape_bounds(const scene::AnalyticShape& s) {
  const float r = s.size.x;
  const Vec3 h = s.kind == scene::AnalyticKind::Sphere ? Vec3{r, r, r}
                 : s.kind == scene::AnalyticKind::Disk ? Vec3{r, 0, r}
                                                       : s.size * 0.5f;
  Bounds3 b;
  b.extend(-h);
  b.extend(h);
  return b;
}

ShapeSurface shape_surface(const scene::AnalyticShape& s, Vec3 o, Vec3 d, float t, bool with_uv) {
  ShapeSurface out;
  Vec3 p = o + d * t;
  switch (s.kind) {
    case scene::AnalyticKind::Sphere: {
      const float r = s.size.x;
      const float len = length(p);
      if (len > 0) p = p * (r / len);  // reproject onto the sphere
      out.p = p;
      out.p_error = abs(p) * gamma(5);
      out.n = len > 0 ? p / r : Vec3{0, 1, 0};
      if (!with_uv) break;
      out.uv = {0.5f + std::atan2(-p.z, p.x) / (2 * kPi),
                std::acos(std::clamp(p.y / r, -1.0f, 1.0f)) / kPi};
      // u = phi / 2pi with x = rho cos phi, z = -rho sin phi; v = theta / pi with y = r cos theta.
      const float rho = std::sqrt(p.x * p.x + p.z * p.z);
      if (rho > 0) {
        out.dpdu = Vec3{p.z, 0, -p.x} * (2 * kPi);
        out.dpdv = Vec3{p.x * p.y / rho, -rho, p.z * p.y / rho} * kPi;
      }
      break;
    }
    case scene::AnalyticKind::Plane:
      p.y = 0;
      out.p = p;
      out.p_error = {gamma(5) * std::fabs(p.x), 0, gamma(5) * std::fabs(p.z)};
      out.n = {0, 1, 0};
      out.uv = {p.x / s.size.x + 0.5f, 0.5f - p.z / s.size.z};
      out.dpdu = {s.size.x, 0, 0};
      out.dpdv = {0, 0, -s.size.z};
      break;
    case scene::AnalyticKind::Disk:
      p.y = 0;
      out.p = p;
      out.p_error = {gamma(5) * std::fabs(p.x), 0, gamma(5) * std::fabs(p.z)};
      out.n = {0, 1, 0};
      out.uv = {0.5f + 0.5f * p.x / s.size.x, 0.5f - 0.5f * p.z / s.size.x};  // as make_disk
      break;
    case scene::AnalyticKind::Box: {
      const Vec3 h = s.size * 0.5f;
      int axis = 0;
      float best = -1;
      for (int a = 0; a < 3; ++a) {
        const float r = std::fabs(p[a]) / h[a];
        if (r > best) best = r, axis = a;
      }
      p[axis] = std::copysign(h[axis], p[axis]);  // snap onto the face
      out.p = p;
      out.p_error = abs(p) * gamma(5);
      out.p_error[axis] = 0;
      out.n = {};
      out.n[axis] = std::copysign(1.0f, p[axis]);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      out.uv = {0.5f + p[u] / s.size[u], 0.5f + p[v] / s.size[v]};
      out.dpdu[u] = s.size[u];
      out.dpdv[v] = s.size[v];
      break;
    }
    case scene::AnalyticKind::None:
      break;
  }
  return out;
}

}  // namespace candela::trace
