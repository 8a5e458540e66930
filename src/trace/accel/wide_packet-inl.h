// Packet traversal of wide_traverse.cpp, included once per Highway target (-inl.h convention).
// In: up to kPacketRays rays sharing their axis permutation and direction signs; out: for each
// ray, the hit IntersectBvh gives it. The walk is shared (a node is tested against every active
// ray, SIMD over the rays), the triangle tests are each ray's own with its own bound, so only
// the order of the walk differs from one ray at a time, never the answer.
#if defined(CANDELA_TRACE_ACCEL_WIDE_PACKET_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANDELA_TRACE_ACCEL_WIDE_PACKET_INL_H_
#undef CANDELA_TRACE_ACCEL_WIDE_PACKET_INL_H_
#else
#define CANDELA_TRACE_ACCEL_WIDE_PACKET_INL_H_
#endif

#include <hwy/highway.h>

#include <bit>

#include "trace/accel/mesh_accel.h"
#include "trace/accel/wide_blocks-inl.h"
#include "trace/accel/wide_traverse.h"

HWY_BEFORE_NAMESPACE();
namespace candela::trace {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Leaves reached by at most this many of a packet's rays test them one by one.
constexpr int kLeafRaysAlone = 4;

// blocks_nearest for every ray of `active`, each triangle against the rays at once (SIMD over
// the rays, test_block's operations on the same operands). Each ray then takes the lanes in
// block and lane order with its own current bound, as blocks_nearest does, so it ends with the
// hit blocks_nearest gives it. Bounds in the candidate test may only be higher than the current
// ones (they are the rays' bounds on entry), which the per-lane check makes exact.
HWY_INLINE unsigned packet_blocks_nearest(const MeshAccel& m, const PacketRays& pr, uint32_t active,
                                          uint32_t first, uint32_t blocks, MeshHit* hits,
                                          float* tmax) {
  const int count = pr.count;
  const hn::CappedTag<float, kWideBvhWidth> d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const int kx = pr.kx, ky = pr.ky, kz = pr.kz;
  alignas(64) float bound[kPacketRays], u[kPacketRays], v[kPacketRays], w[kPacketRays],
      det[kPacketRays], ts[kPacketRays];
  for (int i = 0; i < kPacketRays; ++i) bound[i] = next_float_up(tmax[i]);
  const auto zero = hn::Zero(d);
  unsigned found = 0;
  for (uint32_t b = first; b < first + blocks; ++b) {
    const Triangle4& q = m.blocks[b];
    for (int lane = 0; lane < 4; ++lane) {
      const auto pax = hn::Set(d, q.p[0][kx][lane]), pay = hn::Set(d, q.p[0][ky][lane]),
                 paz = hn::Set(d, q.p[0][kz][lane]), pbx = hn::Set(d, q.p[1][kx][lane]),
                 pby = hn::Set(d, q.p[1][ky][lane]), pbz = hn::Set(d, q.p[1][kz][lane]),
                 pcx = hn::Set(d, q.p[2][kx][lane]), pcy = hn::Set(d, q.p[2][ky][lane]),
                 pcz = hn::Set(d, q.p[2][kz][lane]);
      uint32_t hit = 0, edge = 0;
      for (int g = 0; g < count; g += lanes) {
        if ((active >> g & ((1u << lanes) - 1)) == 0) continue;
        const auto ox = hn::Load(d, pr.ox + g), oy = hn::Load(d, pr.oy + g),
                   oz = hn::Load(d, pr.oz + g);
        const auto sx = hn::Load(d, pr.sx + g), sy = hn::Load(d, pr.sy + g),
                   sz = hn::Load(d, pr.sz + g);
        const auto az = hn::Sub(paz, oz), bz = hn::Sub(pbz, oz), cz = hn::Sub(pcz, oz);
        const auto ax = hn::Sub(hn::Sub(pax, ox), hn::Mul(sx, az));
        const auto ay = hn::Sub(hn::Sub(pay, oy), hn::Mul(sy, az));
        const auto bx = hn::Sub(hn::Sub(pbx, ox), hn::Mul(sx, bz));
        const auto by = hn::Sub(hn::Sub(pby, oy), hn::Mul(sy, bz));
        const auto cx = hn::Sub(hn::Sub(pcx, ox), hn::Mul(sx, cz));
        const auto cy = hn::Sub(hn::Sub(pcy, oy), hn::Mul(sy, cz));
        const auto vu = hn::Sub(hn::Mul(cx, by), hn::Mul(cy, bx));
        const auto vv = hn::Sub(hn::Mul(ax, cy), hn::Mul(ay, cx));
        const auto vw = hn::Sub(hn::Mul(bx, ay), hn::Mul(by, ax));
        const auto on_edge = hn::Or(hn::Or(hn::Eq(vu, zero), hn::Eq(vv, zero)), hn::Eq(vw, zero));
        const auto any_neg = hn::Or(hn::Or(hn::Lt(vu, zero), hn::Lt(vv, zero)), hn::Lt(vw, zero));
        const auto any_pos = hn::Or(hn::Or(hn::Gt(vu, zero), hn::Gt(vv, zero)), hn::Gt(vw, zero));
        const auto vdet = hn::Add(hn::Add(vu, vv), vw);
        const auto vts =
            hn::Mul(hn::Add(hn::Add(hn::Mul(vu, az), hn::Mul(vv, bz)), hn::Mul(vw, cz)), sz);
        const auto tmd = hn::Mul(hn::Load(d, bound + g), vdet);
        const auto pos = hn::Gt(vdet, zero);
        const auto out_pos = hn::Or(hn::Le(vts, zero), hn::Ge(vts, tmd));
        const auto out_neg = hn::Or(hn::Ge(vts, zero), hn::Le(vts, tmd));
        const auto miss = hn::Or(hn::Or(hn::And(any_neg, any_pos), hn::Eq(vdet, zero)),
                                 hn::Or(hn::And(pos, out_pos), hn::AndNot(pos, out_neg)));
        const unsigned e = mask_bits(d, on_edge);
        edge |= e << g;
        hit |= (mask_bits(d, hn::Not(miss)) & ~e) << g;
        hn::Store(vu, d, u + g);
        hn::Store(vv, d, v + g);
        hn::Store(vw, d, w + g);
        hn::Store(vdet, d, det + g);
        hn::Store(vts, d, ts + g);
      }
      const uint32_t slot = 4 * b + static_cast<uint32_t>(lane);
      for (uint32_t k = (hit | edge) & active; k != 0; k &= k - 1) {
        const int i = std::countr_zero(k);
        const float bnd = next_float_up(hits[i].tri.t);
        TriangleHit h;
        if (edge >> i & 1) {
          float p[9];
          triangle4_lane(q, lane, p);
          if (!intersect_triangle(packet_ray(pr, i), p, bnd, h)) continue;
        } else {
          if (det[i] > 0 ? ts[i] >= bnd * det[i] : ts[i] <= bnd * det[i]) continue;
          const float inv = 1.0f / det[i];
          h.t = ts[i] * inv;
          h.b0 = u[i] * inv;
          h.b1 = v[i] * inv;
          h.b2 = w[i] * inv;
        }
        if (take_hit(h, m.triangles[slot], slot, hits[i])) found |= 1u << i;
      }
    }
  }
  for (uint32_t k = found; k != 0; k &= k - 1) {
    const int i = std::countr_zero(k);
    tmax[i] = hits[i].tri.t;
  }
  return found;
}

// Rays walked as one packet (mesh_accel.h: intersect_mesh_packet). Every ray's box and
// triangle tests are those of IntersectBvh with that ray's own bound, only the order of the walk
// is the packet's: a child is entered by the rays whose slab test it passes (SIMD over the rays,
// the same multiply-add and comparison as hit_wide_simd), children go on the stack nearest on
// top by the least entry distance of those rays, and a popped entry keeps the rays whose hit it
// can still lower. The rays must share their direction's signs (the same near and far planes).
HWY_INLINE unsigned walk_packet(const MeshAccel& m, const PacketRays& pr, MeshHit* hits) {
  const int count = pr.count;
  if (m.bvh.nodes.empty() || count <= 0) return 0;
  const WideNode* nodes = m.bvh.nodes.data();
  const hn::CappedTag<float, kWideBvhWidth> d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const auto& inv = pr.inv;
  const auto& no = pr.near_offset;
  const auto& fo = pr.far_offset;
  alignas(64) float tmax[kPacketRays], t0s[kWideBvhWidth];
  for (int i = 0; i < kPacketRays; ++i) tmax[i] = i < count ? hits[i].tri.t : 0;
  struct Entry {
    uint32_t ref, rays;
    float t;
  };
  Entry stack[kStackSize];
  int sp = 0;
  uint32_t ref = 0;
  uint32_t active = count >= 32 ? ~0u : (1u << count) - 1;
  unsigned found = 0;
  const auto zero = hn::Zero(d), widen = hn::Set(d, kWideBoxWiden), inf = hn::Set(d, kInfinity);
  for (;;) {
    if (!is_leaf_ref(ref)) {
      const WideNode& n = nodes[ref];
      const float* b = &n.b[0][0];
      const int base = sp;
      for (unsigned used = n.used; used != 0; used &= used - 1) {
        const int c = std::countr_zero(used);
        const auto bnx = hn::Set(d, b[pr.near[0] + c]), bny = hn::Set(d, b[pr.near[1] + c]),
                   bnz = hn::Set(d, b[pr.near[2] + c]), bfx = hn::Set(d, b[pr.far[0] + c]),
                   bfy = hn::Set(d, b[pr.far[1] + c]), bfz = hn::Set(d, b[pr.far[2] + c]);
        uint32_t hit_rays = 0;
        auto least = inf;
        for (int g = 0; g < count; g += lanes) {
          const auto nx = hn::MulAdd(bnx, hn::Load(d, inv[0] + g), hn::Load(d, no[0] + g));
          const auto ny = hn::MulAdd(bny, hn::Load(d, inv[1] + g), hn::Load(d, no[1] + g));
          const auto nz = hn::MulAdd(bnz, hn::Load(d, inv[2] + g), hn::Load(d, no[2] + g));
          const auto fx = hn::MulAdd(bfx, hn::Load(d, inv[0] + g), hn::Load(d, fo[0] + g));
          const auto fy = hn::MulAdd(bfy, hn::Load(d, inv[1] + g), hn::Load(d, fo[1] + g));
          const auto fz = hn::MulAdd(bfz, hn::Load(d, inv[2] + g), hn::Load(d, fo[2] + g));
          const auto t0 = hn::Max(hn::Max(nx, ny), hn::Max(nz, zero));
          const auto t1 = hn::Min(hn::Min(fx, fy), hn::Min(fz, hn::Load(d, tmax + g)));
          const auto in = hn::Le(t0, hn::Mul(t1, widen));
          hit_rays |= mask_bits(d, in) << g;
          least = hn::Min(least, hn::IfThenElse(in, t0, inf));
        }
        hit_rays &= active;
        if (hit_rays == 0) continue;
        hn::Store(least, d, t0s);
        float t = t0s[0];
        for (int k = 1; k < lanes; ++k) t = std::min(t, t0s[k]);
        // Insertion, farthest deepest, as IntersectBvh.
        const Entry e{n.child[c], hit_rays, t};
        int k = sp++;
        for (; k > base && stack[k - 1].t < e.t; --k) stack[k] = stack[k - 1];
        stack[k] = e;
      }
      if (sp > base) {
        ref = stack[--sp].ref, active = stack[sp].rays;
        continue;
      }
    } else if (std::popcount(active) > kLeafRaysAlone) {
      found |= packet_blocks_nearest(m, pr, active, leaf_first_block(ref), leaf_block_count(ref),
                                     hits, tmax);
    } else {
      for (uint32_t a = active; a != 0; a &= a - 1) {
        const int i = std::countr_zero(a);
        if (blocks_nearest(m, packet_ray(pr, i), leaf_first_block(ref), leaf_block_count(ref),
                           hits[i]))
          found |= 1u << i, tmax[i] = hits[i].tri.t;
      }
    }
    for (;;) {
      if (sp == 0) return found;
      const Entry& e = stack[--sp];
      uint32_t keep = 0;
      for (uint32_t a = e.rays; a != 0; a &= a - 1) {
        const int i = std::countr_zero(a);
        if (e.t <= tmax[i] * kWideBoxWiden) keep |= 1u << i;
      }
      if (keep != 0) {
        ref = e.ref, active = keep;
        break;
      }
    }
  }
}

unsigned IntersectBvhPacket(const MeshAccel& m, const PacketRays& pr, MeshHit* hits) {
  return walk_packet(m, pr, hits);
}

// make_wide_ray and make_triangle_ray of every ray, by lanes (the same operations: division and
// multiplication round the same in every lane); false when the rays do not share their axis
// permutation and direction signs, or a direction is not finite.
HWY_INLINE bool prepare_packet(const Vec3* o, const Vec3* dir, int count, PacketRays& pr) {
  const hn::CappedTag<float, kWideBvhWidth> d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  pr.count = count;
  alignas(64) float dd[3][kPacketRays];
  int kx = 0, ky = 0, kz = 0;
  unsigned signs = 0;
  for (int i = 0; i < kPacketRays; ++i) {
    const int k = i < count ? i : 0;
    const Vec3 a = abs(dir[k]);
    if (!(a.x < kInfinity && a.y < kInfinity && a.z < kInfinity)) return false;
    const int z = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int x = (z + 1) % 3, y = (x + 1) % 3;
    if (dir[k][z] < 0) std::swap(x, y);
    const unsigned sg = (std::signbit(dir[k].x) ? 1u : 0u) | (std::signbit(dir[k].y) ? 2u : 0u) |
                        (std::signbit(dir[k].z) ? 4u : 0u);
    if (i == 0) {
      kx = x, ky = y, kz = z, signs = sg;
    } else if (x != kx || y != ky || sg != signs) {
      return false;
    }
    for (int c = 0; c < 3; ++c) pr.o[c][i] = o[k][c], dd[c][i] = dir[k][c];
  }
  pr.kx = kx, pr.ky = ky, pr.kz = kz;
  for (int a = 0; a < 3; ++a) {
    const uint32_t neg = signs >> a & 1;
    pr.near[a] = (2 * a + neg) * kWideBvhWidth;
    pr.far[a] = (2 * a + 1 - neg) * kWideBvhWidth;
  }
  const auto one = hn::Set(d, 1.0f), zero = hn::Zero(d), inf = hn::Set(d, kInfinity);
  const auto ninf = hn::Set(d, -kInfinity), slack4 = hn::Set(d, 4 * 0x1p-24f);
  for (int g = 0; g < kPacketRays; g += lanes) {
    const auto dx = hn::Load(d, dd[0] + g), dy = hn::Load(d, dd[1] + g),
               dz = hn::Load(d, dd[2] + g);
    const auto mx = hn::Abs(dx), my = hn::Abs(dy), mz = hn::Abs(dz);
    const auto small = hn::Mul(hn::Max(hn::Max(mx, my), mz), hn::Set(d, 0x1p-40f));
    const decltype(dx) ds[3] = {dx, dy, dz}, ms[3] = {mx, my, mz};
    for (int a = 0; a < 3; ++a) {
      const auto inv = hn::Div(one, ds[a]);
      const auto oi = hn::Mul(hn::Load(d, pr.o[a] + g), inv);
      const auto slack = hn::Mul(hn::Abs(oi), slack4);
      const auto tested = hn::And(hn::Ge(ms[a], small), hn::Eq(hn::Sub(oi, oi), zero));
      hn::Store(hn::IfThenElseZero(tested, inv), d, pr.inv[a] + g);
      hn::Store(hn::IfThenElse(tested, hn::Sub(hn::Neg(oi), slack), ninf), d,
                pr.near_offset[a] + g);
      hn::Store(hn::IfThenElse(tested, hn::Add(hn::Neg(oi), slack), inf), d, pr.far_offset[a] + g);
    }
    const auto dkz = ds[kz];
    hn::Store(hn::Div(ds[kx], dkz), d, pr.sx + g);
    hn::Store(hn::Div(ds[ky], dkz), d, pr.sy + g);
    hn::Store(hn::Div(one, dkz), d, pr.sz + g);
  }
  for (int i = 0; i < kPacketRays; ++i)
    pr.ox[i] = pr.o[kx][i], pr.oy[i] = pr.o[ky][i], pr.oz[i] = pr.o[kz][i];
  return true;
}

}  // namespace HWY_NAMESPACE
}  // namespace candela::trace
HWY_AFTER_NAMESPACE();

#endif  // CANDELA_TRACE_ACCEL_WIDE_PACKET_INL_H_
