// The per-pixel sequence, specialised per shading mode once per triangle (not per pixel).
#include "raster/fragment/output.h"

#include "raster/fragment/depth_test.h"
#include "raster/fragment/interpolate.h"
#include "raster/fragment/shade.h"

namespace candela::raster {
namespace {

template <bool kPhong>
struct PixelWriter {
  const FragmentContext& ctx;
  const TriangleSetup& t;
  const DrawState& draw;
  FragmentCounters& counters;

  void operator()(int x, int y) const {
    Framebuffer& fb = *ctx.fb;
    const size_t i = fb.index(x, y);
    const float z = interpolate_depth(t, x, y);
    if (!depth_passes(ctx.depth_func, z, fb.depth[i])) {
      ++counters.depth_failed;
      return;
    }
    if (ctx.depth_write) fb.depth[i] = z;
    float var[kMaxVaryings];
    interpolate_varyings(t, x, y, var);
    Color c;
    if constexpr (kPhong) {
      c = shade_phong_fragment(draw, var, t.front_facing, ctx.lights, ctx.ambient);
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
  if (draw.shading == scene::ShadingMode::Phong)
    visit(PixelWriter<true>{ctx, t, draw, counters});
  else
    visit(PixelWriter<false>{ctx, t, draw, counters});
}

}  // namespace

void draw_blocks(const FragmentContext& ctx, const TriangleSetup& t, const BlockMask* blocks,
                 int count, FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](const auto& write) {
    for (int b = 0; b < count; ++b) {
      const BlockMask& bm = blocks[b];
      counters.covered += static_cast<size_t>(__builtin_popcount(bm.mask));
      for (unsigned m = bm.mask; m != 0; m &= m - 1) {
        const int bit = __builtin_ctz(m);
        write(bm.x + (bit & 3), bm.y + (bit >> 2));
      }
    }
  });
}

void draw_spans(const FragmentContext& ctx, const TriangleSetup& t, std::span<const Span> spans,
                FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](const auto& write) {
    for (const Span& s : spans) {
      counters.covered += static_cast<size_t>(s.x_last - s.x_first + 1);
      for (int x = s.x_first; x <= s.x_last; ++x) write(x, s.y);
    }
  });
}

}  // namespace candela::raster
