// The plain-fragment block kernel (block_kernels.h), written once over Highway vectors and
// compiled for every target Highway knows (foreach_target.h re-includes this file per target),
// then its scalar twin.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/fragment/block_kernels.cpp"
#include "raster/fragment/block_kernels.h"

#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "raster/fragment/depth_test.h"
#include "raster/rasterize/scan-inl.h"

HWY_BEFORE_NAMESPACE();
namespace candela::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lane k of a block is pixel (k & 3, k >> 2) and mask bit k.
alignas(64) constexpr int32_t kLaneColumn[16] = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};
alignas(64) constexpr int32_t kLaneRow[16] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
alignas(64) constexpr int32_t kLaneBit[16] = {1 << 0,  1 << 1,  1 << 2,  1 << 3, 1 << 4,  1 << 5,
                                              1 << 6,  1 << 7,  1 << 8,  1 << 9, 1 << 10, 1 << 11,
                                              1 << 12, 1 << 13, 1 << 14, 1 << 15};

template <DepthFunc F, class D, class V>
HWY_INLINE hn::Mask<D> depth_passes(D, V z, V stored) {
  if constexpr (F == DepthFunc::Less) return hn::Lt(z, stored);
  if constexpr (F == DepthFunc::LessEqual) return hn::Le(z, stored);
  if constexpr (F == DepthFunc::Greater) return hn::Gt(z, stored);
  if constexpr (F == DepthFunc::GreaterEqual) return hn::Ge(z, stored);
  if constexpr (F == DepthFunc::Equal) return hn::Eq(z, stored);
  return hn::FirstN(D(), hn::Lanes(D()));  // Always (NaN too)
}

// Shades each block the walk finds (scan_tile_simd's visitor).
template <DepthFunc F>
struct PlainShader {
  using D = hn::CappedTag<float, 16>;
  using DI = hn::RebindToSigned<D>;
  using V = hn::Vec<D>;
  const PlainTileJob& job;
  BlockCounters& counters;
  V za, zb, zc, qa, qb, qc;

  PlainShader(const PlainTileJob& j, BlockCounters& c) : job(j), counters(c) {
    const D d;
    const TriangleSetup& t = *job.t;
    za = hn::Set(d, t.z.a), zb = hn::Set(d, t.z.b), zc = hn::Set(d, t.z.c);
    qa = hn::Set(d, t.inv_w.a), qb = hn::Set(d, t.inv_w.b), qc = hn::Set(d, t.inv_w.c);
  }

  HWY_INLINE void operator()(int x, int y, uint16_t mask) const {
    const D d;
    const DI di;
    const size_t N = hn::Lanes(d);
    const TriangleSetup& t = *job.t;
    const PlaneEq* col = job.color;
    counters.covered += static_cast<size_t>(__builtin_popcount(mask));
    const size_t slot = block_slot(x, y, job.tile_x, job.tile_y);
    const auto bx = hn::Set(di, x - t.plane_x0), by = hn::Set(di, y - t.plane_y0);
    const auto mask_bits = hn::Set(di, static_cast<int32_t>(mask));
    for (size_t g = 0; g < 16; g += N) {
      const auto bits =
          hn::And(hn::ShiftRightSame(mask_bits, static_cast<int>(g)), hn::LoadU(di, kLaneBit));
      const auto covered = hn::RebindMask(d, hn::Ne(bits, hn::Zero(di)));
      if (hn::AllFalse(d, covered)) continue;
      // i - x0 and j - y0 as integers, then converted: as eval_plane_at / eval_plane_row.
      const auto fi = hn::ConvertTo(d, hn::Add(bx, hn::LoadU(di, kLaneColumn + g)));
      const auto fj = hn::ConvertTo(d, hn::Add(by, hn::LoadU(di, kLaneRow + g)));
      const auto z = hn::Add(hn::Add(zc, hn::Mul(zb, fj)), hn::Mul(za, fi));
      float* depth = job.depth + slot + g;
      const auto pass = hn::And(covered, depth_passes<F>(d, z, hn::LoadU(d, depth)));
      if (hn::AllFalse(d, pass)) continue;
      const auto value = [&](const PlaneEq& p) {
        return hn::Add(hn::Add(hn::Set(d, p.c), hn::Mul(hn::Set(d, p.b), fj)),
                       hn::Mul(hn::Set(d, p.a), fi));
      };
      auto red = value(col[0]), green = value(col[1]), blue = value(col[2]);
      if (!t.affine) {
        const auto w =
            hn::Div(hn::Set(d, 1.0f), hn::Add(hn::Add(qc, hn::Mul(qb, fj)), hn::Mul(qa, fi)));
        red = hn::Mul(red, w), green = hn::Mul(green, w), blue = hn::Mul(blue, w);
      }
      hn::BlendedStore(red, pass, d, job.r + slot + g);
      hn::BlendedStore(green, pass, d, job.g + slot + g);
      hn::BlendedStore(blue, pass, d, job.b + slot + g);
      if (job.depth_write) hn::BlendedStore(z, pass, d, depth);
      counters.shaded += hn::CountTrue(d, pass);
      if (job.overdraw) {
        uint8_t passed[8] = {};
        hn::StoreMaskBits(d, pass, passed);
        for (size_t k = 0; k < N; ++k)
          if (passed[k / 8] & (1u << (k % 8))) ++job.overdraw[slot + g + k];
      }
    }
  }
};

template <DepthFunc F>
void plain_tile_for(const PlainTileJob& job, BlockCounters& counters) {
  scan_tile_simd(*job.t, job.tile_x, job.tile_y, PlainShader<F>(job, counters));
  counters.depth_failed = counters.covered - counters.shaded;
}

void PlainTile(const PlainTileJob& job, BlockCounters& counters) {
  BlockCounters c;
  switch (job.depth_func) {
    case DepthFunc::Less:
      plain_tile_for<DepthFunc::Less>(job, c);
      break;
    case DepthFunc::LessEqual:
      plain_tile_for<DepthFunc::LessEqual>(job, c);
      break;
    case DepthFunc::Greater:
      plain_tile_for<DepthFunc::Greater>(job, c);
      break;
    case DepthFunc::GreaterEqual:
      plain_tile_for<DepthFunc::GreaterEqual>(job, c);
      break;
    case DepthFunc::Equal:
      plain_tile_for<DepthFunc::Equal>(job, c);
      break;
    case DepthFunc::Always:
      plain_tile_for<DepthFunc::Always>(job, c);
      break;
  }
  counters.covered += c.covered, counters.depth_failed += c.depth_failed;
  counters.shaded += c.shaded;
}

}  // namespace candela::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::raster {

HWY_EXPORT(PlainTile);

void plain_tile(const PlainTileJob& job, BlockCounters& counters) {
  HWY_DYNAMIC_DISPATCH(PlainTile)(job, counters);
}

void plain_tile_scalar(const PlainTileJob& job, BlockCounters& counters) {
  const TriangleSetup& t = *job.t;
  BlockMask blocks[kMaxBlocksPerTile];
  const int count = scan_tile_scalar(t, job.tile_x, job.tile_y, blocks);
  for (int n = 0; n < count; ++n) {
    const BlockMask& bm = blocks[n];
    const size_t slot = block_slot(bm.x, bm.y, job.tile_x, job.tile_y);
    for (int k = 0; k < 16; ++k) {
      if (!(bm.mask & (1u << k))) continue;
      ++counters.covered;
      const int i = bm.x + (k & 3), j = bm.y + (k >> 2);
      const size_t s = slot + size_t(k);
      const float z = eval_plane(t.z, t, i, j);
      if (!depth_passes(job.depth_func, z, job.depth[s])) {
        ++counters.depth_failed;
        continue;
      }
      float c[3];
      for (int m = 0; m < 3; ++m) c[m] = eval_plane(job.color[m], t, i, j);
      if (!t.affine) {
        const float w = 1.0f / eval_plane(t.inv_w, t, i, j);
        for (float& v : c) v *= w;
      }
      job.r[s] = c[0], job.g[s] = c[1], job.b[s] = c[2];
      if (job.depth_write) job.depth[s] = z;
      if (job.overdraw) ++job.overdraw[s];
      ++counters.shaded;
    }
  }
}

}  // namespace candela::raster
#endif  // HWY_ONCE
