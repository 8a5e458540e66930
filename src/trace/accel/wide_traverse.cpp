// The SIMD kernels of the mesh queries (see wide_traverse.h), written once over Highway and
// compiled for every target. Slab test: eight children's boxes against one ray, one
// multiply-add per plane (wide_bvh.h says why it is conservative, fused or not), in as many
// vectors as the target needs (one on AVX2 and AVX-512, two on SSE4, eight on the scalar
// target). Triangle test: the four lanes of a block with the scalar test's float operations in
// its order (intersect_triangle4.h); hit lanes are then taken one by one in lane order with the
// bound the scalar loop would have at that lane, so a block gives what the scalar loop over its
// lanes gives. Nearest hit: a stack of (child, entry distance); the children a node's test hits
// are pushed farthest first, so the nearest is visited next, and a popped entry farther than the
// current hit (times the slab test's widening) is skipped. Leaves are stack entries like nodes.
// Any hit: leaves tested on the spot, the nearest interior child next, the rest stacked unsorted;
// the walk ends at the first hit. The node and block tests are in wide_blocks-inl.h, the packet
// walk in wide_packet-inl.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "trace/accel/wide_traverse.cpp"
#include "trace/accel/wide_traverse.h"

#include <hwy/foreach_target.h>  // must precede highway.h
#include <hwy/highway.h>

#include <bit>
#include <cmath>

#include "trace/accel/mesh_accel.h"
#include "trace/accel/wide_blocks-inl.h"
#include "trace/accel/wide_packet-inl.h"

HWY_BEFORE_NAMESPACE();
namespace candela::trace {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

bool IntersectBvh(const MeshAccel& m, const MeshRay& r, MeshHit& hit) {
  if (m.bvh.nodes.empty()) return false;
  const WideNode* nodes = m.bvh.nodes.data();
  struct Entry {
    uint32_t ref;
    float t;
  };
  Entry stack[kStackSize];
  int sp = 0;
  uint32_t ref = 0;
  bool found = false;
  alignas(32) float tn[kWideBvhWidth];
  for (;;) {
    if (!is_leaf_ref(ref)) {
      const WideNode& n = nodes[ref];
      unsigned mask = hit_wide_simd(n, r.box, hit.tri.t, tn);
      if (mask != 0) {
        int c = std::countr_zero(mask);
        mask &= mask - 1;
        if (mask == 0) {
          ref = n.child[c];
          continue;
        }
        // Insertion into the stack, farthest deepest: the nearest child ends on top.
        const int base = sp;
        for (;;) {
          const Entry e{n.child[c], tn[c]};
          int k = sp++;
          while (k > base && stack[k - 1].t < e.t) {
            stack[k] = stack[k - 1];
            --k;
          }
          stack[k] = e;
          if (mask == 0) break;
          c = std::countr_zero(mask);
          mask &= mask - 1;
        }
        ref = stack[--sp].ref;
        continue;
      }
    } else {
      found |= blocks_nearest(m, r.tri, leaf_first_block(ref), leaf_block_count(ref), hit);
    }
    for (;;) {
      if (sp == 0) return found;
      const Entry& e = stack[--sp];
      if (e.t <= hit.tri.t * kWideBoxWiden) {
        ref = e.ref;
        break;
      }
    }
  }
}

bool OccludedBvh(const MeshAccel& m, const MeshRay& r, float t_max) {
  if (m.bvh.nodes.empty()) return false;
  const WideNode* nodes = m.bvh.nodes.data();
  uint32_t stack[kStackSize];
  int sp = 0;
  uint32_t i = 0;
  alignas(32) float tn[kWideBvhWidth];
  for (;;) {
    const WideNode& n = nodes[i];
    const unsigned mask = hit_wide_simd(n, r.box, t_max, tn);
    for (unsigned k = mask & n.leaves; k != 0; k &= k - 1) {
      const uint32_t ref = n.child[std::countr_zero(k)];
      const uint32_t first = leaf_first_block(ref);
      for (uint32_t b = first; b < first + leaf_block_count(ref); ++b)
        if (block_any(r.tri, m.blocks[b], t_max) != 0) return true;
    }
    const unsigned inner = mask & ~n.leaves;
    if (inner == 0) {
      if (sp == 0) return false;
      i = stack[--sp];
      continue;
    }
    int near = std::countr_zero(inner);
    for (unsigned k = inner & (inner - 1); k != 0; k &= k - 1)
      if (tn[std::countr_zero(k)] < tn[near]) near = std::countr_zero(k);
    for (unsigned k = inner & ~(1u << near); k != 0; k &= k - 1)
      stack[sp++] = n.child[std::countr_zero(k)];
    i = n.child[near];
  }
}

unsigned IntersectPacketFrom(const MeshAccel& m, const Vec3* o, const Vec3* d, int count,
                             MeshHit* hits) {
  PacketRays pr;
  if (count > 1 && prepare_packet(o, d, count, pr)) return walk_packet(m, pr, hits);
  unsigned found = 0;
  for (int i = 0; i < count; ++i)
    if (IntersectBvh(m, make_mesh_ray(o[i], d[i]), hits[i])) found |= 1u << i;
  return found;
}

bool IntersectBlocks(const MeshAccel& m, const MeshRay& r, uint32_t first, uint32_t count,
                     MeshHit& hit) {
  return blocks_nearest(m, r.tri, first, count, hit);
}

bool OccludedBlocks(const MeshAccel& m, const MeshRay& r, uint32_t first, uint32_t count,
                    float t_max) {
  return blocks_any(m, r.tri, first, count, t_max);
}

unsigned HitWide(const WideNode& n, const WideRay& r, float t_max, float* tn) {
  return hit_wide_simd(n, r, t_max, tn);
}

unsigned Triangle4Any(const TriangleRay& r, const Triangle4& q, float t_max) {
  return block_any(r, q, t_max);
}

// Whether MulAdd rounds once here: (1 + 2^-12)^2 - (1 + 2^-11) is 2^-24 exactly, 0 when the
// product is rounded first.
bool MulAddIsFused() {
  const hn::CappedTag<float, 1> d;
  const float a = 1 + 0x1p-12f, c = -(1 + 0x1p-11f);
  return hn::GetLane(hn::MulAdd(hn::Set(d, a), hn::Set(d, a), hn::Set(d, c))) != 0;
}

const AccelKernels* GetAccelKernels() {
  static const AccelKernels k{hwy::TargetName(HWY_TARGET),
                              MulAddIsFused(),
                              &IntersectBvh,
                              &OccludedBvh,
                              &IntersectBvhPacket,
                              &IntersectPacketFrom,
                              &IntersectBlocks,
                              &OccludedBlocks,
                              &HitWide,
                              &Triangle4Any};
  return &k;
}

}  // namespace HWY_NAMESPACE
}  // namespace candela::trace
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::trace {

HWY_EXPORT(GetAccelKernels);

const AccelKernels& accel_kernels() {
  return *HWY_DYNAMIC_DISPATCH(GetAccelKernels)();
}

}  // namespace candela::trace
#endif
