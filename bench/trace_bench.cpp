// `candela bench --only trace` and `--only trace-verify`: BVH build, primary and incoherent ray
// rates on the bunny (ray_bench.h) and the Whitted example at 1920x1080, medians after warm-up.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "bench.h"
#include "core/timer.h"
#include "io/obj.h"
#include "io/scene_file.h"
#include "ray_bench.h"
#include "trace/render.h"

namespace candela::bench {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

template <class F>
double median_ms(const TraceBenchOptions& o, F&& run) {
  std::vector<double> ms;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    const double t = run();
    if (i >= o.warmup) ms.push_back(t);
  }
  return median(ms);
}

}  // namespace

int run_trace_bench(const TraceBenchOptions& o) {
  const std::string bunny = o.data_dir + "/meshes/stanford-bunny.obj";
  scene::Scene sc;
  sc.materials.push_back({});
  if (auto r = io::add_obj(sc, bunny, scene::kNone, nullptr); !r || sc.meshes.empty()) {
    std::fprintf(stderr, "bench: cannot load %s\n", bunny.c_str());
    return 1;
  }
  const scene::Mesh& mesh = sc.meshes[0];
  std::string whitted = o.whitted_scene;
  auto wscene = io::load_scene_file(whitted);
  if (!wscene)
    std::fprintf(stderr, "bench: %s (Whitted figures skipped)\n",
                 wscene.error().to_string().c_str());
  std::printf("trace bench: %d warm-up + %d measured runs, median reported; bunny %zu triangles\n",
              o.warmup, o.frames, mesh.triangle_count());
  std::printf("%-8s %12s %16s %19s %14s %14s\n", "threads", "BVH build ms", "primary Mrays/s",
              "incoherent Mrays/s", "whitted 1spp s", "whitted 4spp s");
  for (int t : o.threads) {
    parallel::Executor ex(t);
    const double build_ms = median_ms(o, [&] {
      Stopwatch sw;
      const trace::MeshAccel m = trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex);
      return sw.milliseconds();
    });
    const trace::MeshAccel m = trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex);
    bench::PrimaryHits hits;
    bench::bench_primary(m, ex, &hits);
    std::vector<double> primary, incoherent;
    for (int i = 0; i < o.warmup + o.frames; ++i) {
      const RayBenchResult p = bench_primary(m, ex, nullptr);
      const RayBenchResult q = bench_incoherent(m, hits, ex);
      if (i >= o.warmup) primary.push_back(p.mrays_per_s()), incoherent.push_back(q.mrays_per_s());
    }
    double w1 = 0, w4 = 0;
    if (wscene) {
      for (int spp : {1, 4}) {
        trace::TraceSettings s;
        s.threads = t;
        s.spp = spp;
        trace::TraceImage img;
        const double ms = median_ms(o, [&] {
          Stopwatch sw;
          (void)trace::render_trace(*wscene, s, kBenchWidth, bench::kBenchHeight, img);
          return sw.milliseconds();
        });
        (spp == 1 ? w1 : w4) = ms / 1e3;
      }
    }
    std::printf("%-8d %12.2f %16.2f %19.2f %14.3f %14.3f\n", t, build_ms, median(primary),
                median(incoherent), w1, w4);
  }
  return 0;
}

int run_trace_verify(const std::string& data_dir, int threads) {
  const std::string bunny = data_dir + "/meshes/stanford-bunny.obj";
  scene::Scene sc;
  sc.materials.push_back({});
  if (auto r = io::add_obj(sc, bunny, scene::kNone, nullptr); !r || sc.meshes.empty()) {
    std::fprintf(stderr, "bench: cannot load %s\n", bunny.c_str());
    return 1;
  }
  parallel::Executor ex(threads);
  const AccelAgreement a = verify_accels(sc.meshes[0], 100000, 1, ex);
  std::printf(
      "trace verify: %llu rays on the bunny, %llu hit; BVH %.0f ms, grid %.0f ms, brute force %.0f "
      "ms\n"
      "  nearest (t, triangle) mismatches %llu, any-hit mismatches %llu: %s\n",
      (unsigned long long)a.rays, (unsigned long long)a.hits, a.ms[0], a.ms[1], a.ms[2],
      (unsigned long long)a.nearest_mismatches, (unsigned long long)a.any_mismatches,
      a.nearest_mismatches + a.any_mismatches == 0 ? "all agree" : "MISMATCH");
  return a.nearest_mismatches + a.any_mismatches == 0 ? 0 : 1;
}

}  // namespace candela::bench
