// Exact intersection of the analytic shapes (scene::AnalyticShape) in their object space:
// spheres about the origin (from outside and inside; a tangent ray touches once), the
// rectangle and the disk in y = 0 and axis-aligned boxes about the origin (from outside and
// inside). Each returns the nearest t with 0 < t < t_max. shape_surface then gives the hit point,
// snapped back onto the surface, with its error bound and outward normal (pbrt-v3 section 3.9.4).
#pragma once
#include <optional>

#include "scene/scene.h"
#include "trace/ray.h"

namespace candela::trace {

std::optional<float> intersect_sphere(Vec3 o, Vec3 d, float radius, float t_max);
std::optional<float> intersect_plane(Vec3 o, Vec3 d, float size_x, float size_z, float t_max);
std::optional<float> intersect_disk(Vec3 o, Vec3 d, float radius, float t_max);
std::optional<float> intersect_box(Vec3 o, Vec3 d, Vec3 half, float t_max);
std::optional<float> intersect_shape(const scene::AnalyticShape& s, Vec3 o, Vec3 d, float t_max);
// The shape's object-space box.
Bounds3 shape_bounds(const scene::AnalyticShape& s);

struct ShapeSurface {
  Vec3 p, p_error, n;  // object space; n unit and outward
  Vec2 uv;
  Vec3 dpdu, dpdv;  // object-space derivatives of p by uv (zero at the sphere's poles)
};
// with_uv false: uv, dpdu and dpdv stay zero (untextured materials never read them, and the
// sphere's need atan2, acos and a square root).
ShapeSurface shape_surface(const scene::AnalyticShape& s, Vec3 o, Vec3 d, float t,
                           bool with_uv = true);

}  // namespace candela::trace
