// `candela bench`: whole-frame rasterizer benchmarks, medians after a warm-up, at each thread
// count, on the workloads of raster_workloads.h (mesh, fill back to front and front to back,
// setup; helmet on request). With --vs-llvmpipe every figure is measured beside Mesa's llvmpipe
// on the same workload (llvmpipe_peer.h): frames alternate between the two renderers, so both
// see the same load, and the ratio is of the medians. A check frame compares what both did:
// fragments that passed the depth test (candela's stats against GL_SAMPLES_PASSED) and
// triangles (submitted against GL_PRIMITIVES_GENERATED).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "bench.h"
#include "core/timer.h"
#include "gi_bench.h"
#include "llvmpipe_peer.h"
#include "raster/frame_memory.h"
#include "raster/pipeline.h"
#include "raster_workloads.h"

namespace candela::bench {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One candela frame of the workload at `frame`, timed; NAN on error.
struct CandelaRunner {
  RasterWorkload& w;
  raster::RasterSettings settings;
  raster::Framebuffer fb;
  raster::FrameMemory memory;
  raster::RasterStats last;

  double frame(int frame) {
    w.animate(w.scene, frame);
    Stopwatch sw;
    const auto stats = raster::render(w.scene, settings, fb, &memory);
    const double t = sw.milliseconds();
    if (!stats) {
      std::fprintf(stderr, "bench: %s\n", stats.error().to_string().c_str());
      return NAN;
    }
    last = *stats;
    return t;
  }
};

std::vector<std::string> peer_args(WorkloadKind kind, const BenchOptions& o) {
  return {"--workload",  workload_name(kind),
          "--width",     std::to_string(o.width),
          "--height",    std::to_string(o.height),
          "--subdivide", std::to_string(o.subdivide),
          "--data",      o.data_dir};
}

void print_rate(const char* who, double ms, const RasterWorkload& w) {
  std::printf("%s %8.2f ms %8.2f %s", who, ms, w.work_per_frame / (ms * 1e3), w.rate_unit);
}

int bench_workload(WorkloadKind kind, const BenchOptions& o) {
  WorkloadOptions wo{o.width, o.height, o.subdivide, o.data_dir};
  auto w = make_workload(kind, wo);
  if (!w) {
    std::printf("%-8s skipped: %s\n", workload_name(kind), w.error().to_string().c_str());
    return 0;
  }
  auto fb = raster::make_framebuffer(o.width, o.height);
  if (!fb) {
    std::fprintf(stderr, "bench: %s\n", fb.error().to_string().c_str());
    return 1;
  }
  const bool peer_wanted = o.vs_llvmpipe && kind != WorkloadKind::Helmet;
  for (int threads : o.threads) {
    CandelaRunner c{*w, {}, *fb, {}, {}};
    c.settings.threads = threads;
    std::vector<double> ours, theirs;
    std::optional<LlvmpipePeer> peer;
    if (peer_wanted) {
      auto p = LlvmpipePeer::start(o.llvmpipe_runner, peer_args(kind, o), threads);
      if (!p) {
        std::fprintf(stderr, "bench: %s\n", p.error().to_string().c_str());
        return 1;
      }
      peer.emplace(std::move(p).value());
    }
    // Frames alternate one by one: candela, llvmpipe, candela, ...
    for (int f = 0; f < o.warmup + o.frames; ++f) {
      const double t = c.frame(f);
      if (std::isnan(t)) return 1;
      if (f >= o.warmup) ours.push_back(t);
      if (peer) {
        auto ms = peer->frames(f, 1);
        if (!ms) {
          std::fprintf(stderr, "bench: %s\n", ms.error().to_string().c_str());
          return 1;
        }
        if (f >= o.warmup) theirs.push_back(ms->front());
      }
    }
    std::printf("%-8s %s, %d thread%s: ", workload_name(kind), w->label.c_str(), threads,
                threads == 1 ? " " : "s");
    const double m_ours = median(ours);
    print_rate("candela", m_ours, *w);
    if (!peer) {
      std::printf("\n");
      continue;
    }
    const double m_theirs = median(theirs);
    print_rate(" | llvmpipe", m_theirs, *w);
    std::printf(" | candela %.2fx\n", m_theirs / m_ours);
    // The workloads match: the same fragments pass the depth test, the same triangles go in.
    c.frame(0);
    auto counts = peer->check(0);
    if (!counts) {
      std::fprintf(stderr, "bench: %s\n", counts.error().to_string().c_str());
      return 1;
    }
    const double ours_passed = static_cast<double>(c.last.fragments_shaded);
    const double theirs_passed = static_cast<double>(counts->samples_passed);
    std::printf(
        "         check (frame 0): fragments passed candela %.0f, llvmpipe %.0f (%+.3f%%); "
        "triangles submitted candela %zu, llvmpipe %llu; %s\n",
        ours_passed, theirs_passed,
        theirs_passed > 0 ? 100.0 * (ours_passed - theirs_passed) / theirs_passed : 0.0,
        c.last.triangles_submitted, static_cast<unsigned long long>(counts->primitives_generated),
        peer->renderer().c_str());
  }
  return 0;
}

}  // namespace

int run_bench(const BenchOptions& o) {
  const auto wanted = [&](const char* name) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), name) != o.only.end();
  };
  std::printf("candela bench: %d warm-up + %d measured frames, median reported%s\n", o.warmup,
              o.frames, o.vs_llvmpipe ? ", frames alternated with llvmpipe" : "");
  if (o.vs_llvmpipe && o.llvmpipe_runner.empty()) {
    std::fprintf(stderr,
                 "bench: --vs-llvmpipe needs candela-llvmpipe beside candela-bench (built when "
                 "Mesa's OSMesa, Debian's libosmesa6-dev, is installed)\n");
    return 1;
  }
  int rc = 0;
  if (wanted("mesh")) rc |= bench_workload(WorkloadKind::Mesh, o);
  if (wanted("fill")) {
    rc |= bench_workload(WorkloadKind::FillBackToFront, o);
    rc |= bench_workload(WorkloadKind::FillFrontToBack, o);
  }
  if (wanted("setup")) rc |= bench_workload(WorkloadKind::Setup, o);
  if (wanted("trace"))
    rc |= run_trace_bench(
        {o.threads, o.frames, o.warmup, o.data_dir, o.examples_dir + "/whitted.json"});
  if (wanted("radiosity")) rc |= run_radiosity_bench(o.examples_dir, o.threads);
  const auto named = [&](const char* name) {
    return std::find(o.only.begin(), o.only.end(), name) != o.only.end();
  };
  if (named("helmet")) rc |= bench_workload(WorkloadKind::Helmet, o);  // opt-in: textured
  if (named("gi") || named("gi-path") || named("gi-rms") ||
      named("gi-photon")) {  // opt-in: minutes
    GiBenchOptions g{o.threads, o.frames, o.warmup, o.examples_dir, o.gi_reference_spp};
    g.path = named("gi") || named("gi-path");
    g.rms = named("gi") || named("gi-rms");
    g.photon = named("gi") || named("gi-photon");
    rc |= run_gi_bench(g);
  }
  if (named("npr")) rc |= run_npr_bench(o);  // opt-in
  if (named("api-views") || named("api-memory"))
    rc |= run_api_bench(o, named("api-views"), named("api-memory"));
  if (named("trace-verify"))  // opt-in: slow
    rc |= run_trace_verify(o.data_dir, o.threads.empty() ? 0 : o.threads.back());
  if (named("trace-accel"))  // opt-in: the structures side by side
    rc |= run_accel_bench({o.threads, o.frames, o.warmup, o.data_dir, ""});
  if (named("trace-scaling"))  // opt-in: minutes
    rc |= run_trace_scaling({o.threads, o.frames, o.warmup, o.data_dir, ""});
  return rc;
}

}  // namespace candela::bench
