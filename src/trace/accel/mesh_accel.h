// One mesh prepared for ray queries in its object space, built once however many instances use
// it. In: a scene::Mesh and the structure to use. Out: the mesh's valid triangles (finite
// vertices, indices in range, non-zero area; the rest are dropped and counted), stored once, in
// blocks of four as structure of arrays (Triangle4) with each lane's original triangle index,
// and an 8-wide BVH over them (wide_bvh.h; blocks in leaf order, each leaf its own blocks), a
// uniform grid or an SAH kd-tree (kd_tree.h; blocks in input order, the grid's and the tree's
// items name lanes) or nothing (brute force over the blocks in input order). Nearest-hit queries
// break ties in t by the smaller triangle index, and every structure runs the same triangle test,
// so all three return the same (t, triangle) for every ray, on every SIMD target.
#pragma once
#include <cstdint>
#include <vector>

#include "parallel/parallel_for.h"
#include "scene/scene.h"
#include "trace/accel/bvh_build.h"
#include "trace/accel/grid.h"
#include "trace/accel/intersect_triangle4.h"
#include "trace/accel/kd_tree.h"
#include "trace/accel/wide_bvh.h"
#include "trace/accel/wide_traverse.h"

namespace candela::trace {

enum class AccelKind : uint8_t { Bvh, Grid, None, Kd };

struct MeshAccel {
  AccelKind kind = AccelKind::Bvh;
  std::vector<Triangle4> blocks;    // every kept triangle once (plus the padding lanes)
  std::vector<uint32_t> triangles;  // original triangle index of each lane, four a block
  WideBvh bvh;                      // nodes (its lanes are spent filling the blocks)
  Grid grid;                        // its items are lanes
  KdTree kd;                        // its items are lanes
  BvhBuildStats build;
  Bounds3 bounds;
  size_t kept = 0;
  size_t dropped_invalid = 0;             // NaN/inf vertex or index out of range
  size_t dropped_degenerate = 0;          // zero area
  const AccelKernels* kernels = nullptr;  // the SIMD target current at build time
  size_t size() const { return kept; }
  uint32_t block_count() const { return static_cast<uint32_t>(blocks.size()); }
  // Vertex k of the triangle in lane `slot` (block slot / 4, lane slot % 4).
  Vec3 vertex(uint32_t slot, int k) const {
    return triangle4_vertex(blocks[slot / 4], static_cast<int>(slot % 4), k);
  }
  // Bytes held: nodes, blocks, lane indices, grid and kd-tree.
  size_t bytes() const;
};

MeshAccel build_mesh_accel(const scene::Mesh& mesh, AccelKind kind, parallel::Executor& executor);

// An object-space ray prepared for both box and triangle tests.
struct MeshRay {
  WideRay box;
  TriangleRay tri;
  Vec3 o, d;
};
inline MeshRay make_mesh_ray(Vec3 o, Vec3 d) {
  return {make_wide_ray(o, d), make_triangle_ray(o, d), o, d};
}

struct MeshHit {
  TriangleHit tri;             // tri.t is the bound on input
  uint32_t triangle = kNoHit;  // original index; ties at equal t go to the smaller one
  uint32_t slot = kNoHit;      // its lane (MeshAccel::vertex)
};

// The bound a structure tests a triangle with while hit.tri.t is its best: four floats above it.
// The test compares t * det in its scaled form and rounds t = t_scaled / det only after, so a
// triangle whose rounded t equals the best can fail a bound of one float above; four admit every
// such tie, take_hit then decides it by the index, and the answer (the least (t, triangle) over
// all triangles) does not depend on the order in which the leaves are visited.
inline float tie_bound(float t) {
  return next_float_up(next_float_up(next_float_up(next_float_up(t))));
}

// The rule every structure applies to a triangle that the test (with bound tie_bound(hit.tri.t))
// hits: it becomes the hit when it is nearer, or as near with a smaller index.
[[gnu::always_inline]] inline bool take_hit(const TriangleHit& h, uint32_t triangle, uint32_t slot,
                                            MeshHit& hit) {
  if (!(h.t < hit.tri.t || (h.t == hit.tri.t && triangle < hit.triangle))) return false;
  hit.tri = h;
  hit.triangle = triangle;
  hit.slot = slot;
  return true;
}

// Lowers hit to the nearest triangle with t < hit.tri.t (or equal t and a smaller index);
// returns whether it did.
bool intersect_mesh(const MeshAccel& m, const MeshRay& r, MeshHit& hit);
// intersect_mesh for each of `count` rays (coherent ones: a camera tile), walked together as a
// packet where that pays (a BVH, at most kPacketRays rays whose directions share their signs)
// and one by one otherwise (count at most 32); returns bit i set where ray i's hit was lowered.
// Each ray gets the (t, triangle) intersect_mesh gives it: the same box and triangle tests with its
// own bound, only in the packet's order (test_accel.cpp checks they agree).
unsigned intersect_mesh_packet(const MeshAccel& m, const MeshRay* rays, int count, MeshHit* hits);
// The same for rays given by origin and direction (what make_mesh_ray takes), prepared by lanes.
unsigned intersect_mesh_packet(const MeshAccel& m, const Vec3* o, const Vec3* d, int count,
                               MeshHit* hits);
// Whether any triangle lies at 0 < t < t_max (any hit, early exit).
bool occluded_mesh(const MeshAccel& m, const MeshRay& r, float t_max);

}  // namespace candela::trace
