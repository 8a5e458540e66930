// The scene prepared for ray queries: in a scene::Scene (flattened into instances), out one
// acceleration structure per mesh that some instance uses (built once however many instances
// share it), the instances with their object_from_world matrices, and a top-level BVH over the
// instances' world boxes. Spheres, planes and cubes are intersected exactly through their
// AnalyticShape unless `tessellate` asks for their triangles. A ray is intersected with an
// instance in its object space: origin and direction go through object_from_world (the
// direction is not renormalised, so t is the same in both spaces); the hit point comes back
// through world_from_object with its error bound, normals through the inverse transpose.
#pragma once
#include <vector>

#include "core/result.h"
#include "parallel/parallel_for.h"
#include "scene/scene.h"
#include "shading/phong.h"
#include "trace/accel/mesh_accel.h"
#include "trace/ray.h"

namespace candela::trace {

// An affine matrix by columns (the fourth row 0 0 0 1 left out, a zero lane in its place), so a
// transform is four lanes at once with transform_point's and transform_vector's operations in
// their order (trace_scene.cpp).
struct alignas(16) AffineColumns {
  float c[4][4];
};

struct TraceInstance {
  Mat4 world_from_object, object_from_world, normal_from_object;
  scene::MeshId mesh = 0;
  scene::MaterialId material = 0;
  scene::NodeId node = 0;   // the scene node drawing it (the object_id AOV)
  uint32_t accel = kNoHit;  // index into TraceScene::meshes; kNoHit for an analytic shape
  scene::AnalyticShape shape;
  // Decided once from the material at build time, so untextured hits and opaque shadow rays
  // pay one branch: textured (some texture to sample: hits get dP/du, dP/dv), alpha_tested
  // (Mask or Blend whose alpha can fall below the cutoff: shadow rays test alpha).
  bool textured = false, alpha_tested = false;
  // object_from_world's last row is 0 0 0 1: rays go to object space inline (the same operations
  // as transform_point and transform_vector); world_affine: so are world_from_object's and
  // normal_from_object's, for hits going back.
  bool affine = false, world_affine = false;
  AffineColumns object_cols, world_cols, normal_cols;  // set where affine, world_affine
  // The clip planes cutting this instance (scene's and node's, world space):
  // TraceScene::clip_planes[clip_first, clip_first + clip_count).
  uint32_t clip_first = 0;
  uint8_t clip_count = 0;
};

struct SceneBuildStats {
  size_t instances = 0, instances_analytic = 0;
  size_t instances_dropped = 0;  // singular or non-finite transforms
  size_t edges_cut = 0;          // scene-graph cycles and dangling references
  size_t meshes_built = 0, triangles = 0, triangles_invalid = 0, triangles_degenerate = 0;
  size_t nodes = 0, leaves = 0;  // over every mesh's BVH and the top level
  double sah_cost = 0;           // of the largest mesh's BVH
  double ms_meshes = 0, ms_top = 0;
};

struct TraceScene {
  const scene::Scene* scene = nullptr;
  AccelKind accel = AccelKind::Bvh;
  std::vector<MeshAccel> meshes;
  std::vector<TraceInstance> instances;
  // The top level: an 8-wide BVH over the instances' world boxes (wide_bvh.h), whose leaves name
  // ranges of top_order; walked with the mesh kernels' slab test.
  WideBvh top;
  std::vector<uint32_t> top_order;
  const AccelKernels* kernels = nullptr;
  std::vector<shading::ShadingLight> lights;  // world space
  // Per material, the Phong terms it is shaded with (shading::phong_model).
  std::vector<scene::PhongModel> phong;
  std::vector<Vec4> clip_planes;  // world space, ranges of them named by the instances
  SceneBuildStats stats;
};

// Errors: a material whose index of refraction is 0 or below (named in the message); bad clip
// planes (scene/clip_planes.h; eye-space ones are the scene camera's).
Result<TraceScene> build_trace_scene(const scene::Scene& scene, AccelKind accel, bool tessellate,
                                     parallel::Executor& executor);

// Moves the instances (moving objects): new world_from_object matrices, one per instance in
// TraceScene::instances order, and a refit of the top level (each node's boxes the union of its
// children's, bottom up; the tree's shape stays). Errors: a count that is not the instances',
// or a singular or non-finite matrix (the instances are then unchanged).
Status move_instances(TraceScene& s, const std::vector<Mat4>& world_from_object);

struct SceneHit {
  float t = kInfinity;
  uint32_t instance = kNoHit;
  uint32_t triangle = kNoHit;  // kNoHit for analytic shapes
  float b0 = 0, b1 = 0, b2 = 0;
  Vec3 o_object, d_object;  // an analytic shape's hit: the ray in its object space
  float t_object = 0;       // and the hit's t along it (t minus the clipped-off start)
};

// The nearest hit with 0 < t < ray.t_max; ties in t go to the smaller (instance, triangle).
// An instance with clip planes is hit only inside its part of the ray (clip_interval.h): from
// the interval's start the ray goes on from the plane (origin moved there, t added back).
bool intersect(const TraceScene& s, const Ray& ray, SceneHit& hit);
// Whether anything lies at 0 < t < ray.t_max (shadow rays: any hit, early exit). Surfaces of
// alpha-tested instances (Mask or Blend) are absent where their alpha (surface_shading.h,
// colour texture at level 0) is below the material's alpha_cutoff: those instances are walked
// nearest hit first, continuing past each cut-out, at most kMaxAlphaLayers times. Clip planes
// cut shadow rays as they cut every ray.
bool occluded(const TraceScene& s, const Ray& ray);

// What shading needs at a hit, in world space.
struct SurfacePoint {
  Vec3 p, p_error;  // point and its absolute error bound per axis
  Vec3 ng;          // unit geometric normal (winding / outward)
  Vec3 ns;          // unit shading normal (interpolated), same orientation as ng
  Vec3 p_object;    // for object-space textures
  Vec2 uv;
  Color vertex_color{1, 1, 1};
  scene::MaterialId material = 0;
  bool textured = false;  // the instance's material samples a texture: the next two are set
  Vec3 dpdu, dpdv;        // world-space derivatives of p by uv (zero where uv is degenerate)
};
SurfacePoint surface_point(const TraceScene& s, const Ray& ray, const SceneHit& hit);

}  // namespace candela::trace
