// Scene preparation, the two-level queries and hit reconstruction (see trace_scene.h).
// Error bounds follow pbrt-v3 section 3.9: a barycentric point has absolute error
// gamma(7) * sum |b_i p_i|; a transformed point adds (gamma(3) + 1) |M| e + gamma(3) |M| |p|.
#include "trace/trace_scene.h"

#include <cmath>
#include <string>

#include "core/timer.h"
#include "trace/accel/bvh_build.h"
#include "trace/accel/intersect_shapes.h"
#include "trace/ray_offset.h"
#include "trace/surface_shading.h"

namespace candela::trace {
namespace {

bool finite_matrix(const Mat4& m) {
  for (const auto& row : m.m)
    for (float v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

Bounds3 transform_bounds(const Mat4& m, const Bounds3& b) {
  Bounds3 out;
  if (b.empty()) return out;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z};
    out.extend(transform_point(m, p));
  }
  // Widen by the rounding of the transform so no hit on the surface falls outside.
  const Vec3 pad = (abs(out.lo) + abs(out.hi)) * gamma(8);
  out.lo -= pad;
  out.hi += pad;
  return out;
}

Vec3 transform_point_error(const Mat4& m, Vec3 p, Vec3 e) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const float* r = m.m[i];
    out[i] =
        (gamma(3) + 1) * (std::fabs(r[0]) * e.x + std::fabs(r[1]) * e.y + std::fabs(r[2]) * e.z) +
        gamma(3) * (std::fabs(r[0] * p.x) + std::fabs(r[1] * p.y) + std::fabs(r[2] * p.z) +
                    std::fabs(r[3]));
  }
  return out;
}

}  // namespace

Result<TraceScene> build_trace_scene(const scene::Scene& sc, AccelKind accel, bool tessellate,
                                     parallel::Executor& executor) {
  TraceScene s;
  s.scene = &sc;
  for (const scene::Material& m : sc.materials) {
    s.phong.push_back(shading::phong_model(m));
    const float ior = s.phong.back().ior;
    if (!(ior > 0) || !std::isfinite(ior))
      return Error{"", 0,
                   "material \"" + m.name +
                       "\": the index of refraction must be greater than 0 (got " +
                       std::to_string(ior) + ")"};
  }
  s.accel = accel;
  s.lights = shading::prepare_lights(sc.lights, Mat4::identity());
  const scene::FlattenResult flat = scene::flatten(sc);
  s.stats.edges_cut = flat.edges_cut;
  std::vector<uint32_t> accel_of(sc.meshes.size(), kNoHit);
  Stopwatch sw;
  for (const scene::Instance& inst : flat.instances) {
    if (inst.mesh >= sc.meshes.size()) {
      ++s.stats.instances_dropped;
      continue;
    }
    const auto inv = inverse(inst.world_from_object);
    if (!inv || !finite_matrix(inst.world_from_object)) {
      ++s.stats.instances_dropped;
      continue;
    }
    TraceInstance ti;
    ti.world_from_object = inst.world_from_object;
    ti.object_from_world = *inv;
    ti.normal_from_object = normal_matrix(inst.world_from_object);
    ti.mesh = inst.mesh;
    ti.material = inst.material < sc.materials.size() ? inst.material : 0;
    {
      const scene::Material& mat = sc.materials[ti.material];
      const auto has = [&](const scene::TextureRef& r) {
        return r.valid() && r.texture < sc.textures.size();
      };
      const scene::MetalRoughnessModel* mr = mat.metal_roughness();
      ti.textured = has(mat.color_texture) || has(mat.normal_texture) ||
                    has(mat.emissive_texture) ||
                    (mr && (has(mr->metallic_roughness_texture) || has(mr->occlusion_texture)));
      ti.alpha_tested = mat.alpha_mode != scene::AlphaMode::Opaque &&
                        (has(mat.color_texture) || !(mat.opacity >= mat.alpha_cutoff));
    }
    const scene::Mesh& mesh = sc.meshes[inst.mesh];
    if (!tessellate && mesh.analytic.kind != scene::AnalyticKind::None) {
      ti.shape = mesh.analytic;
      ++s.stats.instances_analytic;
    } else {
      if (accel_of[inst.mesh] == kNoHit) {
        accel_of[inst.mesh] = static_cast<uint32_t>(s.meshes.size());
        s.meshes.push_back(build_mesh_accel(mesh, accel, executor));
        const MeshAccel& m = s.meshes.back();
        s.stats.triangles += m.size();
        s.stats.triangles_invalid += m.dropped_invalid;
        s.stats.triangles_degenerate += m.dropped_degenerate;
        s.stats.nodes += m.build.nodes;
        s.stats.leaves += m.build.leaves;
        if (m.size() == s.stats.triangles || m.size() > s.stats.triangles / 2)
          s.stats.sah_cost = std::max(s.stats.sah_cost, m.build.sah_cost);
      }
      ti.accel = accel_of[inst.mesh];
      if (s.meshes[ti.accel].size() == 0) continue;  // nothing left to hit
    }
    s.instances.push_back(ti);
  }
  s.stats.meshes_built = s.meshes.size();
  s.stats.instances = s.instances.size();
  s.stats.ms_meshes = sw.milliseconds();
  Stopwatch top;
  std::vector<Bounds3> boxes;
  boxes.reserve(s.instances.size());
  for (const TraceInstance& ti : s.instances)
    boxes.push_back(transform_bounds(ti.world_from_object, ti.accel == kNoHit
                                                               ? shape_bounds(ti.shape)
                                                               : s.meshes[ti.accel].bounds));
  if (accel != AccelKind::None) {
    BvhBuildStats st;
    s.top = build_bvh(boxes, executor, &st);
    s.stats.nodes += st.nodes;
    s.stats.leaves += st.leaves;
  }
  s.stats.ms_top = top.milliseconds();
  return s;
}

namespace {

// Tests instance i, lowering hit. Ties in t: the smaller instance wins, then the smaller triangle.
[[gnu::always_inline]] inline void intersect_instance(const TraceScene& s, uint32_t i,
                                                      const Ray& ray, SceneHit& hit) {
  const TraceInstance& ti = s.instances[i];
  const Vec3 o = transform_point(ti.object_from_world, ray.o);
  const Vec3 d = transform_vector(ti.object_from_world, ray.d);
  if (ti.accel == kNoHit) {
    if (const auto t = intersect_shape(ti.shape, o, d, hit.t)) {
      hit.t = *t;
      hit.instance = i;
      hit.triangle = kNoHit;
    }
    return;
  }
  MeshHit mh;
  mh.tri.t = hit.t;
  // The tie-break index: a triangle at exactly hit.t wins only against a later instance.
  mh.triangle = hit.instance != kNoHit && i < hit.instance ? kNoHit : 0;
  if (intersect_mesh(s.meshes[ti.accel], make_mesh_ray(o, d), mh)) {
    hit.t = mh.tri.t;
    hit.instance = i;
    hit.triangle = mh.triangle;
    hit.b0 = mh.tri.b0, hit.b1 = mh.tri.b1, hit.b2 = mh.tri.b2;
  }
}

// An alpha-tested instance: nearest hits one after another, each cut-out skipped by a
// continuation ray from it. Past kMaxAlphaLayers cut-outs the instance counts as blocking.
// Kept out of line so that the opaque any-hit walk it branches off stays as tight as before.
[[gnu::noinline]] bool occluded_alpha_tested(const TraceScene& s, uint32_t i, Ray ray) {
  const scene::Material& m = s.scene->materials[s.instances[i].material];
  for (int layer = 0; layer <= kMaxAlphaLayers; ++layer) {
    SceneHit hit;
    hit.t = ray.t_max;
    intersect_instance(s, i, ray, hit);
    if (hit.instance == kNoHit) return false;
    const SurfacePoint sp = surface_point(s, ray, hit);
    if (surface_alpha(s, sp) >= m.alpha_cutoff) return true;
    ray.o = offset_ray_origin(sp.p, sp.p_error, sp.ng, ray.d);
    ray.t_max -= hit.t;
  }
  return true;
}

[[gnu::always_inline]] inline bool occluded_instance(const TraceScene& s, uint32_t i,
                                                     const Ray& ray) {
  const TraceInstance& ti = s.instances[i];
  if (ti.alpha_tested) return occluded_alpha_tested(s, i, ray);
  const Vec3 o = transform_point(ti.object_from_world, ray.o);
  const Vec3 d = transform_vector(ti.object_from_world, ray.d);
  if (ti.accel == kNoHit) return intersect_shape(ti.shape, o, d, ray.t_max).has_value();
  return occluded_mesh(s.meshes[ti.accel], make_mesh_ray(o, d), ray.t_max);
}

}  // namespace

bool intersect(const TraceScene& s, const Ray& ray, SceneHit& hit) {
  hit = SceneHit{};
  hit.t = ray.t_max;
  if (s.accel == AccelKind::None || s.instances.size() == 1) {
    for (uint32_t i = 0; i < s.instances.size(); ++i) intersect_instance(s, i, ray, hit);
  } else {
    const BoxRay br = make_box_ray(ray.o, ray.d);
    traverse(s.top, br, hit.t, [&](uint32_t first, uint32_t count) {
      for (uint32_t k = first; k < first + count; ++k)
        intersect_instance(s, s.top.order[k], ray, hit);
      return false;
    });
  }
  return hit.instance != kNoHit;
}

bool occluded(const TraceScene& s, const Ray& ray) {
  if (s.accel == AccelKind::None || s.instances.size() == 1) {
    for (uint32_t i = 0; i < s.instances.size(); ++i)
      if (occluded_instance(s, i, ray)) return true;
    return false;
  }
  bool hit = false;
  const BoxRay br = make_box_ray(ray.o, ray.d);
  traverse(s.top, br, ray.t_max, [&](uint32_t first, uint32_t count) {
    for (uint32_t k = first; k < first + count; ++k)
      if (occluded_instance(s, s.top.order[k], ray)) return hit = true;
    return false;
  });
  return hit;
}

SurfacePoint surface_point(const TraceScene& s, const Ray& ray, const SceneHit& hit) {
  const TraceInstance& ti = s.instances[hit.instance];
  SurfacePoint sp;
  sp.material = ti.material;
  sp.textured = ti.textured;
  Vec3 p_obj, err_obj, ng_obj, ns_obj;
  if (hit.triangle == kNoHit) {
    const Vec3 o = transform_point(ti.object_from_world, ray.o);
    const Vec3 d = transform_vector(ti.object_from_world, ray.d);
    const ShapeSurface ss = shape_surface(ti.shape, o, d, hit.t);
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
  sp.p = transform_point(ti.world_from_object, p_obj);
  // A ray leaving from near sp.p is intersected in object space: its origin's rounding on the
  // way back (object_from_world) counts as error of this point too.
  err_obj += transform_point_error(ti.object_from_world, sp.p, Vec3{});
  sp.p_error = transform_point_error(ti.world_from_object, p_obj, err_obj);
  sp.ng = normalize(transform_vector(ti.normal_from_object, ng_obj));
  sp.ns = normalize(transform_vector(ti.normal_from_object, ns_obj));
  if (!(dot(sp.ns, sp.ns) > 0.5f)) sp.ns = sp.ng;
  if (dot(sp.ns, sp.ng) < 0) sp.ns = -sp.ns;  // winding decides the orientation
  return sp;
}

}  // namespace candela::trace
