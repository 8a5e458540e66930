// `candela bench --only api-views` and `--only api-memory` (opt-in): the public API as a program
// uses it (include/candela only), the C++ side of the Python overhead figure and the memory of
// a frame with every AOV.
//   api-views:  the Stanford bunny (its OBJ, framed and lit by the loader) from 100 cameras on a
//               circle around it (bench/python_views.py renders the same cameras from Python),
//               512x512, the rasterizer, every AOV: ms per frame (median and mean of 100).
//   api-memory: one 1920x1080 frame with every AOV: peak resident memory after loading and
//               after the render (getrusage), and the Frame's own arrays.
#include <candela/candela.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <vector>

#include "bench.h"

namespace candela::bench {
namespace {

// The views of bench/python_views.py: eye on a circle of radius 2.5 r about the bounds' centre,
// 0.4 r above it, 3.6 degrees apart.
Camera orbit_view(const SceneInfo& info, int i) {
  Float3 c, lo = info.bounds_min, hi = info.bounds_max;
  float r = 0;
  for (int k = 0; k < 3; ++k) c[k] = (lo[k] + hi[k]) / 2, r = std::max(r, (hi[k] - lo[k]) / 2);
  const float a = float(i) * 3.6f * 3.14159265f / 180;
  return Camera::look_at(
      {c[0] + 2.5f * r * std::cos(a), c[1] + 0.4f * r, c[2] + 2.5f * r * std::sin(a)}, c, {0, 1, 0},
      40, 0.05f * r, 10 * r);
}

RenderOptions all_aovs(int width, int height, int threads) {
  RenderOptions o;
  o.width = width, o.height = height, o.threads = threads;
  for (int a = 0; a < kAovCount; ++a) o.aovs.push_back(static_cast<Aov>(a));
  return o;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kB on Linux
}

}  // namespace

int run_api_bench(const BenchOptions& bo, bool views, bool memory) {
  const std::string path = bo.data_dir + "/meshes/stanford-bunny.obj";
  if (!std::filesystem::exists(path)) {
    std::printf("api:   skipped, %s not found (pass --data DIR)\n", path.c_str());
    return 0;
  }
  try {
    const Scene scene = Scene::load(path);
    const SceneInfo info = scene.info();
    const int threads = bo.threads.empty() ? 0 : bo.threads.back();
    if (views) {
      RenderOptions o = all_aovs(512, 512, threads);
      std::vector<double> ms;
      double outside = 0;  // the call's time outside render()'s own clock (returning the Frame)
      for (int i = 0; i < 100; ++i) {
        o.camera = orbit_view(info, i);
        const auto t0 = std::chrono::steady_clock::now();
        const Frame f = render(scene, o);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        outside += ms.back() - f.stats.ms_total;
      }
      const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
      std::sort(ms.begin(), ms.end());
      std::printf(
          "api-views: C++, bunny %zu triangles, 100 views 512x512, every AOV, %d threads: "
          "median %.2f ms, mean %.2f ms per frame; outside render() %.3f ms\n",
          info.triangles, threads, ms[ms.size() / 2], mean, outside / 100);
    }
    if (memory) {
      const double before = peak_rss_mb();
      RenderOptions o = all_aovs(1920, 1080, threads);
      o.camera = orbit_view(info, 0);
      const Frame f = render(scene, o);
      size_t bytes = f.color.size() * sizeof(float);
      for (int a = 0; a < kAovCount; ++a) {
        const Aov aov = static_cast<Aov>(a);
        bytes += aov_is_integer(aov) ? f.integers(aov)->size() * 4 : f.floats(aov)->size() * 4;
      }
      std::printf(
          "api-memory: 1920x1080, every AOV: peak RSS %.1f MB after loading, %.1f MB "
          "after the render; the Frame's arrays %.1f MB\n",
          before, peak_rss_mb(), double(bytes) / (1024.0 * 1024.0));
    }
  } catch (const Exception& e) {
    std::fprintf(stderr, "bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace candela::bench
