// A BVH for traversal whose nodes hold the boxes of both their children (one 64-byte cache
// line per node, both slab tests from one load), derived from a built Bvh (bvh.h). In: a Bvh.
// Out: one PairNode per interior node, depth-first; a child is either another PairNode or a
// leaf, named by its first primitive and count. A root that is itself a leaf has no nodes, only
// root_count. The slab tests are pbrt's (t_far widened by 1 + 2 gamma(3), bvh.h), so the pair
// tree culls exactly the boxes the node-by-node walk culls and every structure keeps returning
// the same hits. The per-ray part stores, per axis, where the near and far planes of both
// children lie in the node, so the test needs no branch on the direction's signs.
#pragma once
#include <cstdint>
#include <vector>

#include "trace/accel/bvh.h"

namespace candela::trace {

struct alignas(64) PairNode {
  float b[12];        // b[4 axis + 2 side + child]: side 0 the low plane, 1 the high plane
  uint32_t child[2];  // interior child: its PairNode; leaf child: its first primitive
  uint32_t count[2];  // 0 for an interior child, else the leaf's primitive count
};
static_assert(sizeof(PairNode) == 64, "pair nodes are one cache line");

struct PairBvh {
  std::vector<PairNode> nodes;  // nodes[0] holds the root's children; empty for a root leaf
  uint32_t root_count = 0;      // primitives of a root that is a leaf (from 0)
};

PairBvh make_pair_bvh(const Bvh& bvh);

struct PairRay {
  Vec3 o, inv_d;
  uint8_t near[3], far[3];  // per axis: index in PairNode::b of child 0's near and far plane
};
inline PairRay make_pair_ray(const BoxRay& r) {
  PairRay p;
  p.o = r.o;
  p.inv_d = r.inv_d;
  for (int a = 0; a < 3; ++a) {
    p.near[a] = static_cast<uint8_t>(4 * a + 2 * r.neg[a]);
    p.far[a] = static_cast<uint8_t>(4 * a + 2 - 2 * r.neg[a]);
  }
  return p;
}

// Slab tests of both children for t in [0, t_max]: bit c of the result says child c is hit,
// tn[c] is its entry distance.
[[gnu::always_inline]] inline float slab_near(float plane, float o, float inv) {
  return (plane - o) * inv;
}
[[gnu::always_inline]] inline float slab_far(float plane, float o, float inv) {
  constexpr float kWiden = 1 + 2 * gamma(3);
  return (plane - o) * inv * kWiden;
}
// A NaN (0 * inf: origin on a slab plane of a parallel ray) leaves the interval as is.
[[gnu::always_inline]] inline float max_keep(float acc, float t) { return t > acc ? t : acc; }
[[gnu::always_inline]] inline float min_keep(float acc, float t) { return t < acc ? t : acc; }

[[gnu::always_inline]] inline unsigned hit_pair(const PairNode& n, const PairRay& r, float t_max,
                                                float& tn0, float& tn1) {
  const float* b = n.b;
  const float *nx = b + r.near[0], *ny = b + r.near[1], *nz = b + r.near[2];
  const float *fx = b + r.far[0], *fy = b + r.far[1], *fz = b + r.far[2];
  const float ox = r.o.x, oy = r.o.y, oz = r.o.z;
  const float ix = r.inv_d.x, iy = r.inv_d.y, iz = r.inv_d.z;
  float a0 = max_keep(0.0f, slab_near(nx[0], ox, ix));
  float a1 = max_keep(0.0f, slab_near(nx[1], ox, ix));
  float e0 = min_keep(t_max, slab_far(fx[0], ox, ix));
  float e1 = min_keep(t_max, slab_far(fx[1], ox, ix));
  a0 = max_keep(a0, slab_near(ny[0], oy, iy));
  a1 = max_keep(a1, slab_near(ny[1], oy, iy));
  e0 = min_keep(e0, slab_far(fy[0], oy, iy));
  e1 = min_keep(e1, slab_far(fy[1], oy, iy));
  a0 = max_keep(a0, slab_near(nz[0], oz, iz));
  a1 = max_keep(a1, slab_near(nz[1], oz, iz));
  e0 = min_keep(e0, slab_far(fz[0], oz, iz));
  e1 = min_keep(e1, slab_far(fz[1], oz, iz));
  tn0 = a0, tn1 = a1;
  return unsigned(a0 <= e0) | unsigned(a1 <= e1) << 1;
}

}  // namespace candela::trace
