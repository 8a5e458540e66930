// Binned SAH build (Wald 2007) into a temporary tree with explicit children, then flattened
// depth-first into 32-byte nodes. Per node: bin the primitive centroids into kSahBins slots
// along each axis, sweep the bins for the cheapest split under the SAH, and make a leaf when
// that is no cheaper than intersecting every primitive (and the node is small enough). Below
// depth kMedianDepth, or when binning cannot separate the centroids, the node is split at the
// median along its widest axis instead, which bounds the depth by kMaxBvhDepth.
#include "trace/accel/bvh_build.h"

#include <algorithm>
#include <cassert>

#include "core/timer.h"

namespace candela::trace {
namespace {

constexpr uint32_t kNoChild = UINT32_MAX;
// From this depth on every split is a median split: 32 more levels hold 2^32 primitives.
constexpr int kMedianDepth = kMaxBvhDepth - 32;

inline float area(const Bounds3& b) {
  if (b.empty()) return 0;
  const Vec3 d = b.diagonal();
  return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}
// Boxes here are finite (the callers drop the rest), so plain comparisons replace fmin/fmax.
inline float lo_of(float a, float b) {
  return b < a ? b : a;
}
inline float hi_of(float a, float b) {
  return b > a ? b : a;
}
inline Bounds3 merge(Bounds3 a, const Bounds3& b) {
  a.lo = {lo_of(a.lo.x, b.lo.x), lo_of(a.lo.y, b.lo.y), lo_of(a.lo.z, b.lo.z)};
  a.hi = {hi_of(a.hi.x, b.hi.x), hi_of(a.hi.y, b.hi.y), hi_of(a.hi.z, b.hi.z)};
  return a;
}

struct TmpNode {
  Bounds3 bounds;
  uint32_t left = kNoChild, right = kNoChild;  // interior: children in the same tree
  uint32_t first = 0, count = 0;               // leaf: range of `order`
  uint32_t subtree = kNoChild;                 // top tree: index of a separately built subtree
  uint8_t axis = 0;
};

struct Builder {
  std::span<const Bounds3> bounds;
  std::vector<Vec3> centroids;
  std::vector<uint32_t>& order;

  // Splits [begin, end) in place and returns the split position and axis, or begin when the
  // range should be a leaf.
  uint32_t split(uint32_t begin, uint32_t end, int depth, const Bounds3& node_bounds,
                 uint8_t& axis_out) {
    const uint32_t n = end - begin;
    if (n <= 1) return begin;
    Bounds3 cb;
    for (uint32_t i = begin; i < end; ++i) {
      const Vec3 c = centroids[order[i]];
      cb = merge(cb, Bounds3{c, c});
    }
    const Vec3 ext = cb.diagonal();
    int widest = 0;
    if (ext.y > ext[widest]) widest = 1;
    if (ext.z > ext[widest]) widest = 2;
    if (!(ext[widest] > 0)) {  // all centroids coincide: no split separates them
      if (n <= kMaxLeafSize) return begin;
      axis_out = static_cast<uint8_t>(widest);
      return begin + n / 2;
    }
    const auto median_split = [&] {
      axis_out = static_cast<uint8_t>(widest);
      const uint32_t mid = begin + n / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](uint32_t a, uint32_t b) {
                         return centroids[a][widest] < centroids[b][widest] ||
                                (centroids[a][widest] == centroids[b][widest] && a < b);
                       });
      return mid;
    };
    if (depth >= kMedianDepth) return median_split();

    struct Bin {
      Bounds3 b;
      uint32_t n = 0;
    };
    float best_cost = kInfinity;
    int best_axis = -1, best_bin = 0;
    // Small nodes need no more bins than primitives.
    const int nb = static_cast<int>(std::min<uint32_t>(kSahBins, std::max<uint32_t>(n, 2)));
    const float inv_area = 1.0f / std::max(area(node_bounds), 1e-30f);
    for (int a = 0; a < 3; ++a) {
      if (!(ext[a] > 0)) continue;
      Bin bins[kSahBins];
      const float scale = nb / ext[a];
      for (uint32_t i = begin; i < end; ++i) {
        const uint32_t p = order[i];
        int b = static_cast<int>((centroids[p][a] - cb.lo[a]) * scale);
        b = std::clamp(b, 0, nb - 1);
        bins[b].b = merge(bins[b].b, bounds[p]);
        ++bins[b].n;
      }
      float right_area[kSahBins];
      uint32_t right_n[kSahBins];
      Bounds3 acc;
      uint32_t cnt = 0;
      for (int b = nb - 1; b > 0; --b) {
        acc = merge(acc, bins[b].b);
        cnt += bins[b].n;
        right_area[b] = area(acc);
        right_n[b] = cnt;
      }
      acc = Bounds3{};
      cnt = 0;
      for (int b = 1; b < nb; ++b) {  // split between bins b - 1 and b
        acc = merge(acc, bins[b - 1].b);
        cnt += bins[b - 1].n;
        if (cnt == 0 || right_n[b] == 0) continue;
        const float cost = kTraversalCost + kIntersectCost *
                                                (area(acc) * cnt + right_area[b] * right_n[b]) *
                                                inv_area;
        if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = b;
      }
    }
    if (best_axis < 0) return median_split();
    if (n <= kMaxLeafSize && best_cost >= kIntersectCost * n) return begin;
    const int a = best_axis;
    const float scale = nb / ext[a];
    const auto mid_it = std::partition(order.begin() + begin, order.begin() + end, [&](uint32_t p) {
      const int b = std::clamp(static_cast<int>((centroids[p][a] - cb.lo[a]) * scale), 0, nb - 1);
      return b < best_bin;
    });
    const uint32_t mid = static_cast<uint32_t>(mid_it - order.begin());
    if (mid == begin || mid == end) return median_split();
    axis_out = static_cast<uint8_t>(a);
    return mid;
  }

  Bounds3 range_bounds(uint32_t begin, uint32_t end) const {
    Bounds3 b;
    for (uint32_t i = begin; i < end; ++i) b = merge(b, bounds[order[i]]);
    return b;
  }

  // Builds [begin, end) completely into `out`; returns the root's index.
  uint32_t build(uint32_t begin, uint32_t end, int depth, std::vector<TmpNode>& out) {
    const uint32_t id = static_cast<uint32_t>(out.size());
    out.push_back({});
    out[id].bounds = range_bounds(begin, end);
    uint8_t axis = 0;
    const uint32_t mid = split(begin, end, depth, out[id].bounds, axis);
    if (mid == begin) {
      out[id].first = begin;
      out[id].count = end - begin;
      return id;
    }
    out[id].axis = axis;
    const uint32_t l = build(begin, mid, depth + 1, out);
    const uint32_t r = build(mid, end, depth + 1, out);
    out[id].left = l;
    out[id].right = r;
    return id;
  }

  struct Task {
    uint32_t begin, end;
    int depth;
  };
  // The top of the tree: ranges of at most kParallelSubtree primitives become tasks.
  uint32_t build_top(uint32_t begin, uint32_t end, int depth, std::vector<TmpNode>& out,
                     std::vector<Task>& tasks) {
    if (end - begin <= kParallelSubtree) {
      const uint32_t id = static_cast<uint32_t>(out.size());
      out.push_back({});
      out[id].subtree = static_cast<uint32_t>(tasks.size());
      tasks.push_back({begin, end, depth});
      return id;
    }
    const uint32_t id = static_cast<uint32_t>(out.size());
    out.push_back({});
    out[id].bounds = range_bounds(begin, end);
    uint8_t axis = 0;
    const uint32_t mid = split(begin, end, depth, out[id].bounds, axis);
    assert(mid != begin);  // large ranges always split
    out[id].axis = axis;
    const uint32_t l = build_top(begin, mid, depth + 1, out, tasks);
    const uint32_t r = build_top(mid, end, depth + 1, out, tasks);
    out[id].left = l;
    out[id].right = r;
    return id;
  }
};

struct Flattener {
  const std::vector<TmpNode>& top;
  const std::vector<std::vector<TmpNode>>& subtrees;
  std::vector<BvhNode>& nodes;
  BvhBuildStats& stats;
  float inv_root_area;

  void emit(const std::vector<TmpNode>& tree, uint32_t i, size_t depth) {
    const TmpNode& t = tree[i];
    if (t.subtree != kNoChild) {
      emit(subtrees[t.subtree], 0, depth);
      return;
    }
    const uint32_t id = static_cast<uint32_t>(nodes.size());
    nodes.push_back({});
    nodes[id].lo = t.bounds.lo;
    nodes[id].hi = t.bounds.hi;
    const double rel = area(t.bounds) * inv_root_area;
    stats.max_depth = std::max(stats.max_depth, depth);
    if (t.left == kNoChild) {
      nodes[id].offset = t.first;
      nodes[id].count = static_cast<uint16_t>(t.count);
      ++stats.leaves;
      stats.sah_cost += rel * kIntersectCost * t.count;
      return;
    }
    stats.sah_cost += rel * kTraversalCost;
    nodes[id].axis = t.axis;
    emit(tree, t.left, depth + 1);
    nodes[id].offset = static_cast<uint32_t>(nodes.size());
    emit(tree, t.right, depth + 1);
  }
};

}  // namespace

Bvh build_bvh(std::span<const Bounds3> prim_bounds, parallel::Executor& executor,
              BvhBuildStats* stats_out) {
  Stopwatch sw;
  Bvh bvh;
  BvhBuildStats stats;
  const uint32_t n = static_cast<uint32_t>(prim_bounds.size());
  if (n > 0) {
    bvh.order.resize(n);
    for (uint32_t i = 0; i < n; ++i) bvh.order[i] = i;
    Builder b{prim_bounds, std::vector<Vec3>(n), bvh.order};
    for (uint32_t i = 0; i < n; ++i) b.centroids[i] = prim_bounds[i].center();
    std::vector<TmpNode> top;
    std::vector<Builder::Task> tasks;
    b.build_top(0, n, 0, top, tasks);
    std::vector<std::vector<TmpNode>> subtrees(tasks.size());
    executor.parallel_for(tasks.size(), 1, [&](size_t lo, size_t hi) {
      for (size_t t = lo; t < hi; ++t) {
        subtrees[t].reserve(2 * (tasks[t].end - tasks[t].begin) / 2 + 1);
        b.build(tasks[t].begin, tasks[t].end, tasks[t].depth, subtrees[t]);
      }
    });
    size_t total = top.size();
    for (const auto& s : subtrees) total += s.size();
    bvh.nodes.reserve(total);
    const Bounds3 root = top[0].subtree != kNoChild ? subtrees[0][0].bounds : top[0].bounds;
    Flattener f{top, subtrees, bvh.nodes, stats, 1.0f / std::max(area(root), 1e-30f)};
    f.emit(top, 0, 0);
    stats.nodes = bvh.nodes.size();
  }
  stats.ms = sw.milliseconds();
  if (stats_out) *stats_out = stats;
  return bvh;
}

}  // namespace candela::trace
