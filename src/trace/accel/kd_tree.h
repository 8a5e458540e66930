// An SAH kd-tree over a mesh's triangles (Wald and Havran 2006, "On building fast kd-trees for
// ray tracing, and on doing that in O(N log N)"). In: triangle vertices, three per triangle. Out:
// 8-byte nodes in Wald's layout and, per leaf, the triangles whose part inside the leaf's cell is
// not empty. The build sorts each node's events afresh (O(N log^2 N), not the paper's O(N log N)
// event splicing), evaluates every plane of the three axes with the paper's cost (kKdTraversalCost,
// kKdIntersectCost, the empty-space bonus), classifies planar triangles to the cheaper side and
// makes perfect splits: a triangle straddling the plane is clipped to each child's cell and
// keeps the clipped part's box. It stops by cost, at depth 8 + 1.3 log2 N (at most kMaxKdDepth)
// and when the references reach kKdMaxReferences times the triangles. Single threaded, so the tree
// is the same for any thread count.
//
// The walk (walk_kd) is the front-to-back stack traversal with a t interval per node. A ray is
// taken as in a cell while it lies within a margin of the cell (kKdMargin of the coordinates'
// magnitude: far above the rounding of the triangle test and of the clipping), so a triangle
// that the float test hits is reached from some visited leaf even when its hit lies on a split
// plane, an edge or a vertex. Leaves are visited near first and a stacked node is skipped only
// when its entry distance lies beyond the best hit: a hit found in one leaf that lies beyond that
// leaf's interval (a triangle straddling into later cells) never ends the walk early, so the
// nearest hit is the one the BVH and brute force return.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/bounds.h"
#include "trace/ray.h"

namespace candela::trace {

constexpr float kKdTraversalCost = 15.0f;  // Wald and Havran's K_T and K_I
constexpr float kKdIntersectCost = 20.0f;
constexpr float kKdEmptyBonus = 0.8f;    // lambda: cost factor of a split cutting off empty space
constexpr int kMaxKdDepth = 48;          // 8 + 1.3 log2 N reaches it at N ~ 2^30
constexpr size_t kKdMaxReferences = 16;  // references per triangle, at most (memory bound)
constexpr float kKdMargin = 1e-5f;       // of max |coordinate| of the ray's origin and the mesh
constexpr float kKdStopSlack = 1e-4f;    // relative: a node is skipped when t_near beyond it

// Wald's node: word 0 is (payload << 2) | kind, kind 0..2 the split axis of an interior node and
// 3 a leaf; an interior node's payload is the index of its left child (the right one follows it)
// and word 1 its split position; a leaf's payload is its item count and word 1 its first item.
struct KdNode {
  uint32_t bits = 3;
  uint32_t word = 0;
  bool leaf() const { return (bits & 3) == 3; }
  int axis() const { return static_cast<int>(bits & 3); }
  uint32_t payload() const { return bits >> 2; }
  float split() const { return std::bit_cast<float>(word); }
};
static_assert(sizeof(KdNode) == 8, "kd-tree nodes are 8 bytes");

struct KdBuildStats {
  size_t nodes = 0, leaves = 0, empty_leaves = 0, max_depth = 0, references = 0;
  size_t clipped = 0;         // straddling triangles clipped to a child's cell
  bool memory_bound = false;  // the reference bound stopped some splits
  double sah_cost = 0;        // expected cost of a ray through the root (areas relative to it)
};

struct KdTree {
  Bounds3 bounds;
  float magnitude = 0;          // max |coordinate| of the bounds (the margin's scale)
  std::vector<KdNode> nodes;    // empty when there are no triangles; root at 0
  std::vector<uint32_t> items;  // triangle indices, leaf by leaf
  KdBuildStats stats;
  int depth_limit = 0;
};

// The depth limit for n triangles: 8 + 1.3 log2 n, at most kMaxKdDepth.
int kd_depth_limit(size_t n);

KdTree build_kd_tree(std::span<const Vec3> triangle_vertices);

// Calls visit(items, count) for each leaf the ray may hit for t in (0, t_max], near first; visit
// may lower t_max and returns true to stop.
template <class Visit>
void walk_kd(const KdTree& k, Vec3 o, Vec3 d, const float& t_max, Visit&& visit) {
  if (k.nodes.empty()) return;
  const float om = std::fmax(std::fabs(o.x), std::fmax(std::fabs(o.y), std::fabs(o.z)));
  const float margin = kKdMargin * (om + k.magnitude);
  const Vec3 inv{1.0f / d.x, 1.0f / d.y, 1.0f / d.z};
  float t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    float tn = (k.bounds.lo[a] - margin - o[a]) * inv[a];
    float tf = (k.bounds.hi[a] + margin - o[a]) * inv[a];
    if (tn > tf) std::swap(tn, tf);
    // A NaN (a parallel ray on a slab plane) leaves the interval as is.
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
  }
  if (!(t0 <= t1)) return;
  struct Entry {
    uint32_t node;
    float t0, t1;
  };
  Entry stack[kMaxKdDepth + 1];
  int sp = 0;
  uint32_t i = 0;
  for (;;) {
    const KdNode* n = &k.nodes[i];
    while (!n->leaf()) {
      const int a = n->axis();
      const float p = n->split();
      const uint32_t left = n->payload();
      // The t ranges in which the ray lies on the left of p + margin and on the right of
      // p - margin (comparisons written so that a NaN keeps the wider range).
      float l0 = t0, l1 = t1, r0 = t0, r1 = t1;
      bool go_left, go_right, left_first;
      if (d[a] > 0) {
        const float tl = (p + margin - o[a]) * inv[a], tr = (p - margin - o[a]) * inv[a];
        l1 = tl < l1 ? tl : l1;
        r0 = tr > r0 ? tr : r0;
        go_left = l0 <= l1, go_right = r0 <= r1, left_first = true;
      } else if (d[a] < 0) {
        const float tl = (p + margin - o[a]) * inv[a], tr = (p - margin - o[a]) * inv[a];
        l0 = tl > l0 ? tl : l0;
        r1 = tr < r1 ? tr : r1;
        go_left = l0 <= l1, go_right = r0 <= r1, left_first = false;
      } else {
        go_left = o[a] <= p + margin, go_right = o[a] >= p - margin, left_first = true;
      }
      if (go_left && go_right) {
        if (left_first) {
          stack[sp++] = {left + 1, r0, r1};
          i = left, t0 = l0, t1 = l1;
        } else {
          stack[sp++] = {left, l0, l1};
          i = left + 1, t0 = r0, t1 = r1;
        }
      } else if (go_left) {
        i = left, t0 = l0, t1 = l1;
      } else if (go_right) {
        i = left + 1, t0 = r0, t1 = r1;
      } else {
        break;  // numerically empty on both sides: nothing below
      }
      n = &k.nodes[i];
    }
    if (n->leaf() && n->payload() > 0 && visit(k.items.data() + n->word, n->payload())) return;
    for (;;) {
      if (sp == 0) return;
      const Entry& e = stack[--sp];
      if (e.t0 * (1 - kKdStopSlack) <= t_max) {
        i = e.node, t0 = e.t0, t1 = e.t1;
        break;
      }
    }
  }
}

}  // namespace candela::trace
