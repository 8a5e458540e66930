// Micro-benchmarks of stage 6 (setup, scan_tile, scanline_spans), single-threaded.
// In: synthetic triangles from a fixed seed. Out: pixels/s for large triangles (fill rate) and
// triangles/s for tiny ones (setup-bound), the two numbers the pipeline's budgets are set in.
#include <benchmark/benchmark.h>

#include <bit>
#include <random>
#include <vector>

#include "core/fixed.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/scanline.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {
namespace {

WindowVertex make_vertex(double x, double y, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  WindowVertex v;
  v.x = snap_to_fixed(static_cast<float>(x));
  v.y = snap_to_fixed(static_cast<float>(y));
  v.z = u(rng);
  v.inv_w = 0.5f + u(rng);
  for (float& f : v.var) f = u(rng);
  return v;
}

// Counter-clockwise triangles with non-zero snapped area, each about `size` pixels across.
std::vector<WindowVertex> make_triangles(int count, double size, Viewport vp, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<WindowVertex> out;
  while (static_cast<int>(out.size()) < 3 * count) {
    const double cx = u(rng) * vp.width, cy = u(rng) * vp.height;
    WindowVertex v[3];
    for (auto& vert : v)
      vert = make_vertex(cx + (u(rng) - 0.5) * size, cy + (u(rng) - 0.5) * size, rng);
    const int64_t a = (int64_t{v[1].x} - v[0].x) * (int64_t{v[2].y} - v[0].y) -
                      (int64_t{v[2].x} - v[0].x) * (int64_t{v[1].y} - v[0].y);
    if (a == 0) continue;
    if (a < 0) std::swap(v[1], v[2]);
    out.insert(out.end(), v, v + 3);
  }
  return out;
}

// scan_tile over all tiles of a full-screen triangle: the fill rate.
void BM_ScanTileFullScreen(benchmark::State& state) {
  const Viewport vp{1024, 1024};
  std::mt19937 rng(1);
  TriangleSetup t;
  setup_triangle(make_vertex(-10, -10, rng), make_vertex(3000, -10, rng),
                 make_vertex(-10, 3000, rng), 4, vp, t);
  BlockMask blocks[kMaxBlocksPerTile];
  int64_t pixels = 0;
  for (auto _ : state) {
    for (int ty = 0; ty < vp.height; ty += kTileSize) {
      for (int tx = 0; tx < vp.width; tx += kTileSize) {
        const int n = scan_tile(t, tx, ty, blocks);
        for (int k = 0; k < n; ++k) pixels += std::popcount(blocks[k].mask);
      }
    }
  }
  benchmark::DoNotOptimize(pixels);
  state.SetItemsProcessed(pixels);  // items = covered pixels
}
BENCHMARK(BM_ScanTileFullScreen);

// Large triangles with many partial blocks along their edges.
void BM_ScanTileLargeTriangles(benchmark::State& state) {
  const Viewport vp{1024, 1024};
  const auto verts = make_triangles(64, 400, vp, 2);
  std::vector<TriangleSetup> setups;
  for (size_t i = 0; i < verts.size(); i += 3) {
    TriangleSetup t;
    if (setup_triangle(verts[i], verts[i + 1], verts[i + 2], 4, vp, t)) setups.push_back(t);
  }
  BlockMask blocks[kMaxBlocksPerTile];
  int64_t pixels = 0;
  for (auto _ : state) {
    for (const TriangleSetup& t : setups) {
      for (int ty = t.min_y / kTileSize * kTileSize; ty <= t.max_y; ty += kTileSize) {
        for (int tx = t.min_x / kTileSize * kTileSize; tx <= t.max_x; tx += kTileSize) {
          const int n = scan_tile(t, tx, ty, blocks);
          for (int k = 0; k < n; ++k) pixels += std::popcount(blocks[k].mask);
        }
      }
    }
  }
  benchmark::DoNotOptimize(pixels);
  state.SetItemsProcessed(pixels);
}
BENCHMARK(BM_ScanTileLargeTriangles);

// Tiny triangles (about 2 pixels across, 4 varyings): setup plus scan, per triangle.
void BM_SetupAndScanTiny(benchmark::State& state) {
  const Viewport vp{1920, 1080};
  const auto verts = make_triangles(4096, 2.0, vp, 3);
  BlockMask blocks[kMaxBlocksPerTile];
  int64_t pixels = 0, triangles = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < verts.size(); i += 3) {
      TriangleSetup t;
      ++triangles;
      if (!setup_triangle(verts[i], verts[i + 1], verts[i + 2], 4, vp, t)) continue;
      for (int ty = t.min_y / kTileSize * kTileSize; ty <= t.max_y; ty += kTileSize) {
        for (int tx = t.min_x / kTileSize * kTileSize; tx <= t.max_x; tx += kTileSize) {
          const int n = scan_tile(t, tx, ty, blocks);
          for (int k = 0; k < n; ++k) pixels += std::popcount(blocks[k].mask);
        }
      }
    }
  }
  benchmark::DoNotOptimize(pixels);
  state.SetItemsProcessed(triangles);  // items = triangles
}
BENCHMARK(BM_SetupAndScanTiny);

// Setup alone with the full set of varyings.
void BM_SetupTinyAllVaryings(benchmark::State& state) {
  const Viewport vp{1920, 1080};
  const auto verts = make_triangles(4096, 2.0, vp, 4);
  int64_t triangles = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < verts.size(); i += 3) {
      TriangleSetup t;
      benchmark::DoNotOptimize(
          setup_triangle(verts[i], verts[i + 1], verts[i + 2], kMaxVaryings, vp, t));
      benchmark::DoNotOptimize(t);
      ++triangles;
    }
  }
  state.SetItemsProcessed(triangles);
}
BENCHMARK(BM_SetupTinyAllVaryings);

// The scanline reference on a full-screen triangle.
void BM_ScanlineFullScreen(benchmark::State& state) {
  const Viewport vp{1024, 1024};
  std::mt19937 rng(1);
  TriangleSetup t;
  setup_triangle(make_vertex(-10, -10, rng), make_vertex(3000, -10, rng),
                 make_vertex(-10, 3000, rng), 4, vp, t);
  std::vector<Span> spans;
  spans.reserve(vp.height);
  int64_t pixels = 0;
  for (auto _ : state) {
    spans.clear();
    scanline_spans(t, spans);
    for (const Span& s : spans) pixels += s.x_last - s.x_first + 1;
  }
  benchmark::DoNotOptimize(pixels);
  state.SetItemsProcessed(pixels);
}
BENCHMARK(BM_ScanlineFullScreen);

}  // namespace
}  // namespace candela::raster
