// `candela bench --only npr` (opt-in): the cost of the non-photorealistic passes on the mesh
// workload (raster_workloads.h: the bunny, Gouraud, at the bench size, 1080p by default). Each
// frame renders every variant in turn (plain, toon, lines, image edges, hatching, all of them),
// so that all see the same load; medians per variant and their ratio to the plain frame.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench.h"
#include "core/timer.h"
#include "raster/frame_memory.h"
#include "raster/pipeline.h"
#include "raster_workloads.h"

namespace candela::bench {

int run_npr_bench(const BenchOptions& o) {
  auto w = make_workload(WorkloadKind::Mesh, {o.width, o.height, o.subdivide, o.data_dir});
  if (!w) {
    std::printf("npr      skipped: %s\n", w.error().to_string().c_str());
    return 0;
  }
  auto fb = raster::make_framebuffer(o.width, o.height);
  if (!fb) {
    std::fprintf(stderr, "bench: %s\n", fb.error().to_string().c_str());
    return 1;
  }
  struct Variant {
    const char* name;
    raster::npr::NprSettings npr;
  };
  std::vector<Variant> variants(6);
  variants[0].name = "plain";
  variants[1].name = "toon", variants[1].npr.toon_bands = 3;
  variants[2].name = "lines", variants[2].npr.lines = true;
  variants[3].name = "edges", variants[3].npr.image_edges = true;
  variants[4].name = "hatch", variants[4].npr.hatching = true;
  variants[5].name = "all", variants[5].npr = {3, true, true, true};
  raster::FrameMemory memory;
  for (int threads : o.threads) {
    std::vector<std::vector<double>> ms(variants.size());
    std::vector<raster::RasterStats> last(variants.size());
    for (int f = 0; f < o.warmup + o.frames; ++f) {
      w->animate(w->scene, f);
      for (size_t v = 0; v < variants.size(); ++v) {
        raster::RasterSettings s;
        s.threads = threads;
        s.npr = variants[v].npr;
        Stopwatch sw;
        const auto stats = raster::render(w->scene, s, *fb, &memory);
        const double t = sw.milliseconds();
        if (!stats) {
          std::fprintf(stderr, "bench: %s\n", stats.error().to_string().c_str());
          return 1;
        }
        if (f >= o.warmup) ms[v].push_back(t);
        last[v] = *stats;
      }
    }
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double plain = median(ms[0]);
    for (size_t v = 0; v < variants.size(); ++v) {
      const double m = median(ms[v]);
      std::printf("npr      %s, %d thread%s: %-6s %8.2f ms (npr passes %7.2f ms) %5.2fx plain\n",
                  w->label.c_str(), threads, threads == 1 ? " " : "s", variants[v].name, m,
                  last[v].ms_npr, m / plain);
    }
  }
  return 0;
}

}  // namespace candela::bench
