// The 8-wide BVH every mesh query walks (nearest hit, any hit, packets), collapsed from a built
// binary Bvh (bvh_build.h; the collapse of Wald, Benthin and Boulos 2008, "Getting rid of
// packets", and Dammertz et al. 2008, "Shallow bounding volume hierarchies"). In: a Bvh. Out:
// WideNodes, depth-first, each holding the boxes of up to eight children as structure of arrays,
// so one SIMD slab test covers all eight (wide_traverse.cpp); a child is another WideNode or a
// leaf: 1 to 8 blocks of four triangles (Triangle4), named by the first block and the block
// count. The collapse names each lane's primitive (its position in the Bvh's order; a leaf's last
// block repeats its last primitive in the unused lanes, which changes no answer); the owner fills
// the blocks. The collapse picks, by dynamic programming over the binary tree, the wide nodes and
// leaves (up to 16 primitives) of least SAH cost (wide_bvh.cpp). A root that is a leaf is node
// 0's only child.
//
// The slab test (make_wide_ray, hit_wide_scalar) is conservative by construction: per axis
// t = b * inv_d + offset in one multiply-add (fused where the target has FMA), where the near
// offset is -o * inv_d lowered, and the far offset raised, by 4u |o * inv_d| (u = 2^-24): that
// covers the rounding of o * inv_d, of the offset and of an unfused product, so the computed near
// distance is at most the exact one times (1 + gamma(3)) and the far distance at least the exact
// one times (1 - gamma(3)); the test t_near <= min(t_far, t_max) * (1 + 2 gamma(4)) therefore
// never culls a box the ray meets for some t in [0, t_max], fused or not. An axis along which
// the direction is tiny (|d_a| below 2^-40 of the largest component, or o * inv_d not finite)
// is not tested at all (offsets -inf and +inf, inv_d 0), which is conservative too. So the walk
// culls nothing a triangle test would hit, on every ISA: every structure returns the same hits.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "trace/accel/bvh.h"

namespace candela::trace {

constexpr int kWideBvhWidth = 8;
constexpr uint32_t kLeafRef = 1u << 31;
constexpr int kLeafBlocksShift = 28;  // bits 28..30 of a leaf reference: its blocks - 1
constexpr uint32_t kLeafFirstMask = (1u << kLeafBlocksShift) - 1;
constexpr uint32_t kMaxLeafBlocks = 8;

struct alignas(64) WideNode {
  // b[2 axis + side][slot]: side 0 the low plane, 1 the high plane; an empty slot has the empty
  // box (+inf, -inf) and no bit in `used`.
  float b[6][kWideBvhWidth];
  uint32_t child[kWideBvhWidth];  // an interior child's node index, or a leaf reference
  uint32_t used = 0;              // bit c: slot c holds a child
  uint32_t leaves = 0;            // bit c: slot c holds a leaf
  uint32_t pad[6] = {};
};
static_assert(sizeof(WideNode) == 256, "wide nodes are four cache lines");

constexpr bool is_leaf_ref(uint32_t ref) {
  return (ref & kLeafRef) != 0;
}
constexpr uint32_t leaf_first_block(uint32_t ref) {
  return ref & kLeafFirstMask;
}
constexpr uint32_t leaf_block_count(uint32_t ref) {
  return ((ref >> kLeafBlocksShift) & 7u) + 1;
}
constexpr uint32_t make_leaf_ref(uint32_t first_block, uint32_t blocks) {
  return kLeafRef | ((blocks - 1) << kLeafBlocksShift) | first_block;
}
constexpr uint32_t triangle4_blocks(uint32_t count) {
  return (count + 3) / 4;
}

struct WideBvh {
  std::vector<WideNode> nodes;  // nodes[0] is the root; empty when there are no primitives
  // Per lane of every leaf block, in block order, four a block: the primitive's position in the
  // Bvh's order.
  std::vector<uint32_t> lanes;
  size_t blocks() const { return lanes.size() / 4; }
};

// The Bvh's leaves must hold at most 4 kMaxLeafBlocks primitives.
WideBvh make_wide_bvh(const Bvh& bvh);
// For the top level over instances: the binary tree's own leaves (at most 8 instances each),
// whose references name ranges of the Bvh's order instead of blocks (first, count as blocks);
// no lanes.
WideBvh make_wide_instance_bvh(const Bvh& bvh);

// A ray prepared for the wide slab test (see above). near/far: per axis, the offset in floats
// into WideNode::b of the near and the far planes' rows (the low plane for a positive direction).
struct WideRay {
  float inv_d[3], near_offset[3], far_offset[3];
  uint32_t near[3], far[3];
};

constexpr float kWideBoxWiden = 1 + 2 * gamma(4);

inline WideRay make_wide_ray(Vec3 o, Vec3 d) {
  WideRay r;
  const Vec3 m = abs(d);
  const float small = (m.x > m.y ? (m.x > m.z ? m.x : m.z) : (m.y > m.z ? m.y : m.z)) * 0x1p-40f;
  for (int a = 0; a < 3; ++a) {  // branch free: this runs once per ray and per instance
    const uint32_t neg = std::signbit(d[a]) ? 1 : 0;
    r.near[a] = (2 * a + neg) * kWideBvhWidth;
    r.far[a] = (2 * a + 1 - neg) * kWideBvhWidth;
    const float inv = 1.0f / d[a];
    const float oi = o[a] * inv;
    const float slack = std::fabs(oi) * (4 * 0x1p-24f);
    const bool tested = m[a] >= small && oi - oi == 0;  // not tiny, o * inv_d finite
    r.inv_d[a] = tested ? inv : 0;
    r.near_offset[a] = tested ? -oi - slack : -kInfinity;
    r.far_offset[a] = tested ? -oi + slack : kInfinity;
  }
  return r;
}

// The scalar twin of the SIMD slab test: bit c says slot c is hit, tn[c] its entry distance.
// fused: a * b + c rounded once (the targets with FMA), else twice.
inline unsigned hit_wide_scalar(const WideNode& n, const WideRay& r, float t_max, bool fused,
                                float tn[kWideBvhWidth]) {
  const float* b = &n.b[0][0];
  const auto madd = [&](float x, float y, float z) {
    return fused ? std::fma(x, y, z) : x * y + z;
  };
  unsigned mask = 0;
  for (int c = 0; c < kWideBvhWidth; ++c) {
    float t0 = 0, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
      const float near = madd(b[r.near[a] + c], r.inv_d[a], r.near_offset[a]);
      const float far = madd(b[r.far[a] + c], r.inv_d[a], r.far_offset[a]);
      t0 = near > t0 ? near : t0;
      t1 = far < t1 ? far : t1;
    }
    tn[c] = t0;
    if (t0 <= t1 * kWideBoxWiden) mask |= 1u << c;
  }
  return mask & n.used;
}

}  // namespace candela::trace
