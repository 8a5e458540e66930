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

// The most rays one packet walk takes (a 4x4 tile of a camera).
constexpr int kPacketRays = 16;

// Up to kPacketRays rays that share their axis permutation (kx, ky, kz of TriangleRay) and
// their direction's signs (the near and far planes of WideRay), by lanes: each lane holds the
// fields make_wide_ray and make_triangle_ray give that ray. Lanes past count repeat ray 0.
struct PacketRays {
  int count = 0;
  int kx = 0, ky = 1, kz = 2;
  uint32_t near[3] = {}, far[3] = {};
  alignas(64) float inv[3][kPacketRays], near_offset[3][kPacketRays], far_offset[3][kPacketRays];
  alignas(64) float o[3][kPacketRays];
  alignas(64) float ox[kPacketRays], oy[kPacketRays], oz[kPacketRays];
  alignas(64) float sx[kPacketRays], sy[kPacketRays], sz[kPacketRays];
};

// Ray i of a packet as make_triangle_ray gives it.
inline TriangleRay packet_ray(const PacketRays& p, int i) {
  TriangleRay r;
  r.o = {p.o[0][i], p.o[1][i], p.o[2][i]};
  r.kx = p.kx, r.ky = p.ky, r.kz = p.kz;
  r.sx = p.sx[i], r.sy = p.sy[i], r.sz = p.sz[i];
  r.ox = p.ox[i], r.oy = p.oy[i], r.oz = p.oz[i];
  return r;
}

struct AccelKernels {
  const char* target = "";
  bool fused = false;  // MulAdd rounds once on this target (FMA)
  bool (*intersect)(const MeshAccel&, const MeshRay&, MeshHit&) = nullptr;  // the wide BVH
  bool (*occluded)(const MeshAccel&, const MeshRay&, float t_max) = nullptr;
  // Packets (mesh_accel.h: intersect_mesh_packet): one prepared, and one from origins and
  // directions, prepared by lanes (one by one where they do not make a packet).
  unsigned (*intersect_packet)(const MeshAccel&, const PacketRays&, MeshHit*) = nullptr;
  unsigned (*intersect_packet_from)(const MeshAccel&, const Vec3* o, const Vec3* d, int count,
                                    MeshHit*) = nullptr;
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
