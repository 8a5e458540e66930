// A 4-wide BVH for any-hit traversal, collapsed from a built binary Bvh (bvh.h; the collapse of
// Wald, Benthin and Boulos 2008, "Getting rid of packets", and Dammertz et al. 2008, "Shallow
// bounding volume hierarchies"). In: a Bvh. Out: WideNodes, depth-first, each holding the boxes
// of up to four children as structure of arrays, so one SSE slab test covers all four; a child
// is another WideNode or a leaf: its triangles, copied in leaf order into blocks of four
// (Triangle4, intersect_triangle4.h), named by the first block and the triangle count. A root
// that is itself a leaf has no nodes, only root_count. Collapse rule: open the interior child of
// largest surface area until the node has four children or only leaves. The slab test is pbrt's
// (t_far widened by 1 + 2 gamma(3), bvh.h) with, lane by lane, the same float operations as
// hit_box, so the wide tree culls no box the ray meets and every structure keeps returning the same
// hits. SSE2 is part of x86-64, so the kernel needs no fallback there; hit_wide_scalar is its
// scalar twin, which the tests compare it with.
#pragma once
#include <emmintrin.h>

#include <cstdint>
#include <span>
#include <vector>

#include "trace/accel/bvh.h"
#include "trace/accel/intersect_triangle4.h"

namespace candela::trace {

constexpr int kWideBvhWidth = 4;

struct alignas(64) WideNode {
  float b[24];          // b[8 axis + 4 side + lane]: side 0 the low plane, 1 the high plane
  uint32_t child[4];    // interior child: its WideNode; leaf child: its first Triangle4
  uint16_t count[4];    // 0 for an interior child, else the leaf's primitive count
  uint32_t used = 0;    // bit c: slot c holds a child (empty slots have empty boxes too)
  uint32_t leaves = 0;  // bit c: slot c is a leaf
};
static_assert(sizeof(WideNode) == 128, "wide nodes are two cache lines");

struct WideBvh {
  std::vector<WideNode> nodes;       // nodes[0] holds the root's children; empty for a root leaf
  std::vector<Triangle4> triangles;  // the leaves' triangles, ceil(count / 4) blocks a leaf
  uint32_t root_count = 0;           // primitives of a root that is a leaf (from 0)
};

// coords: nine floats per primitive, in the Bvh's order.
WideBvh make_wide_bvh(const Bvh& bvh, std::span<const float> coords);

constexpr uint32_t triangle4_blocks(uint32_t count) {
  return (count + 3) / 4;
}

// A ray prepared for the wide slab test: origin and reciprocal direction in all four lanes, and
// per axis the offset in WideNode::b of the near and the far planes (the low plane for a
// positive direction).
struct WideRay {
  __m128 o[3], inv_d[3];
  uint8_t near[3], far[3];
};
inline WideRay make_wide_ray(const BoxRay& r) {
  WideRay w;
  for (int a = 0; a < 3; ++a) {
    w.o[a] = _mm_set1_ps(r.o[a]);
    w.inv_d[a] = _mm_set1_ps(r.inv_d[a]);
    w.near[a] = static_cast<uint8_t>(8 * a + 4 * r.neg[a]);
    w.far[a] = static_cast<uint8_t>(8 * a + 4 - 4 * r.neg[a]);
  }
  return w;
}

// Slab tests of the four children for t in [0, t_max]: bit c of the result says child c is hit,
// lane c of tn is its entry distance. max_ps(t, acc) is t > acc ? t : acc, min_ps likewise, so
// a NaN (0 * inf: origin on a slab plane of a parallel ray) leaves the interval as is, as in
// hit_box.
[[gnu::always_inline]] inline unsigned hit_wide(const WideNode& n, const WideRay& r, float t_max,
                                                __m128& tn) {
  const __m128 widen = _mm_set1_ps(1 + 2 * gamma(3));
  __m128 t0 = _mm_setzero_ps(), t1 = _mm_set1_ps(t_max);
  for (int a = 0; a < 3; ++a) {
    const __m128 near = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.b + r.near[a]), r.o[a]), r.inv_d[a]);
    const __m128 far =
        _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.b + r.far[a]), r.o[a]), r.inv_d[a]), widen);
    t0 = _mm_max_ps(near, t0);
    t1 = _mm_min_ps(far, t1);
  }
  tn = t0;
  return static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t0, t1))) & n.used;
}

// The scalar twin of hit_wide: hit_box on each used slot.
inline unsigned hit_wide_scalar(const WideNode& n, const BoxRay& r, float t_max) {
  unsigned mask = 0;
  for (int c = 0; c < kWideBvhWidth; ++c) {
    const Vec3 lo{n.b[c], n.b[8 + c], n.b[16 + c]}, hi{n.b[4 + c], n.b[12 + c], n.b[20 + c]};
    if ((n.used >> c & 1) && hit_box(lo, hi, r, t_max)) mask |= 1u << c;
  }
  return mask;
}

}  // namespace candela::trace
