// Tessellator benchmarks (scene/tessellate.h): polygons of N vertices in, triangles out;
// items/s = triangles/s. Workloads: a star (N points on two radii, simple, half of them
// reflex), a comb (N/2 teeth: N/2 split and merge vertices, N/2 active edges), and a random
// N-gon (self-intersecting, about N^2/10 crossings), under the nonzero rule. Where GLU is
// installed (libglu1-mesa-dev), its tessellator (gluTess*, the peer) runs the same polygons
// beside it, counting the triangles it emits through its edge-flag callback (which makes it
// emit independent triangles, as candela does).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>
#include <vector>

#include "scene/tessellate.h"

#ifdef CANDELA_HAVE_GLU
#include <GL/glu.h>
#endif

namespace candela::scene {
namespace {

std::vector<Vec2d> star(size_t n) {
  std::vector<Vec2d> p(n);
  for (size_t k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * double(k) / double(n), r = k % 2 ? 40 : 100;
    p[k] = {r * std::cos(a), r * std::sin(a)};
  }
  return p;
}

std::vector<Vec2d> comb(size_t n) {
  std::vector<Vec2d> p = {{0, 0}, {double(n), 0}};
  for (size_t k = n / 2; k-- > 0;) {
    p.push_back({2.0 * double(k) + 1.5, 100});
    p.push_back({2.0 * double(k) + 0.5, 10});
  }
  return p;
}

std::vector<Vec2d> random_polygon(size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1000);
  std::vector<Vec2d> p(n);
  for (auto& v : p) v = {u(rng), u(rng)};
  return p;
}

template <class Make>
void run_candela(benchmark::State& state, Make make) {
  const std::vector<std::vector<Vec2d>> polygon = {make(size_t(state.range(0)))};
  size_t triangles = 0;
  for (auto _ : state) {
    auto t = tessellate(polygon, FillRule::NonZero);
    triangles += t->triangles.size();
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(int64_t(triangles));
  state.counters["triangles"] = double(triangles) / double(state.iterations());
}

void BM_TessellateStar(benchmark::State& s) {
  run_candela(s, star);
}
void BM_TessellateComb(benchmark::State& s) {
  run_candela(s, comb);
}
void BM_TessellateRandom(benchmark::State& s) {
  run_candela(s, random_polygon);
}
BENCHMARK(BM_TessellateStar)->Arg(16)->Arg(256)->Arg(4096)->Arg(65536);
BENCHMARK(BM_TessellateComb)->Arg(256)->Arg(4096)->Arg(65536);
BENCHMARK(BM_TessellateRandom)->Arg(16)->Arg(64)->Arg(256);

#ifdef CANDELA_HAVE_GLU
struct GluRun {
  size_t vertices = 0;
  std::deque<std::array<GLdouble, 3>> combined;  // GLU keeps pointers: a deque never moves them
};
void GLAPIENTRY glu_vertex(void*, void* run) {
  ++static_cast<GluRun*>(run)->vertices;
}
void GLAPIENTRY glu_begin(GLenum, void*) {}
void GLAPIENTRY glu_edge_flag(GLboolean, void*) {}
void GLAPIENTRY glu_combine(GLdouble coords[3], void* [4], GLfloat[4], void** out, void* run) {
  auto& store = static_cast<GluRun*>(run)->combined;
  store.push_back({coords[0], coords[1], coords[2]});
  *out = store.back().data();
}

template <class Make>
void run_glu(benchmark::State& state, Make make) {
  const std::vector<Vec2d> p = make(size_t(state.range(0)));
  std::vector<std::array<GLdouble, 3>> coords(p.size());
  for (size_t k = 0; k < p.size(); ++k) coords[k] = {p[k].x, p[k].y, 0};
  GLUtesselator* tess = gluNewTess();
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  gluTessNormal(tess, 0, 0, 1);
  gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(glu_begin));
  gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(glu_vertex));
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(glu_edge_flag));
  gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(glu_combine));
  size_t triangles = 0;
  for (auto _ : state) {
    GluRun run;
    gluTessBeginPolygon(tess, &run);
    gluTessBeginContour(tess);
    for (auto& c : coords) gluTessVertex(tess, c.data(), c.data());
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    triangles += run.vertices / 3;
  }
  gluDeleteTess(tess);
  state.SetItemsProcessed(int64_t(triangles));
  state.counters["triangles"] = double(triangles) / double(state.iterations());
}

void BM_GluTessStar(benchmark::State& s) {
  run_glu(s, star);
}
void BM_GluTessComb(benchmark::State& s) {
  run_glu(s, comb);
}
void BM_GluTessRandom(benchmark::State& s) {
  run_glu(s, random_polygon);
}
BENCHMARK(BM_GluTessStar)->Arg(16)->Arg(256)->Arg(4096);
BENCHMARK(BM_GluTessComb)->Arg(256)->Arg(4096);
BENCHMARK(BM_GluTessRandom)->Arg(16)->Arg(64)->Arg(256);
#endif

}  // namespace
}  // namespace candela::scene
