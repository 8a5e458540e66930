// draw2d benchmarks: random lines at 1920x1080 (sub-pixel DDA aliased, Bresenham, Wu, and
// area-coverage anti-aliased), polygon fill throughput (aliased scanline and area coverage,
// Mpixels/s as items), and an SVG of 100,000 path segments parsed and rendered.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "draw2d/canvas.h"
#include "draw2d/coverage_fill.h"
#include "draw2d/line_area.h"
#include "draw2d/line_bresenham.h"
#include "draw2d/line_subpixel.h"
#include "draw2d/line_wu.h"
#include "draw2d/polygon_fill.h"
#include "draw2d/render_drawing.h"
#include "io/svg.h"

namespace candela::draw2d {
namespace {

constexpr int kW = 1920, kH = 1080;

std::vector<Vec2d> random_points(size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0, kW), y(0, kH);
  std::vector<Vec2d> p(n);
  for (auto& v : p) v = {x(rng), y(rng)};
  return p;
}

// state.range(0) lines per iteration; items/s = lines/s.
void BM_LinesSubpixel(benchmark::State& state) {
  const auto p = random_points(size_t(state.range(0)) * 2);
  draw2d::Canvas c = *make_canvas(kW, kH);
  const CanvasRgba paint{1, 1, 1, 1};
  for (auto _ : state) {
    for (size_t i = 0; i + 1 < p.size(); i += 2)
      draw2d::subpixel_line(p[i], p[i + 1], c.scissor, [&](int x, int y) { c.at(x, y) = paint; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LinesSubpixel)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_LinesBresenham(benchmark::State& state) {
  const auto p = random_points(size_t(state.range(0)) * 2);
  draw2d::Canvas c = *make_canvas(kW, kH);
  const CanvasRgba paint{1, 1, 1, 1};
  for (auto _ : state) {
    for (size_t i = 0; i + 1 < p.size(); i += 2)
      draw2d::bresenham_line(int(p[i].x), int(p[i].y), int(p[i + 1].x), int(p[i + 1].y),
                             [&](int x, int y) { c.at(x, y) = paint; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LinesBresenham)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_LinesWu(benchmark::State& state) {
  const auto p = random_points(size_t(state.range(0)) * 2);
  draw2d::Canvas c = *make_canvas(kW, kH);
  const CanvasRgba paint{1, 1, 1, 1};
  for (auto _ : state) {
    for (size_t i = 0; i + 1 < p.size(); i += 2)
      draw2d::wu_line(p[i], p[i + 1], c.scissor,
                      [&](int x, int y, float k) { draw2d::blend_pixel(c, x, y, k, paint); });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LinesWu)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_LinesArea(benchmark::State& state) {
  const auto p = random_points(size_t(state.range(0)) * 2);
  draw2d::Canvas c = *make_canvas(kW, kH);
  draw2d::CoverageScratch scratch;
  for (auto _ : state) {
    for (size_t i = 0; i + 1 < p.size(); i += 2)
      draw2d::draw_line_area(c, p[i], p[i + 1], 1.0, {1, 1, 1, 1}, scratch);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LinesArea)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// 1000 random triangles and a 60-vertex star per iteration; items = pixels covered (so
// items/s reads as pixels/s).
Polygon fill_scene() {
  const auto p = random_points(3000);
  Polygon poly;
  for (size_t i = 0; i + 2 < p.size(); i += 3) poly.push_back({p[i], p[i + 1], p[i + 2]});
  return poly;
}

void BM_FillScanline(benchmark::State& state) {
  const Polygon poly = fill_scene();
  draw2d::Canvas c = *make_canvas(kW, kH);
  draw2d::FillScratch s;
  size_t pixels = 0;
  for (auto _ : state) {
    for (const Ring& r : poly)
      scanline_fill({r}, FillRule::NonZero, c.scissor, s, [&](int y, int x0, int x1) {
        draw2d::blend_span(c, y, x0, x1, {0.5f, 0.5f, 0.5f, 1});
        pixels += size_t(x1 - x0);
      });
  }
  state.SetItemsProcessed(int64_t(pixels));
}
BENCHMARK(BM_FillScanline)->Unit(benchmark::kMillisecond);

void BM_FillCoverage(benchmark::State& state) {
  const Polygon poly = fill_scene();
  draw2d::Canvas c = *make_canvas(kW, kH);
  draw2d::CoverageScratch s;
  size_t pixels = 0;
  for (auto _ : state) {
    for (const Ring& r : poly)
      coverage_fill({r}, FillRule::NonZero, c.scissor, s,
                    [&](int y, int x0, int x1, const float* k) {
                      draw2d::blend_row(c, y, x0, x1, k, {0.25f, 0.25f, 0.25f, 0.5f});
                      pixels += size_t(x1 - x0);
                    });
  }
  state.SetItemsProcessed(int64_t(pixels));
}
BENCHMARK(BM_FillCoverage)->Unit(benchmark::kMillisecond);

// 1000 paths of 100 segments each (lines, quadratics, cubics, arcs in turn), as a random walk
// with steps of up to 40 user units, filled translucent and stroked: 100,000 segments.
std::string svg_100k_segments() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(40, 960), step(-20, 20);
  std::string s =
      "<svg xmlns='http://www.w3.org/2000/svg' width='1920' height='1080' viewBox='0 0 1000 1000'>";
  for (int k = 0; k < 1000; ++k) {
    double x = u(rng), y = u(rng);
    s += "<path fill='rgb(" + std::to_string(k % 255) +
         ",100,200)' fill-opacity='0.3' stroke='black' d='M" + std::to_string(x) + "," +
         std::to_string(y);
    for (int i = 0; i < 100; ++i) {
      const char* cmds[4] = {" l", " q", " c", " a"};
      const int kind = i % 4;
      s += cmds[kind];
      if (kind == 3) s += "10,7 0 0 1";
      const int pairs = kind == 0 || kind == 3 ? 1 : kind == 1 ? 2 : 3;
      for (int q = 0; q < pairs; ++q) {  // appends: GCC 12 -O3 warns falsely (-Wrestrict) on +
        s += ' ';
        s += std::to_string(step(rng));
        s += ',';
        s += std::to_string(step(rng));
      }
    }
    s += " z'/>";
  }
  return s + "</svg>";
}

void BM_Svg100kSegments(benchmark::State& state) {
  const std::string text = svg_100k_segments();
  for (auto _ : state) {
    auto d = io::parse_svg(text, "bench.svg");
    auto c = draw2d::render_drawing(*d, kW, kH);
    benchmark::DoNotOptimize(c->pixels.data());
  }
}
BENCHMARK(BM_Svg100kSegments)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace candela::draw2d
