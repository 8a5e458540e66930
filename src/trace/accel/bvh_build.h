// Binned surface-area-heuristic BVH construction (Wald 2007, "On fast construction of SAH-based
// bounding volume hierarchies"; pbrt-v3 section 4.3.2). In: one box per primitive (empty boxes
// are the caller's to leave out). Out: a Bvh whose `order` lists the primitives leaf by leaf,
// and its statistics. The top of the tree is split on one thread until subtrees hold at most
// kParallelSubtree primitives; those subtrees are built in parallel and stitched in order, so
// the tree is the same for any thread count.
#pragma once
#include <span>

#include "parallel/parallel_for.h"
#include "trace/accel/bvh.h"

namespace candela::trace {

struct BvhBuildStats {
  size_t nodes = 0, leaves = 0, max_depth = 0;
  double sah_cost = 0;  // expected cost of a random ray through the root, in box tests
  double ms = 0;
};

constexpr int kSahBins = 16;
constexpr int kMaxLeafSize = 8;
constexpr float kTraversalCost = 1.0f;  // of one box test, relative to one primitive test
constexpr float kIntersectCost = 1.0f;
constexpr size_t kParallelSubtree = 4096;

Bvh build_bvh(std::span<const Bounds3> prim_bounds, parallel::Executor& executor,
              BvhBuildStats* stats = nullptr);

}  // namespace candela::trace
