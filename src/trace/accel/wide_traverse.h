// The SIMD kernels of the mesh queries, compiled for every target Highway knows
// (hwy/foreach_target.h) and picked at run time (HWY_DYNAMIC_DISPATCH): the wide BVH walks for
// nearest and any hit (wide_bvh.h), the brute-force loop over triangle blocks, and, for the tests
// that compare them with their scalar twins, the 8-wide slab test and the 4-lane triangle test.
// A MeshAccel takes the table of the target current when it is built (mesh_accel.h), so a test
// that forces a target (simd::ScopedTarget) and then builds a structure runs that target.
#pragma once
#include <cstdint>

#include "trace/accel/intersect_triangle4.h"
#include "trace/accel/wide_bvh.h"

namespace candela::trace {

struct MeshAccel;
struct MeshRay;
struct MeshHit;

struct AccelKernels {
  const char* target = "";
  bool fused = false;  // MulAdd rounds once on this target (FMA)
  bool (*intersect)(const MeshAccel&, const MeshRay&, MeshHit&) = nullptr;  // the wide BVH
  bool (*occluded)(const MeshAccel&, const MeshRay&, float t_max) = nullptr;
  // Blocks [first, first + count) of MeshAccel::blocks, in order (brute force).
  bool (*intersect_blocks)(const MeshAccel&, const MeshRay&, uint32_t first, uint32_t count,
                           MeshHit&) = nullptr;
  bool (*occluded_blocks)(const MeshAccel&, const MeshRay&, uint32_t first, uint32_t count,
                          float t_max) = nullptr;
  // For the tests: hit_wide_scalar's and triangle4_any_scalar's SIMD versions.
  unsigned (*hit_wide)(const WideNode&, const WideRay&, float t_max, float* tn) = nullptr;
  unsigned (*triangle4_any)(const TriangleRay&, const Triangle4&, float t_max) = nullptr;
};

// The table of the target dynamic dispatch picks now.
const AccelKernels& accel_kernels();

}  // namespace candela::trace
