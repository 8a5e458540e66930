// Collapse of a binary Bvh into 8-wide nodes (see wide_bvh.h). Each wide node starts from the
// two children of a binary interior node and keeps replacing its largest-area interior child by
// that child's two children while a slot is free, so the wide node's children are subtrees of
// the binary tree in their left-to-right order; nodes are emitted depth-first, and each leaf's
// lanes go into the next blocks as the leaf is met, lanes past the leaf's count repeating its
// last primitive.
#include "trace/accel/wide_bvh.h"

#include <array>
#include <cassert>

#include "trace/accel/bvh_build.h"

namespace candela::trace {
namespace {

constexpr uint32_t kMergedLeaf = 4;

struct Collapser {
  const Bvh& in;
  WideBvh& out;

  // The primitives of binary subtree i, which are contiguous in the order: from its leftmost
  // leaf's first to its rightmost leaf's last.
  void prims(uint32_t i, uint32_t& first, uint32_t& count) const {
    uint32_t l = i, r = i;
    while (in.nodes[l].count == 0) l = l + 1;
    while (in.nodes[r].count == 0) r = in.nodes[r].offset;
    first = in.nodes[l].offset;
    count = in.nodes[r].offset + in.nodes[r].count - first;
  }

  // A subtree that fits one block becomes one leaf: one test instead of nodes and
  // half-empty blocks.
  bool is_leaf(uint32_t i) const {
    if (in.nodes[i].count > 0) return true;
    uint32_t first, count;
    prims(i, first, count);
    return count <= kMergedLeaf;
  }

  uint32_t pack_leaf(uint32_t i) {
    uint32_t prim, count;
    prims(i, prim, count);
    const uint32_t first = static_cast<uint32_t>(out.blocks());
    const uint32_t blocks = triangle4_blocks(count);
    assert(blocks >= 1 && blocks <= kMaxLeafBlocks);
    for (uint32_t lane = 0; lane < 4 * blocks; ++lane)
      out.lanes.push_back(prim + std::min(lane, count - 1));
    return make_leaf_ref(first, blocks);
  }

  void set_slot(WideNode& w, int c, uint32_t binary) {
    const BvhNode& k = in.nodes[binary];
    for (int a = 0; a < 3; ++a) w.b[2 * a][c] = k.lo[a], w.b[2 * a + 1][c] = k.hi[a];
    w.used |= 1u << c;
  }

  static WideNode empty_node() {
    WideNode w;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < kWideBvhWidth; ++c)
        w.b[2 * a][c] = kInfinity, w.b[2 * a + 1][c] = -kInfinity;
    for (uint32_t& c : w.child) c = 0;
    return w;
  }

  // Emits the wide node for binary interior node i; returns its index.
  uint32_t emit(uint32_t i) {
    std::array<uint32_t, kWideBvhWidth> kids{i + 1, in.nodes[i].offset};
    int n = 2;
    while (n < kWideBvhWidth) {
      int open = -1;
      float open_area = 0;
      for (int c = 0; c < n; ++c) {
        const BvhNode& k = in.nodes[kids[c]];
        if (is_leaf(kids[c])) continue;
        const float a = half_area(k.lo, k.hi);
        if (open < 0 || a > open_area) open = c, open_area = a;
      }
      if (open < 0) break;
      const uint32_t k = kids[open];
      for (int c = n; c > open + 1; --c) kids[c] = kids[c - 1];
      kids[open] = k + 1;
      kids[open + 1] = in.nodes[k].offset;
      ++n;
    }
    const uint32_t id = static_cast<uint32_t>(out.nodes.size());
    out.nodes.push_back({});
    WideNode w = empty_node();
    for (int c = 0; c < n; ++c) {
      set_slot(w, c, kids[c]);
      w.child[c] = is_leaf(kids[c]) ? pack_leaf(kids[c]) : emit(kids[c]);
    }
    out.nodes[id] = w;
    return id;
  }
};

}  // namespace

WideBvh make_wide_bvh(const Bvh& bvh) {
  WideBvh w;
  if (bvh.nodes.empty()) return w;
  w.lanes.reserve(bvh.order.size() + bvh.order.size() / 2 + 8);
  Collapser c{bvh, w};
  if (c.is_leaf(0)) {  // the root is a leaf: node 0 holds it alone
    w.nodes.push_back(Collapser::empty_node());
    c.set_slot(w.nodes[0], 0, 0);
    w.nodes[0].child[0] = c.pack_leaf(0);
    return w;
  }
  w.nodes.reserve(bvh.order.size() / 8 + 1);
  c.emit(0);
  return w;
}

}  // namespace candela::trace
