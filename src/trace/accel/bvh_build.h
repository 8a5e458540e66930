// Binned surface-area-heuristic BVH construction (Wald 2007, "On fast construction of SAH-based
// bounding volume hierarchies"; pbrt-v3 section 4.3.2), on all threads. In: one box per primitive
// (empty boxes are the caller's to leave out). Out: a binary Bvh (bvh.h) whose `order` lists the
// primitives leaf by leaf, and its statistics. Large nodes are binned and partitioned in parallel
// over fixed chunks of primitives (bins merge by exact min/max and integer counts, partitions are
// stable per chunk), subtrees of more than kTaskPrimitives are built as parallel tasks, and every
// node's index is fixed by its primitive range (the root of a range of n primitives starting at
// position s of the subtree's region owns 2n - 1 slots from s), so the tree is the same for any
// thread count. Slots of a region that a leaf does not use stay unreferenced until the tree is
// compacted, depth first, at the end.
#pragma once
#include <span>

#include "parallel/parallel_for.h"
#include "trace/accel/bvh.h"

namespace candela::trace {

struct BvhBuildStats {
  size_t nodes = 0, leaves = 0, max_depth = 0;
  // Expected cost of a random ray through the root (pbrt's SAH with kTraversalCost per interior
  // node and kIntersectCost per primitive, areas relative to the root's), of the binary tree.
  double sah_cost = 0;
  double ms = 0;
};

constexpr int kSahBins = 16;
constexpr int kMaxLeafSize = 8;
// What may be a leaf. Meshes: nodes of at most 4 triangles are never split, since the wide BVH
// tests them as one block of four however they are split (wide_bvh.h), and the SAH makes leaves
// of up to kMaxLeafSize. The top level splits down to single instances: an instance's test (a
// transform and a shape or a whole mesh) costs far more than the SAH's unit.
struct BvhLeaves {
  uint32_t min_split = 1;            // nodes of at most this many primitives are leaves
  uint32_t max_leaf = kMaxLeafSize;  // larger nodes are always split (unless inseparable)
};
constexpr BvhLeaves kMeshLeaves{4, kMaxLeafSize};
constexpr BvhLeaves kInstanceLeaves{1, 1};
constexpr float kTraversalCost = 1.0f;  // of one box test, relative to one primitive test
constexpr float kIntersectCost = 1.0f;
constexpr size_t kTaskPrimitives = 4096;          // larger subtrees are parallel tasks
constexpr size_t kParallelBinPrimitives = 65536;  // larger nodes bin and partition in parallel

Bvh build_bvh(std::span<const Bounds3> prim_bounds, parallel::Executor& executor,
              BvhBuildStats* stats = nullptr, BvhLeaves leaves = {});

// The reachable nodes of bvh depth first from the root, with the statistics above (sah_cost,
// nodes, leaves, max_depth; ms untouched): visit(index, depth) for each.
template <class Visit>
void walk_bvh(const Bvh& bvh, BvhBuildStats& stats, Visit&& visit);

}  // namespace candela::trace

namespace candela::trace {

inline float half_area(Vec3 lo, Vec3 hi) {
  const Vec3 d = hi - lo;
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

template <class Visit>
void walk_bvh(const Bvh& bvh, BvhBuildStats& stats, Visit&& visit) {
  if (bvh.nodes.empty()) return;
  const double inv_root =
      1.0 / std::max(double(half_area(bvh.nodes[0].lo, bvh.nodes[0].hi)), 1e-30);
  struct Item {
    uint32_t node;
    uint32_t depth;
  };
  Item stack[kMaxBvhDepth + 1];
  int sp = 0;
  stack[sp++] = {0, 0};
  while (sp > 0) {
    const Item it = stack[--sp];
    const BvhNode& n = bvh.nodes[it.node];
    visit(it.node, it.depth);
    ++stats.nodes;
    stats.max_depth = std::max(stats.max_depth, size_t(it.depth));
    const double rel = half_area(n.lo, n.hi) * inv_root;
    if (n.count > 0) {
      ++stats.leaves;
      stats.sah_cost += rel * kIntersectCost * n.count;
      continue;
    }
    stats.sah_cost += rel * kTraversalCost;
    stack[sp++] = {n.offset, it.depth + 1};  // right below left: left first
    stack[sp++] = {it.node + 1, it.depth + 1};
  }
}

}  // namespace candela::trace
