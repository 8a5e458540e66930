// Hit reconstruction (see trace_scene.h): a SceneHit in, the world-space SurfacePoint out
// (position, its error bound, geometric and shading normals, uv and its derivatives, vertex
// colour). Error bounds follow pbrt-v3 section 3.9: a barycentric point has absolute error
// gamma(7) * sum |b_i p_i|; a transformed point adds (gamma(3) + 1) |M| e + gamma(3) |M| |p|.
#include <cmath>

#include "trace/accel/intersect_shapes.h"
#include "trace/affine_columns.h"
#include "trace/ray_offset.h"
#include "trace/trace_scene.h"

namespace candela::trace {

SurfacePoint surface_point(const TraceScene& s, const Ray& /*ray: its shape hits keep it*/,
                           const SceneHit& hit) {
  const TraceInstance& ti = s.instances[hit.instance];
  SurfacePoint sp;
  sp.material = ti.material;
  sp.textured = ti.textured;
  Vec3 p_obj, err_obj, ng_obj, ns_obj;
  if (hit.triangle == kNoHit) {
    const ShapeSurface ss =
        shape_surface(ti.shape, hit.o_object, hit.d_object, hit.t_object, ti.textured);
    p_obj = ss.p, err_obj = ss.p_error, ng_obj = ss.n, ns_obj = ss.n;
    sp.uv = ss.uv;
    if (ti.textured) {
      sp.dpdu = transform_vector(ti.world_from_object, ss.dpdu);
      sp.dpdv = transform_vector(ti.world_from_object, ss.dpdv);
    }
  } else {
    const scene::Mesh& m = s.scene->meshes[ti.mesh];
    const uint32_t* idx = &m.indices[3 * size_t(hit.triangle)];
    const Vec3 p0 = m.positions[idx[0]], p1 = m.positions[idx[1]], p2 = m.positions[idx[2]];
    p_obj = p0 * hit.b0 + p1 * hit.b1 + p2 * hit.b2;
    err_obj = (abs(p0 * hit.b0) + abs(p1 * hit.b1) + abs(p2 * hit.b2)) * gamma(7);
    // The watertight test accepts any computed t > 0, and its t rounds by about gamma(32) of
    // the vertices' distance from the origin: a ray leaving the triangle must start further
    // off it than that, on every axis (the edge may lie on a coordinate plane).
    const Vec3 reach = max(abs(p0 - p_obj), max(abs(p1 - p_obj), abs(p2 - p_obj)));
    const float test_error = gamma(32) * max_component(reach);
    err_obj = max(err_obj, Vec3{test_error, test_error, test_error});
    ng_obj = cross(p1 - p0, p2 - p0);
    ns_obj = ng_obj;
    if (m.normals.size() == m.positions.size()) {
      const Vec3 n =
          m.normals[idx[0]] * hit.b0 + m.normals[idx[1]] * hit.b1 + m.normals[idx[2]] * hit.b2;
      if (dot(n, n) > 0 && is_finite(n)) ns_obj = n;  // zero-length normals: the face normal
    }
    if (m.colors.size() == m.positions.size())
      sp.vertex_color =
          m.colors[idx[0]] * hit.b0 + m.colors[idx[1]] * hit.b1 + m.colors[idx[2]] * hit.b2;
    if (m.uvs.size() == m.positions.size()) {
      const Vec2 uv0 = m.uvs[idx[0]], uv1 = m.uvs[idx[1]], uv2 = m.uvs[idx[2]];
      sp.uv = uv0 * hit.b0 + uv1 * hit.b1 + uv2 * hit.b2;
      if (ti.textured) {  // the per-triangle dP/du, dP/dv from the position and uv edges
        const Vec3 e1 = p1 - p0, e2 = p2 - p0;
        const Vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
        const float det = d1.x * d2.y - d1.y * d2.x;
        if (det != 0 && std::isfinite(1 / det)) {
          const float inv = 1 / det;
          sp.dpdu = transform_vector(ti.world_from_object, (e1 * d2.y - e2 * d1.y) * inv);
          sp.dpdv = transform_vector(ti.world_from_object, (e2 * d1.x - e1 * d2.x) * inv);
        }
      }
    }
  }
  sp.p_object = p_obj;
  if (ti.world_affine) {
    sp.p = affine_point(ti.world_cols, p_obj);
    sp.ng = normalize(affine_vector(ti.normal_cols, ng_obj));
    // Shapes and flat triangles: one normal, transformed once.
    sp.ns = ns_obj == ng_obj ? sp.ng : normalize(affine_vector(ti.normal_cols, ns_obj));
  } else {
    sp.p = transform_point(ti.world_from_object, p_obj);
    sp.ng = normalize(transform_vector(ti.normal_from_object, ng_obj));
    sp.ns = normalize(transform_vector(ti.normal_from_object, ns_obj));
  }
  // A ray leaving from near sp.p is intersected in object space: its origin's rounding on the
  // way back (object_from_world) counts as error of this point too.
  err_obj += transform_point_error(ti.object_from_world, sp.p, Vec3{});
  sp.p_error = transform_point_error(ti.world_from_object, p_obj, err_obj);
  if (!(dot(sp.ns, sp.ns) > 0.5f)) sp.ns = sp.ng;
  if (dot(sp.ns, sp.ng) < 0) sp.ns = -sp.ns;  // winding decides the orientation
  return sp;
}

}  // namespace candela::trace
