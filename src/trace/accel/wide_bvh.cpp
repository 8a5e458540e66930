// Collapse of a binary Bvh into 4-wide nodes (see wide_bvh.h). Each wide node starts from the
// two children of a binary interior node and keeps replacing its largest-area interior child by
// that child's two children while a slot is free, so the wide node's children are subtrees of
// the binary tree in their left-to-right order; nodes are emitted depth-first, and each leaf's
// triangles go into the next Triangle4 blocks as the leaf is met, lanes past the leaf's count
// repeating its last triangle.
#include "trace/accel/wide_bvh.h"

#include <algorithm>
#include <array>

namespace candela::trace {
namespace {

float half_area(const BvhNode& n) {
  const Vec3 d = n.hi - n.lo;
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

struct Collapser {
  const std::vector<BvhNode>& in;
  std::span<const float> coords;
  WideBvh& out;

  uint32_t pack_leaf(uint32_t first, uint32_t count) {
    const uint32_t block = static_cast<uint32_t>(out.triangles.size());
    for (uint32_t b = 0; b < triangle4_blocks(count); ++b) {
      Triangle4 q;
      for (uint32_t lane = 0; lane < 4; ++lane) {
        const float* p = &coords[9 * size_t(first + std::min(4 * b + lane, count - 1))];
        for (int v = 0; v < 3; ++v)
          for (int a = 0; a < 3; ++a) q.p[v][a][lane] = p[3 * v + a];
      }
      out.triangles.push_back(q);
    }
    return block;
  }

  // Emits the wide node for binary interior node i; returns its index.
  uint32_t emit(uint32_t i) {
    std::array<uint32_t, kWideBvhWidth> kids{i + 1, in[i].offset};
    int n = 2;
    while (n < kWideBvhWidth) {
      int open = -1;
      for (int c = 0; c < n; ++c)
        if (in[kids[c]].count == 0 &&
            (open < 0 || half_area(in[kids[c]]) > half_area(in[kids[open]])))
          open = c;
      if (open < 0) break;
      const uint32_t k = kids[open];
      for (int c = n; c > open + 1; --c) kids[c] = kids[c - 1];
      kids[open] = k + 1;
      kids[open + 1] = in[k].offset;
      ++n;
    }
    const uint32_t id = static_cast<uint32_t>(out.nodes.size());
    out.nodes.push_back({});
    WideNode w;
    for (int c = 0; c < kWideBvhWidth; ++c) {
      for (int a = 0; a < 3; ++a) {  // an empty box: no ray meets it
        w.b[8 * a + c] = kInfinity;
        w.b[8 * a + 4 + c] = -kInfinity;
      }
      w.child[c] = 0;
      w.count[c] = 0;
    }
    for (int c = 0; c < n; ++c) {
      const BvhNode& k = in[kids[c]];
      for (int a = 0; a < 3; ++a) {
        w.b[8 * a + c] = k.lo[a];
        w.b[8 * a + 4 + c] = k.hi[a];
      }
      w.used |= 1u << c;
      if (k.count > 0) {
        w.leaves |= 1u << c;
        w.child[c] = pack_leaf(k.offset, k.count);
        w.count[c] = k.count;
      } else {
        w.child[c] = emit(kids[c]);
      }
    }
    out.nodes[id] = w;
    return id;
  }
};

}  // namespace

WideBvh make_wide_bvh(const Bvh& bvh, std::span<const float> coords) {
  WideBvh w;
  if (bvh.nodes.empty()) return w;
  if (bvh.nodes[0].count > 0) {
    w.root_count = bvh.nodes[0].count;
    return w;
  }
  w.nodes.reserve(bvh.nodes.size() / 3 + 1);
  w.triangles.reserve(bvh.nodes.size() / 2 + 1);
  Collapser{bvh.nodes, coords, w}.emit(0);
  return w;
}

}  // namespace candela::trace
