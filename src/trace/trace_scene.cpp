// Scene preparation, the two-level queries and hit reconstruction (see trace_scene.h).
// Error bounds follow pbrt-v3 section 3.9: a barycentric point has absolute error
// gamma(7) * sum |b_i p_i|; a transformed point adds (gamma(3) + 1) |M| e + gamma(3) |M| |p|.
#include "trace/trace_scene.h"

#include <bit>
#include <cmath>
#include <string>

#include "core/timer.h"
#include "scene/camera.h"
#include "scene/clip_planes.h"
#include "trace/accel/bvh_build.h"
#include "trace/accel/intersect_shapes.h"
#include "trace/clip_interval.h"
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

bool affine_matrix(const Mat4& m) {
  return m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0 && m.m[3][3] == 1;
}

AffineColumns columns(const Mat4& m) {
  AffineColumns a;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) a.c[j][i] = i < 3 ? m.m[i][j] : 0;
  return a;
}

// transform_point and transform_vector (core/mat4.h) of an affine matrix, inline and with their
// operations in their order (row i: m0 x + m1 y + m2 z + m3 w), four lanes at once: for a finite
// point the fourth row gives w = 1 and no division.
[[gnu::always_inline]] inline Vec3 affine_point(const AffineColumns& m, Vec3 p) {
  alignas(16) float r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = m.c[0][i] * p.x + m.c[1][i] * p.y + m.c[2][i] * p.z + m.c[3][i] * 1.0f;
  return {r[0], r[1], r[2]};
}
[[gnu::always_inline]] inline Vec3 affine_vector(const AffineColumns& m, Vec3 v) {
  alignas(16) float r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = m.c[0][i] * v.x + m.c[1][i] * v.y + m.c[2][i] * v.z + m.c[3][i] * 0.0f;
  return {r[0], r[1], r[2]};
}

// The ray in instance ti's object space.
[[gnu::always_inline]] inline void to_object(const TraceInstance& ti, const Ray& ray, Vec3& o,
                                             Vec3& d) {
  if (ti.affine) {
    o = affine_point(ti.object_cols, ray.o);
    d = affine_vector(ti.object_cols, ray.d);
  } else {
    o = transform_point(ti.object_from_world, ray.o);
    d = transform_vector(ti.object_from_world, ray.d);
  }
}

Bounds3 instance_box(const TraceScene& s, const TraceInstance& ti) {
  return transform_bounds(ti.world_from_object,
                          ti.accel == kNoHit ? shape_bounds(ti.shape) : s.meshes[ti.accel].bounds);
}

// The top level's node boxes from the instances' boxes, children before parents (nodes are
// depth first, so every child comes after its parent).
void refit_top(TraceScene& s) {
  for (size_t i = s.top.nodes.size(); i-- > 0;) {
    WideNode& n = s.top.nodes[i];
    for (int c = 0; c < kWideBvhWidth; ++c) {
      if (!(n.used >> c & 1)) continue;
      Bounds3 b;
      const uint32_t ref = n.child[c];
      if (is_leaf_ref(ref)) {
        for (uint32_t k = leaf_first_block(ref); k < leaf_first_block(ref) + leaf_block_count(ref);
             ++k) {
          const Bounds3 ib = instance_box(s, s.instances[s.top_order[k]]);
          b.extend(ib.lo), b.extend(ib.hi);
        }
      } else {
        const WideNode& k = s.top.nodes[ref];
        for (int j = 0; j < kWideBvhWidth; ++j)
          if (k.used >> j & 1)
            b.extend({k.b[0][j], k.b[2][j], k.b[4][j]}),
                b.extend({k.b[1][j], k.b[3][j], k.b[5][j]});
      }
      for (int a = 0; a < 3; ++a) n.b[2 * a][c] = b.lo[a], n.b[2 * a + 1][c] = b.hi[a];
    }
  }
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
  if (const Status planes = scene::check_clip_planes(sc); !planes) return planes.error();
  // Eye-space planes are fixed to the scene's camera (the identity when it has none to give).
  const auto cam = scene::camera_matrices(sc.camera, 1.0f);
  const Mat4 eye_from_world = cam ? cam->view_from_world : Mat4::identity();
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
    ti.affine = affine_matrix(ti.object_from_world);
    ti.world_affine = affine_matrix(ti.world_from_object) && affine_matrix(ti.normal_from_object);
    ti.object_cols = columns(ti.object_from_world);
    ti.world_cols = columns(ti.world_from_object);
    ti.normal_cols = columns(ti.normal_from_object);
    ti.mesh = inst.mesh;
    ti.node = inst.node;
    const scene::WorldClipPlanes planes = scene::world_clip_planes(sc, inst.node, eye_from_world);
    ti.clip_first = static_cast<uint32_t>(s.clip_planes.size());
    ti.clip_count = static_cast<uint8_t>(planes.count);
    s.clip_planes.insert(s.clip_planes.end(), planes.plane, planes.plane + planes.count);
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
  s.kernels = &accel_kernels();
  std::vector<Bounds3> boxes;
  boxes.reserve(s.instances.size());
  for (const TraceInstance& ti : s.instances) boxes.push_back(instance_box(s, ti));
  if (accel != AccelKind::None) {
    BvhBuildStats st;
    Bvh bvh = build_bvh(boxes, executor, &st, kInstanceLeaves);
    s.top = make_wide_instance_bvh(bvh);
    s.top_order = std::move(bvh.order);
    s.stats.nodes += st.nodes;
    s.stats.leaves += st.leaves;
  }
  s.stats.ms_top = top.milliseconds();
  return s;
}

Status move_instances(TraceScene& s, const std::vector<Mat4>& world_from_object) {
  if (world_from_object.size() != s.instances.size())
    return Error{"", 0,
                 "move_instances: " + std::to_string(world_from_object.size()) + " matrices for " +
                     std::to_string(s.instances.size()) + " instances"};
  std::vector<Mat4> inverses;
  inverses.reserve(world_from_object.size());
  for (size_t i = 0; i < world_from_object.size(); ++i) {
    const auto inv = inverse(world_from_object[i]);
    if (!inv || !finite_matrix(world_from_object[i]))
      return Error{"", 0,
                   "move_instances: matrix " + std::to_string(i) + " is singular or not finite"};
    inverses.push_back(*inv);
  }
  for (size_t i = 0; i < s.instances.size(); ++i) {
    TraceInstance& ti = s.instances[i];
    ti.world_from_object = world_from_object[i];
    ti.object_from_world = inverses[i];
    ti.normal_from_object = normal_matrix(world_from_object[i]);
    ti.affine = affine_matrix(ti.object_from_world);
    ti.world_affine = affine_matrix(ti.world_from_object) && affine_matrix(ti.normal_from_object);
    ti.object_cols = columns(ti.object_from_world);
    ti.world_cols = columns(ti.world_from_object);
    ti.normal_cols = columns(ti.normal_from_object);
  }
  refit_top(s);
  return {};
}

namespace {

// Tests instance i, lowering hit. Ties in t: the smaller instance wins, then the smaller triangle.
[[gnu::always_inline]] inline void intersect_instance_whole(const TraceScene& s, uint32_t i,
                                                            const Ray& ray, SceneHit& hit) {
  const TraceInstance& ti = s.instances[i];
  Vec3 o, d;
  to_object(ti, ray, o, d);
  const bool wins_ties = hit.instance != kNoHit && i < hit.instance;
  if (ti.accel == kNoHit) {
    // A shape at exactly hit.t wins only against a later instance, as a triangle does.
    if (const auto t = intersect_shape(ti.shape, o, d, wins_ties ? next_float_up(hit.t) : hit.t)) {
      hit.t = *t;
      hit.instance = i;
      hit.triangle = kNoHit;
      hit.o_object = o, hit.d_object = d;
      hit.t_object = *t;
    }
    return;
  }
  MeshHit mh;
  mh.tri.t = hit.t;
  // The tie-break index: a triangle at exactly hit.t wins only against a later instance.
  mh.triangle = wins_ties ? kNoHit : 0;
  if (intersect_mesh(s.meshes[ti.accel], make_mesh_ray(o, d), mh)) {
    hit.t = mh.tri.t;
    hit.instance = i;
    hit.triangle = mh.triangle;
    hit.b0 = mh.tri.b0, hit.b1 = mh.tri.b1, hit.b2 = mh.tri.b2;
  }
}

// The part of `ray` (0, t_max) that instance i's clip planes keep, as a ray from the start of
// that part: false when none is left. `start` is the t the returned ray's origin lies at.
bool clipped_ray(const TraceScene& s, const TraceInstance& ti, const Ray& ray, Ray& out,
                 float& start) {
  float t0 = 0, t1 = ray.t_max;
  if (!clip_ray_interval(&s.clip_planes[ti.clip_first], ti.clip_count, ray.o, ray.d, t0, t1))
    return false;
  start = t0;
  out.o = t0 > 0 ? ray.o + ray.d * t0 : ray.o;
  out.d = ray.d;
  out.t_max = t1 - t0;
  return out.t_max > 0;
}

// Instance i with clip planes: hit only inside its kept interval; a hit from a moved origin
// counts at start + t, and wins only when that is nearer than the hit so far.
[[gnu::noinline]] void intersect_instance_clipped(const TraceScene& s, uint32_t i, const Ray& ray,
                                                  SceneHit& hit) {
  Ray r;
  float start = 0;
  if (!clipped_ray(s, s.instances[i], Ray{ray.o, ray.d, hit.t}, r, start)) return;
  SceneHit h;
  h.t = r.t_max;
  intersect_instance_whole(s, i, r, h);
  if (h.instance != i) return;
  const float t = start + h.t;
  if (!(t < hit.t || (t == hit.t && i < hit.instance))) return;
  hit = h;
  hit.t = t;
}

[[gnu::always_inline]] inline void intersect_instance(const TraceScene& s, uint32_t i,
                                                      const Ray& ray, SceneHit& hit) {
  if (s.instances[i].clip_count != 0)
    intersect_instance_clipped(s, i, ray, hit);
  else
    intersect_instance_whole(s, i, ray, hit);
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
  if (ti.alpha_tested) return occluded_alpha_tested(s, i, ray);  // clipped by intersect_instance
  Ray r = ray;
  float start = 0;
  if (ti.clip_count != 0 && !clipped_ray(s, ti, ray, r, start)) return false;
  Vec3 o, d;
  to_object(ti, r, o, d);
  if (ti.accel == kNoHit) return intersect_shape(ti.shape, o, d, r.t_max).has_value();
  return occluded_mesh(s.meshes[ti.accel], make_mesh_ray(o, d), r.t_max);
}

}  // namespace

// Each wide node on a path leaves at most seven children behind.
constexpr int kTopStack = (kWideBvhWidth - 1) * kMaxBvhDepth + 1;

bool intersect(const TraceScene& s, const Ray& ray, SceneHit& hit) {
  hit = SceneHit{};
  hit.t = ray.t_max;
  if (s.accel == AccelKind::None || s.instances.size() == 1) {
    for (uint32_t i = 0; i < s.instances.size(); ++i) intersect_instance(s, i, ray, hit);
    return hit.instance != kNoHit;
  }
  if (s.top.nodes.empty()) return false;
  // Near first, as the mesh walk (wide_traverse.cpp): hit children pushed farthest first, and
  // entries beyond the current hit skipped.
  const WideRay wr = make_wide_ray(ray.o, ray.d);
  struct Entry {
    uint32_t ref;
    float t;
  };
  Entry stack[kTopStack];
  int sp = 0;
  uint32_t ref = 0;
  alignas(32) float tn[kWideBvhWidth];
  for (;;) {
    if (!is_leaf_ref(ref)) {
      const WideNode& n = s.top.nodes[ref];
      unsigned mask = s.kernels->hit_wide(n, wr, hit.t, tn);
      if (mask != 0) {
        const int base = sp;
        for (; mask != 0; mask &= mask - 1) {
          const int c = std::countr_zero(mask);
          const Entry e{n.child[c], tn[c]};
          int k = sp++;
          for (; k > base && stack[k - 1].t < e.t; --k) stack[k] = stack[k - 1];
          stack[k] = e;
        }
        ref = stack[--sp].ref;
        continue;
      }
    } else {
      const uint32_t first = leaf_first_block(ref);
      for (uint32_t k = first; k < first + leaf_block_count(ref); ++k)
        intersect_instance(s, s.top_order[k], ray, hit);
    }
    for (;;) {
      if (sp == 0) return hit.instance != kNoHit;
      const Entry& e = stack[--sp];
      if (e.t <= hit.t * kWideBoxWiden) {
        ref = e.ref;
        break;
      }
    }
  }
}

bool occluded(const TraceScene& s, const Ray& ray) {
  if (s.accel == AccelKind::None || s.instances.size() == 1) {
    for (uint32_t i = 0; i < s.instances.size(); ++i)
      if (occluded_instance(s, i, ray)) return true;
    return false;
  }
  if (s.top.nodes.empty()) return false;
  const WideRay wr = make_wide_ray(ray.o, ray.d);
  uint32_t stack[kTopStack];
  int sp = 0;
  uint32_t i = 0;
  alignas(32) float tn[kWideBvhWidth];
  for (;;) {
    const WideNode& n = s.top.nodes[i];
    const unsigned mask = s.kernels->hit_wide(n, wr, ray.t_max, tn);
    for (unsigned k = mask & n.leaves; k != 0; k &= k - 1) {
      const uint32_t ref = n.child[std::countr_zero(k)];
      for (uint32_t j = leaf_first_block(ref); j < leaf_first_block(ref) + leaf_block_count(ref);
           ++j)
        if (occluded_instance(s, s.top_order[j], ray)) return true;
    }
    for (unsigned k = mask & ~n.leaves; k != 0; k &= k - 1)
      stack[sp++] = n.child[std::countr_zero(k)];
    if (sp == 0) return false;
    i = stack[--sp];
  }
}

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
