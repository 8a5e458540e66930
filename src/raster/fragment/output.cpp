// The per-pixel sequence, specialised per shading mode once per triangle (not per pixel), and
// walked row by row: a 4x4 block lies inside one tile, so its pixels are four runs of four
// consecutive framebuffer slots.
#include "raster/fragment/output.h"

#include "raster/fragment/depth_test.h"
#include "raster/fragment/interpolate.h"
#include "raster/fragment/shade.h"

namespace candela::raster {
namespace {

template <bool kPhong>
struct PixelWriter {
  const FragmentContext& ctx;
  const DrawState& draw;
  FragmentCounters& counters;
  RowInterpolator interp;

  // Pixel (x, row) at framebuffer slot i, after begin_row(row).
  void pixel(int x, size_t i) {
    Framebuffer& fb = *ctx.fb;
    const float z = interp.depth(x);
    if (!depth_passes(ctx.depth_func, z, fb.depth[i])) {
      ++counters.depth_failed;
      return;
    }
    if (ctx.depth_write) fb.depth[i] = z;
    float var[kMaxVaryings];
    interp.varyings(x, var);
    Color c;
    if constexpr (kPhong) {
      c = shade_phong_fragment(draw, var, interp.t.front_facing, ctx.lights, ctx.ambient);
    } else {
      c = {var[0], var[1], var[2]};
    }
    fb.r[i] = c.x;
    fb.g[i] = c.y;
    fb.b[i] = c.z;
    if (!fb.overdraw.empty()) ++fb.overdraw[i];
    ++counters.shaded;
  }
};

template <class Visit>
void with_writer(const FragmentContext& ctx, const TriangleSetup& t, FragmentCounters& counters,
                 Visit&& visit) {
  const DrawState& draw = ctx.draws[t.draw];
  if (draw.shading == scene::ShadingMode::Phong) {
    PixelWriter<true> w{ctx, draw, counters, {t}};
    visit(w);
  } else {
    PixelWriter<false> w{ctx, draw, counters, {t}};
    visit(w);
  }
}

}  // namespace

void draw_blocks(const FragmentContext& ctx, const TriangleSetup& t, const BlockMask* blocks,
                 int count, FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](auto& write) {
    for (int b = 0; b < count; ++b) {
      const BlockMask& bm = blocks[b];
      counters.covered += static_cast<size_t>(__builtin_popcount(bm.mask));
      const size_t base = ctx.fb->index(bm.x, bm.y);
      for (int r = 0; r < 4; ++r) {
        const unsigned row = (bm.mask >> (4 * r)) & 0xfu;
        if (row == 0) continue;
        write.interp.begin_row(bm.y + r);
        const size_t row_base = base + size_t(r) * kTileSize;
        for (int c = 0; c < 4; ++c)
          if (row & (1u << c)) write.pixel(bm.x + c, row_base + size_t(c));
      }
    }
  });
}

void draw_spans(const FragmentContext& ctx, const TriangleSetup& t, std::span<const Span> spans,
                FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](auto& write) {
    for (const Span& s : spans) {
      counters.covered += static_cast<size_t>(s.x_last - s.x_first + 1);
      write.interp.begin_row(s.y);
      for (int x = s.x_first; x <= s.x_last; ++x) write.pixel(x, ctx.fb->index(x, s.y));
    }
  });
}

}  // namespace candela::raster
