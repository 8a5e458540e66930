// The ray tracer on the command line (see trace_command.h): options to TraceSettings, render,
// PNG out, --stats; and `candela bench`'s ray-tracing figures, medians after warm-up.
#include "trace_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/timer.h"
#include "io/image_file.h"
#include "io/obj.h"
#include "io/scene_file.h"
#include "trace/ray_bench.h"
#include "trace/render.h"

namespace candela::app {

void add_trace_options(CLI::App& r, TraceOptions& o) {
  r.add_option("--renderer", o.renderer, "raster (default) or whitted (recursive ray tracing)")
      ->check(CLI::IsMember({"raster", "whitted"}))
      ->capture_default_str();
  r.add_option("--spp", o.spp, "ray tracer: samples per pixel (stratified, jittered)")
      ->check(CLI::Range(1, trace::kMaxSpp));
  r.add_option("--filter", o.filter, "ray tracer: pixel filter, box or tent")
      ->check(CLI::IsMember({"box", "tent"}));
  r.add_option("--seed", o.seed, "ray tracer: seed of the sample positions");
  r.add_option("--max-depth", o.max_depth, "ray tracer: recursion depth (default 8)")
      ->check(CLI::Range(0, trace::kMaxTraceDepth));
  r.add_option("--min-weight", o.min_weight, "ray tracer: path weight below which recursion stops")
      ->check(CLI::Range(0.0f, 1.0f));
  r.add_option("--accel", o.accel, "ray tracer: bvh (default), grid or none (brute force)")
      ->check(CLI::IsMember({"bvh", "grid", "none"}));
  r.add_flag("--tessellate", o.tessellate,
             "ray tracer: intersect the triangles of spheres, planes and cubes, not the exact shapes");
}

namespace {

trace::TraceSettings settings_from(const TraceOptions& o, int threads) {
  trace::TraceSettings s;
  s.threads = threads;
  s.spp = o.spp;
  s.filter = o.filter == "tent" ? trace::PixelFilter::Tent : trace::PixelFilter::Box;
  s.seed = o.seed;
  s.max_depth = o.max_depth;
  s.min_weight = o.min_weight;
  s.accel = o.accel == "grid" ? trace::AccelKind::Grid
            : o.accel == "none" ? trace::AccelKind::None
                                : trace::AccelKind::Bvh;
  s.tessellate = o.tessellate;
  return s;
}

void print_trace_stats(const trace::TraceStats& s, const std::string& accel) {
  const trace::RayCounts& r = s.rays;
  const trace::SceneBuildStats& b = s.build;
  std::fprintf(stderr,
               "scene:     %zu instances (%zu analytic, %zu dropped), %zu meshes built, %zu graph edges cut\n"
               "triangles: %zu kept, %zu invalid (NaN/inf or bad index), %zu degenerate\n"
               "accel:     %s, %zu nodes, %zu leaves, SAH cost %.2f   build %8.2f ms (+%.2f ms top level)\n"
               "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction = %llu\n"
               "render:    %.2f ms on %d threads, %.2f Mrays/s\n"
               "depth:    ",
               b.instances, b.instances_analytic, b.instances_dropped, b.meshes_built, b.edges_cut,
               b.triangles, b.triangles_invalid, b.triangles_degenerate, accel.c_str(), b.nodes, b.leaves,
               b.sah_cost, b.ms_meshes, b.ms_top, static_cast<unsigned long long>(r.primary),
               static_cast<unsigned long long>(r.shadow), static_cast<unsigned long long>(r.reflection),
               static_cast<unsigned long long>(r.refraction), static_cast<unsigned long long>(r.total()),
               s.ms_render, s.threads, s.mrays_per_s());
  size_t last = 0;
  for (size_t d = 0; d < r.depth.size(); ++d)
    if (r.depth[d]) last = d;
  for (size_t d = 0; d <= last; ++d)
    std::fprintf(stderr, " %zu:%llu", d, static_cast<unsigned long long>(r.depth[d]));
  std::fprintf(stderr, "\n");
  if (r.nonfinite) std::fprintf(stderr, "warning:   %llu non-finite radiance values replaced by black\n",
                                static_cast<unsigned long long>(r.nonfinite));
}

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

int run_trace(const scene::Scene& scene, const TraceOptions& o, const std::string& output_png,
              bool stats, int threads, int width, int height) {
  trace::TraceSettings s = settings_from(o, threads);
  s.progress = true;
  trace::TraceImage image;
  auto result = trace::render_trace(scene, s, width, height, image);
  if (!result) {
    std::fprintf(stderr, "candela: %s\n", result.error().to_string().c_str());
    return 1;
  }
  if (auto w = io::write_png(output_png, trace::to_srgb8(image)); !w) {
    std::fprintf(stderr, "candela: %s\n", w.error().to_string().c_str());
    return 1;
  }
  if (stats) print_trace_stats(*result, o.accel);
  return 0;
}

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
  if (whitted.empty())
    whitted = (std::filesystem::path(CANDELA_DEFAULT_EXAMPLES) / "whitted.json")
                  .lexically_normal()
                  .string();
  auto wscene = io::load_scene_file(whitted);
  if (!wscene) std::fprintf(stderr, "bench: %s (Whitted figures skipped)\n", wscene.error().to_string().c_str());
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
    trace::PrimaryHits hits;
    trace::bench_primary(m, ex, &hits);
    std::vector<double> primary, incoherent;
    for (int i = 0; i < o.warmup + o.frames; ++i) {
      const trace::RayBenchResult p = trace::bench_primary(m, ex, nullptr);
      const trace::RayBenchResult q = trace::bench_incoherent(m, hits, ex);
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
          (void)trace::render_trace(*wscene, s, trace::kBenchWidth, trace::kBenchHeight, img);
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

}  // namespace candela::app
