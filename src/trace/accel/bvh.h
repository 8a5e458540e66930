// A bounding volume hierarchy in flat 32-byte nodes, depth-first order (pbrt-v3 section 4.3.4):
// an interior node's first child follows it, `offset` names the second; a leaf names `count`
// primitives from `offset` in the owner's primitive arrays (already in BVH order). Traversal is
// stack based and ordered: the child on the ray's near side of the split axis first. The slab
// test widens t_far by 1 + 2 gamma(3) so rounding never culls a box the ray touches
// (pbrt-v3 section 3.9.2): BVH, grid and brute force then agree on every hit.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/bounds.h"
#include "trace/ray.h"

namespace candela::trace {

struct BvhNode {
  Vec3 lo;
  uint32_t offset = 0;  // leaf: first primitive; interior: index of the second child
  Vec3 hi;
  uint16_t count = 0;  // primitives in a leaf; 0 marks an interior node
  uint8_t axis = 0;    // split axis of an interior node
  uint8_t pad = 0;
};
static_assert(sizeof(BvhNode) == 32, "BVH nodes are 32 bytes");

// Deepest tree the builder makes (it falls back to median splits before this) and the
// traversal stack therefore needs.
constexpr int kMaxBvhDepth = 64;

struct Bvh {
  std::vector<BvhNode> nodes;   // empty when there are no primitives
  std::vector<uint32_t> order;  // order[i]: the input primitive stored at position i
};

// A ray prepared for slab tests: reciprocal direction (infinite for zero components, which the
// NaN-tolerant min/max below handle) and the sign of each component, taken from the sign bit so
// that -0 (reciprocal -inf) counts as negative.
struct BoxRay {
  Vec3 o, inv_d;
  uint8_t neg[3];
};
inline BoxRay make_box_ray(Vec3 o, Vec3 d) {
  BoxRay r;
  r.o = o;
  r.inv_d = {1.0f / d.x, 1.0f / d.y, 1.0f / d.z};
  r.neg[0] = std::signbit(d.x), r.neg[1] = std::signbit(d.y), r.neg[2] = std::signbit(d.z);
  return r;
}

// Whether the ray meets the box for some t in [0, t_max].
[[gnu::always_inline]] inline bool hit_box(Vec3 lo, Vec3 hi, const BoxRay& r, float t_max) {
  constexpr float kWiden = 1 + 2 * gamma(3);
  float t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    float tn = ((r.neg[a] ? hi[a] : lo[a]) - r.o[a]) * r.inv_d[a];
    float tf = ((r.neg[a] ? lo[a] : hi[a]) - r.o[a]) * r.inv_d[a] * kWiden;
    // A NaN (0 * inf: origin on a slab plane of a parallel ray) leaves the interval as is.
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
  }
  return t0 <= t1;
}

// Visits the leaves the ray may hit, near first. leaf(first, count) returns true to stop (any
// hit); it may lower t_max, which prunes the rest of the walk.
template <class Leaf>
inline void traverse(const Bvh& bvh, const BoxRay& r, const float& t_max, Leaf&& leaf) {
  if (bvh.nodes.empty()) return;
  const BvhNode* nodes = bvh.nodes.data();
  uint32_t stack[kMaxBvhDepth];
  int sp = 0;
  uint32_t i = 0;
  for (;;) {
    const BvhNode& n = nodes[i];
    if (hit_box(n.lo, n.hi, r, t_max)) {
      if (n.count > 0) {
        if (leaf(n.offset, uint32_t{n.count})) return;
        if (sp == 0) return;
        i = stack[--sp];
      } else if (r.neg[n.axis]) {
        stack[sp++] = i + 1;
        i = n.offset;
      } else {
        stack[sp++] = n.offset;
        i = i + 1;
      }
    } else {
      if (sp == 0) return;
      i = stack[--sp];
    }
  }
}

}  // namespace candela::trace
