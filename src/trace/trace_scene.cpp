// Scene preparation and the two-level queries (see trace_scene.h); hit reconstruction is
// surface_point.cpp's.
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
#include "trace/affine_columns.h"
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
    ti.object_cols = affine_columns(ti.object_from_world);
    ti.world_cols = affine_columns(ti.world_from_object);
    ti.normal_cols = affine_columns(ti.normal_from_object);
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
    ti.object_cols = affine_columns(ti.object_from_world);
    ti.world_cols = affine_columns(ti.world_from_object);
    ti.normal_cols = affine_columns(ti.normal_from_object);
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

}  // namespace candela::trace
