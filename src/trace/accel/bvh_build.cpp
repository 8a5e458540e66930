// Binned SAH build (see bvh_build.h), written over Highway and compiled for every target (boxes
// are four-lane vectors: min, max and the bin indices of all three axes at once); only exact
// operations (min, max, integer counts) and the same float operations on every target decide
// the tree, so it is the same on every ISA too. Primitives are 32-byte references (box and
// index) that each node partitions in place, so every pass reads memory in order. Per node: one
// pass bins the references by centroid into kSahBins slots along all three axes (box and count
// per slot), a sweep of the bins finds the cheapest split under the SAH, and one more pass
// partitions the references by the bins they were given and gathers the two children's centroid
// bounds (their boxes are their bins' boxes). A node
// becomes a leaf when the split is no cheaper than intersecting every primitive (and it is small
// enough). Below depth kMedianDepth, or when binning cannot separate the centroids, the node is
// split at the median along its widest axis instead, which bounds the depth by kMaxBvhDepth.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "trace/accel/bvh_build.cpp"
#include "trace/accel/bvh_build.h"

#include <hwy/foreach_target.h>  // must precede highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/timer.h"

HWY_BEFORE_NAMESPACE();
namespace candela::trace {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// From this depth on every split is a median split: 32 more levels hold 2^32 primitives.
constexpr int kMedianDepth = kMaxBvhDepth - 32;
constexpr size_t kChunk = 16384;  // primitives per chunk of a parallel pass

using D4 = hn::CappedTag<float, 4>;

// x, y, z and an unused fourth lane (a reference keeps its index there). Trivial, so that bins
// are set up only as far as a node uses them.
struct alignas(16) Box {
  float lo[4];
  float hi[4];
};
constexpr Box kEmptyBox{{kInfinity, kInfinity, kInfinity, 0},
                        {-kInfinity, -kInfinity, -kInfinity, 0}};

HWY_INLINE void merge(Box& a, const float* lo, const float* hi) {
  const D4 d;
  for (size_t i = 0; i < 4; i += hn::Lanes(d)) {
    hn::Store(hn::Min(hn::Load(d, a.lo + i), hn::Load(d, lo + i)), d, a.lo + i);
    hn::Store(hn::Max(hn::Load(d, a.hi + i), hn::Load(d, hi + i)), d, a.hi + i);
  }
}
HWY_INLINE void merge(Box& a, const Box& b) {
  merge(a, b.lo, b.hi);
}
HWY_INLINE void extend(Box& a, const float* p) {
  merge(a, p, p);
}

HWY_INLINE float half_area(const Box& b) {
  if (b.lo[0] > b.hi[0]) return 0;
  const float dx = b.hi[0] - b.lo[0], dy = b.hi[1] - b.lo[1], dz = b.hi[2] - b.lo[2];
  return dx * dy + dy * dz + dz * dx;
}

struct alignas(16) PrimRef {
  float lo[4];  // lo[3]: the primitive's index, as bits
  float hi[4];  // hi[3]: the bins of the last binning pass, one byte an axis
  uint32_t id() const {
    uint32_t i;
    std::memcpy(&i, &lo[3], sizeof i);
    return i;
  }
  int bin(int axis) const {
    uint8_t b[4];
    std::memcpy(b, &hi[3], sizeof b);
    return b[axis];
  }
};
static_assert(sizeof(PrimRef) == 32);
static_assert(kSahBins <= 256, "a bin index is a byte");

// Twice the centroid; the fourth lane is cleared first (it holds index and bin bits, which as
// floats are often denormal, and arithmetic on those is slow on some CPUs).
alignas(16) constexpr uint32_t kXyz[4] = {~0u, ~0u, ~0u, 0};
HWY_INLINE void centroid2(const PrimRef& p, float out[4]) {
  const D4 d;
  const hn::RebindToUnsigned<D4> du;
  for (size_t i = 0; i < 4; i += hn::Lanes(d)) {
    const auto xyz = hn::BitCast(d, hn::Load(du, kXyz + i));
    hn::Store(hn::Add(hn::And(hn::Load(d, p.lo + i), xyz), hn::And(hn::Load(d, p.hi + i), xyz)), d,
              out + i);
  }
}

struct Bins {
  Box box[3][kSahBins];
  uint32_t count[3][kSahBins];
  explicit Bins(int nb) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < nb; ++b) box[a][b] = kEmptyBox, count[a][b] = 0;
  }
  void merge_from(const Bins& o, int nb) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < nb; ++b) merge(box[a][b], o.box[a][b]), count[a][b] += o.count[a][b];
  }
};

// Bins references by centroid along each axis: trunc((c2 - lo) * scale), at most nb - 1 (the
// difference is never negative: lo is the least c2). Each reference keeps its three bins, which
// the partition then reads, so both passes agree on every reference.
struct alignas(16) Binner {
  float lo[4], scale[4];
  int nb;
  void add(Bins& bins, PrimRef* refs, size_t n) const {
    const D4 d;
    const int top = nb - 1;
    for (size_t i = 0; i < n; ++i) {
      PrimRef& p = refs[i];
      alignas(16) float f[4];
      centroid2(p, f);
      for (size_t l = 0; l < 4; l += hn::Lanes(d))
        hn::Store(hn::Mul(hn::Sub(hn::Load(d, f + l), hn::Load(d, lo + l)), hn::Load(d, scale + l)),
                  d, f + l);
      // Unrolled: this loop is the build's hottest.
      const int kx = std::min(static_cast<int>(f[0]), top),
                ky = std::min(static_cast<int>(f[1]), top),
                kz = std::min(static_cast<int>(f[2]), top);
      merge(bins.box[0][kx], p.lo, p.hi);
      merge(bins.box[1][ky], p.lo, p.hi);
      merge(bins.box[2][kz], p.lo, p.hi);
      ++bins.count[0][kx], ++bins.count[1][ky], ++bins.count[2][kz];
      const uint8_t b[4] = {static_cast<uint8_t>(kx), static_cast<uint8_t>(ky),
                            static_cast<uint8_t>(kz), 0};
      std::memcpy(&p.hi[3], b, sizeof b);
    }
  }
};

struct Range {
  uint32_t begin, end;
  Box bounds, centroids;  // centroids in c2 units
};

struct Split {
  uint32_t mid;  // == begin: make a leaf
  uint8_t axis = 0;
  Box left = kEmptyBox, right = kEmptyBox, left_c = kEmptyBox, right_c = kEmptyBox;
};

class Builder {
 public:
  Builder(std::vector<PrimRef>& refs, std::vector<BvhNode>& nodes, parallel::Executor& ex,
          BvhLeaves leaves)
      : refs_(refs),
        nodes_(nodes),
        ex_(ex),
        leaves_(leaves),
        scratch_(refs.size() > kParallelBinPrimitives ? refs.size() : 0) {}

  // Builds `r` into the region of slots starting at `slot`.
  void build(const Range& r, uint32_t slot, int depth) {
    BvhNode& node = nodes_[slot];
    node.lo = {r.bounds.lo[0], r.bounds.lo[1], r.bounds.lo[2]};
    node.hi = {r.bounds.hi[0], r.bounds.hi[1], r.bounds.hi[2]};
    const Split s = split(r, depth);
    if (s.mid == r.begin) {
      node.offset = r.begin;
      node.count = static_cast<uint16_t>(r.end - r.begin);
      return;
    }
    node.axis = s.axis;
    const uint32_t left_slot = slot + 1, right_slot = slot + 2 * (s.mid - r.begin);
    node.offset = right_slot;
    node.count = 0;
    const Range left{r.begin, s.mid, s.left, s.left_c}, right{s.mid, r.end, s.right, s.right_c};
    if (ex_.threads() > 1 && r.end - r.begin > kTaskPrimitives) {
      ex_.parallel_for(2, 1, [&](size_t lo, size_t hi) {
        for (size_t k = lo; k < hi; ++k)
          k == 0 ? build(left, left_slot, depth + 1) : build(right, right_slot, depth + 1);
      });
    } else {
      build(left, left_slot, depth + 1);
      build(right, right_slot, depth + 1);
    }
  }

 private:
  std::vector<PrimRef>& refs_;
  std::vector<BvhNode>& nodes_;
  parallel::Executor& ex_;
  BvhLeaves leaves_;
  std::vector<PrimRef> scratch_;  // the chunked partition's buffer

  // Large nodes take the chunked passes whatever the thread count (with one thread the chunks
  // run in turn), so the order they leave the references in never depends on it.
  static bool chunked(const Range& r) { return r.end - r.begin > kParallelBinPrimitives; }

  void bounds_of(uint32_t begin, uint32_t end, Box& box, Box& cen) const {
    for (uint32_t i = begin; i < end; ++i) {
      alignas(16) float c[4];
      centroid2(refs_[i], c);
      merge(box, refs_[i].lo, refs_[i].hi);
      extend(cen, c);
    }
  }

  Split median_split(const Range& r, int axis) {
    Split s;
    s.axis = static_cast<uint8_t>(axis);
    s.mid = r.begin + (r.end - r.begin) / 2;
    std::nth_element(refs_.begin() + r.begin, refs_.begin() + s.mid, refs_.begin() + r.end,
                     [axis](const PrimRef& a, const PrimRef& b) {
                       const float ca = a.lo[axis] + a.hi[axis], cb = b.lo[axis] + b.hi[axis];
                       return ca < cb || (ca == cb && a.id() < b.id());
                     });
    bounds_of(r.begin, s.mid, s.left, s.left_c);
    bounds_of(s.mid, r.end, s.right, s.right_c);
    return s;
  }

  Split split(const Range& r, int depth) {
    const uint32_t n = r.end - r.begin;
    Split leaf;
    leaf.mid = r.begin;
    if (n <= leaves_.min_split) return leaf;
    const Box& cb = r.centroids;
    float ext[3];
    for (int a = 0; a < 3; ++a) ext[a] = cb.hi[a] - cb.lo[a];
    int widest = 0;
    if (ext[1] > ext[widest]) widest = 1;
    if (ext[2] > ext[widest]) widest = 2;
    if (!(ext[widest] > 0)) {  // all centroids coincide: no split separates them
      if (n <= kMaxLeafSize) return leaf;
      return median_split(r, widest);
    }
    if (depth >= kMedianDepth) return median_split(r, widest);

    // Small nodes need no more bins than primitives.
    Binner binner;
    binner.nb = static_cast<int>(std::min<uint32_t>(kSahBins, std::max<uint32_t>(n, 2)));
    for (int a = 0; a < 4; ++a) {
      binner.lo[a] = a < 3 ? cb.lo[a] : 0;
      binner.scale[a] = a < 3 && ext[a] > 0 ? binner.nb / ext[a] : 0;
    }
    const int nb = binner.nb;
    Bins bins(nb);
    if (chunked(r)) {
      const size_t chunks = (n + kChunk - 1) / kChunk;
      std::vector<Bins> part(chunks, Bins(nb));
      ex_.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
        for (size_t c = lo; c < hi; ++c) {
          const size_t b = r.begin + c * kChunk, e = std::min<size_t>(r.end, b + kChunk);
          binner.add(part[c], refs_.data() + b, e - b);
        }
      });
      for (const Bins& p : part) bins.merge_from(p, nb);
    } else {
      binner.add(bins, refs_.data() + r.begin, n);
    }

    float best_cost = kInfinity;
    int best_axis = -1, best_bin = 0;
    const float inv_area = 1.0f / std::max(half_area(r.bounds), 1e-30f);
    for (int a = 0; a < 3; ++a) {
      if (!(ext[a] > 0)) continue;
      float right_area[kSahBins];
      uint32_t right_n[kSahBins];
      Box acc = kEmptyBox;
      uint32_t cnt = 0;
      for (int b = nb - 1; b > 0; --b) {
        merge(acc, bins.box[a][b]);
        cnt += bins.count[a][b];
        right_area[b] = half_area(acc);
        right_n[b] = cnt;
      }
      acc = kEmptyBox;
      cnt = 0;
      for (int b = 1; b < nb; ++b) {  // split between bins b - 1 and b
        merge(acc, bins.box[a][b - 1]);
        cnt += bins.count[a][b - 1];
        if (cnt == 0 || right_n[b] == 0) continue;
        const float cost =
            kTraversalCost +
            kIntersectCost * (half_area(acc) * cnt + right_area[b] * right_n[b]) * inv_area;
        if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = b;
      }
    }
    if (best_axis < 0) return median_split(r, widest);
    if (n <= leaves_.max_leaf && best_cost >= kIntersectCost * n) return leaf;

    Split s;
    s.axis = static_cast<uint8_t>(best_axis);
    for (int b = 0; b < nb; ++b) merge(b < best_bin ? s.left : s.right, bins.box[best_axis][b]);
    const auto goes_left = [&](const PrimRef& p) { return p.bin(best_axis) < best_bin; };
    s.mid = chunked(r) ? partition_chunked(r, goes_left, s) : partition(r, goes_left, s);
    if (s.mid == r.begin || s.mid == r.end) return median_split(r, widest);
    return s;
  }

  void extend_centroid(Box& cen, const PrimRef& p) const {
    alignas(16) float c[4];
    centroid2(p, c);
    extend(cen, c);
  }

  // In place (Hoare), gathering the two sides' centroid bounds on the way (their boxes are
  // their bins').
  template <class Pred>
  uint32_t partition(const Range& r, const Pred& goes_left, Split& s) {
    uint32_t i = r.begin, j = r.end;
    for (;;) {
      for (; i < j && goes_left(refs_[i]); ++i) extend_centroid(s.left_c, refs_[i]);
      for (; i < j && !goes_left(refs_[j - 1]); --j) extend_centroid(s.right_c, refs_[j - 1]);
      if (i >= j) return i;
      std::swap(refs_[i], refs_[j - 1]);
    }
  }

  // A stable partition over fixed chunks: each chunk counts its left references, the counts'
  // prefix sums place every chunk's references in the scratch buffer, which is copied back.
  template <class Pred>
  uint32_t partition_chunked(const Range& r, const Pred& goes_left, Split& s) {
    const uint32_t n = r.end - r.begin;
    const size_t chunks = (n + kChunk - 1) / kChunk;
    struct Part {
      uint32_t left = 0;
      Box left_c = kEmptyBox, right_c = kEmptyBox;
    };
    std::vector<Part> part(chunks);
    ex_.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
      for (size_t c = lo; c < hi; ++c) {
        const uint32_t b = static_cast<uint32_t>(r.begin + c * kChunk),
                       e = static_cast<uint32_t>(std::min<size_t>(r.end, b + kChunk));
        for (uint32_t i = b; i < e; ++i) {
          if (goes_left(refs_[i])) {
            ++part[c].left;
            extend_centroid(part[c].left_c, refs_[i]);
          } else {
            extend_centroid(part[c].right_c, refs_[i]);
          }
        }
      }
    });
    std::vector<uint32_t> left_at(chunks), right_at(chunks);
    uint32_t total_left = 0;
    for (size_t c = 0; c < chunks; ++c) total_left += part[c].left;
    uint32_t l = r.begin, rr = r.begin + total_left;
    for (size_t c = 0; c < chunks; ++c) {
      left_at[c] = l, right_at[c] = rr;
      const uint32_t size = static_cast<uint32_t>(std::min<size_t>(kChunk, n - c * kChunk));
      l += part[c].left, rr += size - part[c].left;
      merge(s.left_c, part[c].left_c), merge(s.right_c, part[c].right_c);
    }
    ex_.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
      for (size_t c = lo; c < hi; ++c) {
        const size_t b = r.begin + c * kChunk, e = std::min<size_t>(r.end, b + kChunk);
        uint32_t li = left_at[c], ri = right_at[c];
        for (size_t i = b; i < e; ++i) scratch_[goes_left(refs_[i]) ? li++ : ri++] = refs_[i];
      }
    });
    ex_.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
      for (size_t c = lo; c < hi; ++c) {
        const size_t b = r.begin + c * kChunk, e = std::min<size_t>(r.end, b + kChunk);
        std::copy(scratch_.begin() + b, scratch_.begin() + e, refs_.begin() + b);
      }
    });
    return r.begin + total_left;
  }
};

// Fills bvh.nodes (with its unreferenced slots) and bvh.order.
void BuildBvhNodes(std::span<const Bounds3> prim_bounds, parallel::Executor& executor,
                   BvhLeaves leaves, Bvh& bvh) {
  const uint32_t n = static_cast<uint32_t>(prim_bounds.size());
  std::vector<PrimRef> refs(n);
  const size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Box> box(chunks, kEmptyBox), cen(chunks, kEmptyBox);
  executor.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
    for (size_t c = lo; c < hi; ++c)
      for (size_t i = c * kChunk; i < std::min<size_t>(n, (c + 1) * kChunk); ++i) {
        const Bounds3& b = prim_bounds[i];
        PrimRef& p = refs[i];
        const uint32_t id = static_cast<uint32_t>(i);
        p.lo[0] = b.lo.x, p.lo[1] = b.lo.y, p.lo[2] = b.lo.z;
        std::memcpy(&p.lo[3], &id, sizeof id);
        p.hi[0] = b.hi.x, p.hi[1] = b.hi.y, p.hi[2] = b.hi.z, p.hi[3] = 0;
        alignas(16) float c2[4];
        centroid2(p, c2);
        merge(box[c], p.lo, p.hi);
        extend(cen[c], c2);
      }
  });
  Range root{0, n, kEmptyBox, kEmptyBox};
  for (size_t c = 0; c < chunks; ++c) merge(root.bounds, box[c]), merge(root.centroids, cen[c]);
  bvh.nodes.resize(2 * size_t(n) - 1);
  Builder(refs, bvh.nodes, executor, leaves).build(root, 0, 0);
  bvh.order.resize(n);
  for (uint32_t i = 0; i < n; ++i) bvh.order[i] = refs[i].id();
}

}  // namespace HWY_NAMESPACE
}  // namespace candela::trace
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::trace {

HWY_EXPORT(BuildBvhNodes);

Bvh build_bvh(std::span<const Bounds3> prim_bounds, parallel::Executor& executor,
              BvhBuildStats* stats_out, BvhLeaves leaves) {
  Stopwatch sw;
  Bvh bvh;
  BvhBuildStats stats;
  if (!prim_bounds.empty()) {
    Bvh gapped;
    leaves.min_split = std::max(leaves.min_split, 1u);
    HWY_DYNAMIC_DISPATCH(BuildBvhNodes)(prim_bounds, executor, leaves, gapped);
    // Compact: the reachable nodes depth first (left child next, right child at `offset`).
    std::vector<uint32_t> index(gapped.nodes.size());
    walk_bvh(gapped, stats, [&](uint32_t i, uint32_t) {
      index[i] = static_cast<uint32_t>(bvh.nodes.size());
      bvh.nodes.push_back(gapped.nodes[i]);
    });
    for (BvhNode& n : bvh.nodes)
      if (n.count == 0) n.offset = index[n.offset];
    bvh.order = std::move(gapped.order);
  }
  stats.ms = sw.milliseconds();
  if (stats_out) *stats_out = stats;
  return bvh;
}

}  // namespace candela::trace
#endif
