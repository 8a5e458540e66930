// Collapse of a binary Bvh into 8-wide nodes (see wide_bvh.h) by dynamic programming over the
// binary tree (Ylitie, Karras and Laine 2017, "Efficient incoherent ray traversal on GPUs
// through compressed wide BVHs", section 3.1). For every binary node n and k = 1..8, D(n, k) is
// the least SAH cost of representing n's subtree by at most k roots, each a leaf or a wide node:
//   leaf(n)  = A(n) kBlockCost blocks(n), if n holds at most kMaxLeafPrimitives;
//   node(n)  = A(n) kNodeCost + min over j of D(left, j) + D(right, 8 - j);
//   D(n, 1)  = min(leaf(n), node(n));
//   D(n, k)  = min(D(n, 1), min over j of D(left, j) + D(right, k - j)).
// A wide node's children are then the roots its choice of j names, recursively; they are
// subtrees of the binary tree in their left-to-right order. Nodes are emitted depth-first, and
// each leaf's lanes go into the next blocks as the leaf is met, lanes past the leaf's count
// repeating its last primitive. Every choice is a comparison of float sums computed in one order,
// so the collapse is as deterministic as the binary tree.
#include "trace/accel/wide_bvh.h"

#include <array>
#include <cassert>

#include "trace/accel/bvh_build.h"

namespace candela::trace {
namespace {

// Costs per unit of area relative to the root's, of one wide node (its test of all eight boxes
// at once, its stack and its 256 bytes) and of one block's test (four triangles at once). Ray
// rates on the benchmark meshes hardly move between 0.5 and 4 for the node; 2 gives 30% fewer
// nodes than 1 (less memory) with 7.4 children a node on average.
constexpr float kNodeCost = 2.0f;
constexpr float kBlockCost = 1.0f;
constexpr uint32_t kMaxLeafPrimitives = 16;
static_assert(triangle4_blocks(kMaxLeafPrimitives) <= kMaxLeafBlocks);

constexpr int kW = kWideBvhWidth;

struct Choice {
  float cost[kW + 1];             // cost[k]: D(n, k), k = 1..8
  uint8_t split[kW + 1];          // 0: one root (n itself), else j roots from the left child
  uint8_t node_split = 0;         // j of node(n)
  bool leaf = false;              // n itself is a leaf (else a wide node)
  uint32_t first = 0, count = 0;  // n's primitives, contiguous in the order
};

struct Collapser {
  const Bvh& in;
  WideBvh& out;
  bool instances;              // leaves are the binary tree's, named as ranges of its order
  std::vector<Choice> choice;  // per binary node
  float inv_root = 1;

  // A leaf's cost: its blocks for triangles, its primitives for instances.
  float leaf_cost(uint32_t n, uint32_t count) const {
    return area(n) * kBlockCost * float(instances ? count : triangle4_blocks(count));
  }

  float area(uint32_t n) const { return half_area(in.nodes[n].lo, in.nodes[n].hi) * inv_root; }

  void solve(uint32_t n) {
    Choice& c = choice[n];
    const BvhNode& b = in.nodes[n];
    if (b.count > 0) {
      c.first = b.offset, c.count = b.count;
      c.leaf = true;
      const float leaf = leaf_cost(n, b.count);
      for (int k = 1; k <= kW; ++k) c.cost[k] = leaf, c.split[k] = 0;
      return;
    }
    const uint32_t l = n + 1, r = b.offset;
    solve(l);
    solve(r);
    const Choice &cl = choice[l], &cr = choice[r];
    c.first = cl.first, c.count = cl.count + cr.count;
    float node = kInfinity;
    for (int j = 1; j < kW; ++j) {
      const float s = cl.cost[j] + cr.cost[kW - j];
      if (s < node) node = s, c.node_split = static_cast<uint8_t>(j);
    }
    node += area(n) * kNodeCost;
    const float leaf =
        !instances && c.count <= kMaxLeafPrimitives ? leaf_cost(n, c.count) : kInfinity;
    c.leaf = leaf <= node;
    c.cost[1] = c.leaf ? leaf : node;
    c.split[1] = 0;
    for (int k = 2; k <= kW; ++k) {
      c.cost[k] = c.cost[1];
      c.split[k] = 0;
      for (int j = 1; j < k; ++j) {
        const float s = cl.cost[j] + cr.cost[k - j];
        if (s < c.cost[k]) c.cost[k] = s, c.split[k] = static_cast<uint8_t>(j);
      }
    }
  }

  // The roots D(n, k) chose, left to right.
  void roots(uint32_t n, int k, std::array<uint32_t, kW>& list, int& size) const {
    const Choice& c = choice[n];
    if (c.split[k] == 0) {
      list[size++] = n;
      return;
    }
    roots(n + 1, c.split[k], list, size);
    roots(in.nodes[n].offset, k - c.split[k], list, size);
  }

  uint32_t pack_leaf(uint32_t n) {
    const Choice& c = choice[n];
    if (instances) return make_leaf_ref(c.first, c.count);
    const uint32_t first = static_cast<uint32_t>(out.blocks());
    const uint32_t blocks = triangle4_blocks(c.count);
    assert(blocks >= 1 && blocks <= kMaxLeafBlocks);
    for (uint32_t lane = 0; lane < 4 * blocks; ++lane)
      out.lanes.push_back(c.first + std::min(lane, c.count - 1));
    return make_leaf_ref(first, blocks);
  }

  static WideNode empty_node() {
    WideNode w;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < kW; ++c) w.b[2 * a][c] = kInfinity, w.b[2 * a + 1][c] = -kInfinity;
    for (uint32_t& c : w.child) c = 0;
    return w;
  }

  void set_slot(WideNode& w, int c, uint32_t n) {
    const BvhNode& k = in.nodes[n];
    for (int a = 0; a < 3; ++a) w.b[2 * a][c] = k.lo[a], w.b[2 * a + 1][c] = k.hi[a];
    w.used |= 1u << c;
  }

  // Emits the wide node for binary node n (a node by its choice); returns its index.
  uint32_t emit(uint32_t n) {
    std::array<uint32_t, kW> kids{};
    int size = 0;
    const int j = choice[n].node_split;
    roots(n + 1, j, kids, size);
    roots(in.nodes[n].offset, kW - j, kids, size);
    const uint32_t id = static_cast<uint32_t>(out.nodes.size());
    out.nodes.push_back({});
    WideNode w = empty_node();
    for (int c = 0; c < size; ++c) {
      set_slot(w, c, kids[c]);
      const bool leaf = choice[kids[c]].leaf;
      w.child[c] = leaf ? pack_leaf(kids[c]) : emit(kids[c]);
      if (leaf) w.leaves |= 1u << c;
    }
    out.nodes[id] = w;
    return id;
  }
};

}  // namespace

namespace {

WideBvh collapse(const Bvh& bvh, bool instances) {
  WideBvh w;
  if (bvh.nodes.empty()) return w;
  Collapser c{bvh, w, instances, std::vector<Choice>(bvh.nodes.size()), 1};
  c.inv_root = 1.0f / std::max(half_area(bvh.nodes[0].lo, bvh.nodes[0].hi), 1e-30f);
  c.solve(0);
  w.lanes.reserve(bvh.order.size() + bvh.order.size() / 2 + 8);
  w.nodes.reserve(bvh.order.size() / 16 + 1);
  if (c.choice[0].leaf) {  // small enough to be one leaf: node 0 holds it alone
    w.nodes.push_back(Collapser::empty_node());
    c.set_slot(w.nodes[0], 0, 0);
    w.nodes[0].child[0] = c.pack_leaf(0);
    w.nodes[0].leaves = 1;
    return w;
  }
  c.emit(0);
  return w;
}

}  // namespace

WideBvh make_wide_bvh(const Bvh& bvh) {
  return collapse(bvh, false);
}

WideBvh make_wide_instance_bvh(const Bvh& bvh) {
  return collapse(bvh, true);
}

}  // namespace candela::trace
