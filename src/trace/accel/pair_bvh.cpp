// Conversion of a Bvh into pair nodes (see pair_bvh.h): interior nodes are numbered in their
// depth-first order, then each copies its two children's boxes and names them.
#include "trace/accel/pair_bvh.h"

namespace candela::trace {

PairBvh make_pair_bvh(const Bvh& bvh) {
  PairBvh p;
  if (bvh.nodes.empty()) return p;
  if (bvh.nodes[0].count > 0) {
    p.root_count = bvh.nodes[0].count;
    return p;
  }
  std::vector<uint32_t> pair_of(bvh.nodes.size(), 0);
  uint32_t interior = 0;
  for (size_t i = 0; i < bvh.nodes.size(); ++i)
    if (bvh.nodes[i].count == 0) pair_of[i] = interior++;
  p.nodes.resize(interior);
  for (size_t i = 0; i < bvh.nodes.size(); ++i) {
    const BvhNode& n = bvh.nodes[i];
    if (n.count > 0) continue;
    PairNode& out = p.nodes[pair_of[i]];
    const uint32_t kids[2] = {static_cast<uint32_t>(i + 1), n.offset};
    for (int c = 0; c < 2; ++c) {
      const BvhNode& k = bvh.nodes[kids[c]];
      for (int a = 0; a < 3; ++a) {
        out.b[4 * a + c] = k.lo[a];
        out.b[4 * a + 2 + c] = k.hi[a];
      }
      out.child[c] = k.count > 0 ? k.offset : pair_of[kids[c]];
      out.count[c] = k.count;
    }
  }
  return p;
}

}  // namespace candela::trace
