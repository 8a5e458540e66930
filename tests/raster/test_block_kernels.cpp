// The vectorised fragment kernels against their scalar twins (block_kernels.h), on every ISA
// Highway compiled in (each forced in turn): colour, depth, overdraw and the counters must be
// bit-identical (the stated bound is 0 ULP), for every depth function, with and without depth
// writes, perspective and affine triangles of every size, over random depth buffers.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/fixed.h"
#include "raster/fragment/block_kernels.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/triangle_setup.h"
#include "simd/targets.h"

namespace candela::raster {
namespace {

struct Tile {
  std::vector<float> r, g, b, depth;
  std::vector<uint16_t> overdraw;
  explicit Tile(std::mt19937& rng) : r(4096), g(4096), b(4096), depth(4096), overdraw(4096) {
    std::uniform_real_distribution<float> u(0, 1);
    for (int i = 0; i < 4096; ++i) {
      r[i] = u(rng), g[i] = u(rng), b[i] = u(rng), overdraw[i] = static_cast<uint16_t>(i % 3);
      depth[i] = u(rng);
    }
  }
  bool operator==(const Tile& o) const {
    const auto same = [](const auto& x, const auto& y) {
      return std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
    };
    return same(r, o.r) && same(g, o.g) && same(b, o.b) && same(depth, o.depth) &&
           same(overdraw, o.overdraw);
  }
};

PlainTileJob job_for(const TriangleSetup& t, Tile& tile, int tx, int ty, DepthFunc f, bool write) {
  PlainTileJob j;
  j.t = &t;
  j.color = t.var;
  j.tile_x = tx, j.tile_y = ty;
  j.r = tile.r.data(), j.g = tile.g.data(), j.b = tile.b.data(), j.depth = tile.depth.data();
  j.overdraw = tile.overdraw.data();
  j.depth_func = f;
  j.depth_write = write;
  return j;
}

TEST(BlockKernels, PlainTileMatchesTheScalarTwinOnEveryIsa) {
  const std::vector<simd::Target> targets = simd::available_targets();
  ASSERT_FALSE(targets.empty());
  const Viewport vp{192, 128};
  std::mt19937 rng(4242);
  std::uniform_real_distribution<float> u(0, 1);
  constexpr DepthFunc kFuncs[] = {DepthFunc::Less,         DepthFunc::LessEqual, DepthFunc::Greater,
                                  DepthFunc::GreaterEqual, DepthFunc::Equal,     DepthFunc::Always};
  size_t shaded = 0, failed = 0, triangles = 0, perspective = 0;
  for (int n = 0; n < 600; ++n) {
    const double size = n % 3 == 0 ? 3 : n % 3 == 1 ? 30 : 300;
    const double cx = u(rng) * vp.width, cy = u(rng) * vp.height;
    WindowVertex v[3];
    for (WindowVertex& w : v) {
      w.x = snap_to_fixed(cx + (u(rng) - 0.5) * size);
      w.y = snap_to_fixed(cy + (u(rng) - 0.5) * size);
      w.z = u(rng);
      w.inv_w = n % 4 == 0 ? 0.5f : 0.2f + u(rng);  // every fourth affine
      for (int k = 0; k < 3; ++k) w.var[k] = u(rng) * 4 - 1;
    }
    const int64_t area =
        int64_t{v[1].x - v[0].x} * (v[2].y - v[0].y) - int64_t{v[2].x - v[0].x} * (v[1].y - v[0].y);
    if (area == 0) continue;
    if (area < 0) std::swap(v[1], v[2]);
    TriangleSetup t;
    if (!setup_triangle(v[0], v[1], v[2], 3, vp, t)) continue;
    ++triangles;
    perspective += t.affine ? 0 : 1;
    const DepthFunc f = kFuncs[n % 6];
    const bool write = n % 5 != 0;
    for (int ty = 0; ty < vp.height; ty += kTileSize) {
      for (int tx = 0; tx < vp.width; tx += kTileSize) {
        BlockMask blocks[kMaxBlocksPerTile];
        const int count = scan_tile_scalar(t, tx, ty, blocks);
        if (count == 0) continue;
        Tile start(rng);
        // Ties, which tell Less from LessEqual: the triangle's own depth written first into
        // every other covered block.
        for (int k = 1; k < count; k += 2)
          for (int p = 0; p < 16; ++p)
            if (blocks[k].mask & (1u << p)) {
              const int i = blocks[k].x + (p & 3), j = blocks[k].y + (p >> 2);
              start.depth[block_slot(blocks[k].x, blocks[k].y, tx, ty) + size_t(p)] =
                  eval_plane(t.z, t, i, j);
            }
        Tile reference = start;
        BlockCounters want;
        plain_tile_scalar(job_for(t, reference, tx, ty, f, write), want);
        shaded += want.shaded, failed += want.depth_failed;
        for (const simd::Target& target : targets) {
          simd::ScopedTarget force(target);
          Tile got = start;
          BlockCounters have;
          plain_tile(job_for(t, got, tx, ty, f, write), have);
          ASSERT_TRUE(got == reference) << target.name << " triangle " << n;
          ASSERT_EQ(have.covered, want.covered) << target.name;
          ASSERT_EQ(have.shaded, want.shaded) << target.name;
          ASSERT_EQ(have.depth_failed, want.depth_failed) << target.name;
        }
      }
    }
  }
  EXPECT_GT(triangles, 500u);
  EXPECT_GT(perspective, 300u);
  EXPECT_GT(shaded, 100000u);  // both outcomes of the depth test really happen
  EXPECT_GT(failed, 100000u);
}

}  // namespace
}  // namespace candela::raster
