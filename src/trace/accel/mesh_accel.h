// One mesh prepared for ray queries in its object space, built once however many instances use
// it. In: a scene::Mesh and the structure to use. Out: the mesh's valid triangles (finite
// vertices, indices in range, non-zero area; the rest are dropped and counted) as vertex
// triples in the structure's order, with their original triangle indices, and a BVH, a uniform
// grid or nothing (brute force); any-hit queries walk the BVH collapsed to 4-wide nodes
// (wide_bvh.h) with their own copy of the triangles in blocks of four; every structure reads
// the triangles from one packed array (nine floats each, in leaf order).
// Nearest-hit queries break ties in t by the smaller triangle
// index, so all three structures return the same (t, triangle) for every ray.
#pragma once
#include <cstdint>
#include <vector>

#include "parallel/parallel_for.h"
#include "scene/scene.h"
#include "trace/accel/bvh.h"
#include "trace/accel/bvh_build.h"
#include "trace/accel/grid.h"
#include "trace/accel/intersect_triangle.h"
#include "trace/accel/wide_bvh.h"

namespace candela::trace {

enum class AccelKind : uint8_t { Bvh, Grid, None };

struct MeshAccel {
  AccelKind kind = AccelKind::Bvh;
  std::vector<Vec3> vertices;       // three per kept triangle
  std::vector<float> coords;        // the same vertices packed, nine floats per triangle
  std::vector<uint32_t> triangles;  // original triangle index of each kept triangle
  Bvh bvh;
  WideBvh wide;  // bvh as 4-wide nodes, which any-hit queries walk
  Grid grid;
  BvhBuildStats build;
  Bounds3 bounds;
  size_t dropped_invalid = 0;     // NaN/inf vertex or index out of range
  size_t dropped_degenerate = 0;  // zero area
  size_t size() const { return triangles.size(); }
};

MeshAccel build_mesh_accel(const scene::Mesh& mesh, AccelKind kind, parallel::Executor& executor);

// An object-space ray prepared for both box and triangle tests.
struct MeshRay {
  BoxRay node;  // for the 32-byte nodes (and, widened, the 4-wide ones)
  TriangleRay tri;
  Vec3 o, d;
};
inline MeshRay make_mesh_ray(Vec3 o, Vec3 d) {
  const BoxRay b = make_box_ray(o, d);
  return {b, make_triangle_ray(o, d), o, d};
}

struct MeshHit {
  TriangleHit tri;             // tri.t is the bound on input
  uint32_t triangle = kNoHit;  // original index; ties at equal t go to the smaller one
  uint32_t slot = kNoHit;      // its position in MeshAccel::vertices / 3
};

// Lowers hit to the nearest triangle with t < hit.tri.t (or equal t and a smaller index);
// returns whether it did.
bool intersect_mesh(const MeshAccel& m, const MeshRay& r, MeshHit& hit);
// Whether any triangle lies at 0 < t < t_max (any hit, early exit).
bool occluded_mesh(const MeshAccel& m, const MeshRay& r, float t_max);

}  // namespace candela::trace
