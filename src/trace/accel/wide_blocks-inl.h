// The per-target building blocks of wide_traverse.cpp, included once per Highway target (the
// -inl.h convention: no include guard, a toggle instead). In: one wide node and a ray (the eight
// children's slab tests in as many vectors as the target needs), or a block of four triangles
// and a ray (intersect_triangle4.h's float operations in its order, lanes taken one by one with
// the bound the scalar loop would have at that lane). Out: the hit children and their entry
// distances; the nearest hit of a run of blocks, or whether any lane hits.
#if defined(CANDELA_TRACE_ACCEL_WIDE_BLOCKS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANDELA_TRACE_ACCEL_WIDE_BLOCKS_INL_H_
#undef CANDELA_TRACE_ACCEL_WIDE_BLOCKS_INL_H_
#else
#define CANDELA_TRACE_ACCEL_WIDE_BLOCKS_INL_H_
#endif

#include <hwy/highway.h>

#include <bit>
#include <cmath>

#include "trace/accel/mesh_accel.h"
#include "trace/accel/wide_traverse.h"

HWY_BEFORE_NAMESPACE();
namespace candela::trace {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Each wide node on a path leaves at most seven children behind.
constexpr int kStackSize = (kWideBvhWidth - 1) * kMaxBvhDepth + 1;

template <class D, class M>
HWY_INLINE unsigned mask_bits(D d, M m) {
  uint8_t bits[8] = {};
  hn::StoreMaskBits(d, m, bits);
  return bits[0] & ((1u << hn::Lanes(d)) - 1);
}

HWY_INLINE unsigned hit_wide_simd(const WideNode& n, const WideRay& r, float t_max,
                                  float* HWY_RESTRICT tn) {
  const hn::CappedTag<float, kWideBvhWidth> d;
  const size_t lanes = hn::Lanes(d);
  const float* b = &n.b[0][0];
  const auto zero = hn::Zero(d);
  const auto widen = hn::Set(d, kWideBoxWiden);
  const auto tmax = hn::Set(d, t_max);
  unsigned mask = 0;
  for (size_t c = 0; c < size_t(kWideBvhWidth); c += lanes) {
    const auto plane = [&](uint32_t row, int a, const float* offset) {
      return hn::MulAdd(hn::Load(d, b + row + c), hn::Set(d, r.inv_d[a]), hn::Set(d, offset[a]));
    };
    const auto nx = plane(r.near[0], 0, r.near_offset), ny = plane(r.near[1], 1, r.near_offset),
               nz = plane(r.near[2], 2, r.near_offset);
    const auto fx = plane(r.far[0], 0, r.far_offset), fy = plane(r.far[1], 1, r.far_offset),
               fz = plane(r.far[2], 2, r.far_offset);
    const auto t0 = hn::Max(hn::Max(nx, ny), hn::Max(nz, zero));
    const auto t1 = hn::Min(hn::Min(fx, fy), hn::Min(fz, tmax));
    hn::Store(t0, d, tn + c);
    mask |= mask_bits(d, hn::Le(t0, hn::Mul(t1, widen))) << c;
  }
  return mask & n.used;
}

// The candidate lanes of a block for 0 < t < t_max, and the lanes whose edge function is
// exactly zero (left to the scalar test); with `keep`, the lanes' u, v, w, det and scaled t.
struct BlockLanes {
  unsigned hit = 0, edge = 0;
  alignas(16) float u[4], v[4], w[4], det[4], ts[4];
};

template <bool kKeep>
HWY_INLINE void test_block(const TriangleRay& r, const Triangle4& q, float t_max, BlockLanes& out) {
  const hn::CappedTag<float, 4> d;
  const size_t lanes = hn::Lanes(d);
  const auto ox = hn::Set(d, r.ox), oy = hn::Set(d, r.oy), oz = hn::Set(d, r.oz);
  const auto sx = hn::Set(d, r.sx), sy = hn::Set(d, r.sy), sz = hn::Set(d, r.sz);
  const auto zero = hn::Zero(d), tmax = hn::Set(d, t_max);
  out.hit = out.edge = 0;
  for (size_t l = 0; l < 4; l += lanes) {
    const auto az = hn::Sub(hn::Load(d, q.p[0][r.kz] + l), oz);
    const auto bz = hn::Sub(hn::Load(d, q.p[1][r.kz] + l), oz);
    const auto cz = hn::Sub(hn::Load(d, q.p[2][r.kz] + l), oz);
    const auto ax = hn::Sub(hn::Sub(hn::Load(d, q.p[0][r.kx] + l), ox), hn::Mul(sx, az));
    const auto ay = hn::Sub(hn::Sub(hn::Load(d, q.p[0][r.ky] + l), oy), hn::Mul(sy, az));
    const auto bx = hn::Sub(hn::Sub(hn::Load(d, q.p[1][r.kx] + l), ox), hn::Mul(sx, bz));
    const auto by = hn::Sub(hn::Sub(hn::Load(d, q.p[1][r.ky] + l), oy), hn::Mul(sy, bz));
    const auto cx = hn::Sub(hn::Sub(hn::Load(d, q.p[2][r.kx] + l), ox), hn::Mul(sx, cz));
    const auto cy = hn::Sub(hn::Sub(hn::Load(d, q.p[2][r.ky] + l), oy), hn::Mul(sy, cz));
    const auto u = hn::Sub(hn::Mul(cx, by), hn::Mul(cy, bx));
    const auto v = hn::Sub(hn::Mul(ax, cy), hn::Mul(ay, cx));
    const auto w = hn::Sub(hn::Mul(bx, ay), hn::Mul(by, ax));
    const auto edge = hn::Or(hn::Or(hn::Eq(u, zero), hn::Eq(v, zero)), hn::Eq(w, zero));
    const auto any_neg = hn::Or(hn::Or(hn::Lt(u, zero), hn::Lt(v, zero)), hn::Lt(w, zero));
    const auto any_pos = hn::Or(hn::Or(hn::Gt(u, zero), hn::Gt(v, zero)), hn::Gt(w, zero));
    const auto det = hn::Add(hn::Add(u, v), w);
    const auto ts = hn::Mul(hn::Add(hn::Add(hn::Mul(u, az), hn::Mul(v, bz)), hn::Mul(w, cz)), sz);
    const auto tmd = hn::Mul(tmax, det);
    const auto pos = hn::Gt(det, zero);
    const auto out_pos = hn::Or(hn::Le(ts, zero), hn::Ge(ts, tmd));
    const auto out_neg = hn::Or(hn::Ge(ts, zero), hn::Le(ts, tmd));
    const auto miss = hn::Or(hn::Or(hn::And(any_neg, any_pos), hn::Eq(det, zero)),
                             hn::Or(hn::And(pos, out_pos), hn::AndNot(pos, out_neg)));
    const unsigned e = mask_bits(d, edge);
    out.edge |= e << l;
    out.hit |= (mask_bits(d, hn::Not(miss)) & ~e) << l;
    if (kKeep) {
      hn::Store(u, d, out.u + l);
      hn::Store(v, d, out.v + l);
      hn::Store(w, d, out.w + l);
      hn::Store(det, d, out.det + l);
      hn::Store(ts, d, out.ts + l);
    }
  }
}

HWY_INLINE unsigned block_any(const TriangleRay& r, const Triangle4& q, float t_max) {
  BlockLanes bl;
  test_block<false>(r, q, t_max, bl);
  unsigned hit = bl.hit;
  for (unsigned e = bl.edge; e != 0; e &= e - 1) {
    const int lane = std::countr_zero(e);
    float p[9];
    triangle4_lane(q, lane, p);
    TriangleHit h;
    if (intersect_triangle(r, p, t_max, h)) hit |= 1u << lane;
  }
  return hit;
}

// Blocks [first, first + count) for the nearest hit, lane by lane in order as the scalar loop.
HWY_INLINE bool blocks_nearest(const MeshAccel& m, const TriangleRay& r, uint32_t first,
                               uint32_t count, MeshHit& hit) {
  bool found = false;
  for (uint32_t b = first; b < first + count; ++b) {
    const Triangle4& q = m.blocks[b];
    BlockLanes bl;
    test_block<true>(r, q, next_float_up(hit.tri.t), bl);
    for (unsigned lanes = bl.hit | bl.edge; lanes != 0; lanes &= lanes - 1) {
      const int lane = std::countr_zero(lanes);
      const uint32_t slot = 4 * b + static_cast<uint32_t>(lane);
      const float bound = next_float_up(hit.tri.t);
      TriangleHit h;
      if (bl.edge >> lane & 1) {
        float p[9];
        triangle4_lane(q, lane, p);
        if (!intersect_triangle(r, p, bound, h)) continue;
      } else {
        // The scalar test's last steps at this lane's bound (never above the block's).
        const float det = bl.det[lane], ts = bl.ts[lane];
        if (det > 0 ? ts >= bound * det : ts <= bound * det) continue;
        const float inv = 1.0f / det;
        h.t = ts * inv;
        h.b0 = bl.u[lane] * inv;
        h.b1 = bl.v[lane] * inv;
        h.b2 = bl.w[lane] * inv;
      }
      found |= take_hit(h, m.triangles[slot], slot, hit);
    }
  }
  return found;
}

HWY_INLINE bool blocks_any(const MeshAccel& m, const TriangleRay& r, uint32_t first, uint32_t count,
                           float t_max) {
  for (uint32_t b = first; b < first + count; ++b)
    if (block_any(r, m.blocks[b], t_max) != 0) return true;
  return false;
}

}  // namespace HWY_NAMESPACE
}  // namespace candela::trace
HWY_AFTER_NAMESPACE();

#endif  // CANDELA_TRACE_ACCEL_WIDE_BLOCKS_INL_H_
