// The GI frame loop (see render_gi.h): prepare the scene, lights and photon maps once, then
// passes of parallel tiles; each tile writes only its own pixels and counters.
#include "light/render_gi.h"

#include <algorithm>
#include <atomic>
#include <string>

#include "color/color_space.h"
#include "core/fixed.h"
#include "core/rng.h"
#include "core/timer.h"
#include "light/photon_map.h"
#include "light/sobol.h"
#include "trace/pixel_samples.h"

namespace candela::light {
namespace {

constexpr uint64_t kPathSalt = 0x70a7f00dull;

using color::luminance;

}  // namespace

GiFrame::GiFrame() = default;
GiFrame::~GiFrame() = default;

void GiAccumulator::to_image(trace::TraceImage& image) const {
  image.width = width;
  image.height = height;
  image.pixels.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) image.pixels[i] = mean(i);
}

double GiAccumulator::mean_variance() const {
  if (samples < 2 || sum.empty()) return 0;
  const double n = samples;
  double total = 0;
  for (size_t i = 0; i < sum.size(); ++i) {
    const double m = luminance(sum[i]) / n;
    const double var = std::max(0.0, (sum_sq[i] / n - m * m) * n / (n - 1));
    total += var / n;  // variance of the pixel's mean
  }
  return total / static_cast<double>(sum.size());
}

double GiStats::samples_per_s() const {
  return ms_render > 0 ? static_cast<double>(samples) * 1e3 / ms_render : 0;
}

Result<std::unique_ptr<GiFrame>> prepare_gi(const scene::Scene& scene, const GiSettings& settings,
                                            int width, int height, parallel::Executor& executor) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be between 1 and " + std::to_string(kMaxImageSize) + " per side"};
  if (settings.spp < 1 || settings.spp > (1 << 20))
    return Error{"", 0, "--spp must be between 1 and " + std::to_string(1 << 20)};
  if (settings.path.max_depth < 0 || settings.path.max_depth > trace::kMaxTraceDepth)
    return Error{"", 0,
                 "--max-depth must be between 0 and " + std::to_string(trace::kMaxTraceDepth)};
  if (settings.photon.max_bounces < 0 || settings.photon.max_bounces > trace::kMaxTraceDepth)
    return Error{"", 0,
                 "photon bounces (--max-depth) must be between 0 and " +
                     std::to_string(trace::kMaxTraceDepth)};
  auto camera =
      trace::make_camera_rays(settings.camera ? *settings.camera : scene.camera, width, height);
  if (!camera) return camera.error();
  auto frame = std::make_unique<GiFrame>();
  GiFrame& f = *frame;
  f.camera = *camera;
  f.width = width, f.height = height;
  Stopwatch sw;
  auto ts = trace::build_trace_scene(scene, settings.accel, false, executor);
  if (!ts) return ts.error();
  f.trace = std::move(ts).value();
  f.scene.trace = &f.trace;
  f.scene.lights = build_light_set(f.trace, settings.light_pick);
  f.ms_build = sw.milliseconds();
  if (settings.method == GiMethod::Photon) {
    if (!report(settings.progress, 0, "photons")) return Error{"", 0, "cancelled"};
    Stopwatch ps;
    f.photons = std::make_unique<PhotonMaps>(
        build_photon_maps(f.scene, settings.photon, settings.path, settings.seed, executor));
    f.ms_photons = ps.milliseconds();
    if (!report(settings.progress, 1, "photons")) return Error{"", 0, "cancelled"};
  }
  return frame;
}

Color gi_sample(const GiFrame& f, const GiSettings& settings, const trace::CameraCone& camera_cone,
                uint32_t x, uint32_t y, uint32_t index, PathCounts& counts) {
  PathSampler sampler = PathSampler::make(x, y, index, settings.seed ^ kPathSalt);
  // Positions from the pixel's scrambled Sobol points, numbered across passes.
  Vec2 off = sobol_pixel_sample(x, y, index, settings.seed);
  off = settings.filter == trace::PixelFilter::Tent
            ? Vec2{trace::sample_tent(off.x), trace::sample_tent(off.y)}
            : Vec2{off.x - 0.5f, off.y - 0.5f};
  const trace::Ray ray = trace::camera_ray(f.camera, static_cast<float>(x) + 0.5f + off.x,
                                           static_cast<float>(y) + 0.5f + off.y);
  const trace::RayCone cone = trace::camera_ray_cone(camera_cone, ray);
  return settings.method == GiMethod::Photon
             ? photon_radiance(f.scene, *f.photons, settings.photon, settings.path, ray, cone,
                               sampler, counts)
             : path_radiance(f.scene, settings.path, ray, cone, sampler, counts);
}

PathCounts render_gi_pass(const GiFrame& f, const GiSettings& settings, uint32_t count,
                          GiAccumulator& acc, parallel::Executor& executor) {
  const int height = f.height;
  const trace::PixelWindow win =
      settings.window.value_or(trace::PixelWindow{0, 0, f.width, f.height});
  const int width = win.width;
  if (acc.width != width || acc.height != win.height ||
      acc.sum.size() != size_t(width) * win.height) {
    acc.width = width, acc.height = win.height, acc.samples = 0;
    acc.sum.assign(size_t(width) * win.height, Color{});
    acc.sum_sq.assign(size_t(width) * win.height, 0.0);
  }
  const uint32_t first = acc.samples;
  const int tiles_x = (width + trace::kTraceTile - 1) / trace::kTraceTile;
  const int tiles_y = (win.height + trace::kTraceTile - 1) / trace::kTraceTile;
  const size_t tiles = size_t(tiles_x) * tiles_y;
  std::vector<PathCounts> tile_counts(tiles);
  std::atomic<size_t> done{0};
  const trace::CameraCone camera_cone = trace::make_camera_cone(f.camera);
  executor.parallel_for(tiles, 1, [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      if (cancelled(settings.progress)) return;
      PathCounts& counts = tile_counts[t];
      const int x0 = static_cast<int>(t % tiles_x) * trace::kTraceTile;
      const int r0 = static_cast<int>(t / tiles_x) * trace::kTraceTile;
      for (int row = r0; row < std::min(r0 + trace::kTraceTile, win.height); ++row) {
        const int y = height - 1 - (win.row + row);
        for (int x = x0; x < std::min(x0 + trace::kTraceTile, width); ++x) {
          const uint32_t ux = static_cast<uint32_t>(win.x + x), uy = static_cast<uint32_t>(y);
          Color sum;
          double sum_sq = 0;
          for (uint32_t i = 0; i < count; ++i) {
            const Color c = gi_sample(f, settings, camera_cone, ux, uy, first + i, counts);
            sum += c;
            const double l = luminance(c);
            sum_sq += l * l;
          }
          const size_t idx = size_t(row) * width + x;
          acc.sum[idx] += sum;
          acc.sum_sq[idx] += sum_sq;
        }
      }
      report(settings.progress, double(++done) / double(tiles),
             settings.method == GiMethod::Photon ? "photon" : "path");
    }
  });
  acc.samples += count;
  PathCounts total;
  for (const PathCounts& c : tile_counts) total.add(c);
  return total;
}

Result<GiStats> render_gi(const scene::Scene& scene, const GiSettings& settings, int width,
                          int height, trace::TraceImage& image, GiAccumulator* acc_out) {
  parallel::Executor executor(settings.threads);
  auto prepared = prepare_gi(scene, settings, width, height, executor);
  if (!prepared) return prepared.error();
  const std::unique_ptr<GiFrame>& frame = *prepared;
  GiStats stats;
  stats.threads = executor.threads();
  stats.build = frame->trace.stats;
  stats.ms_build = frame->ms_build;
  stats.ms_photons = frame->ms_photons;
  if (frame->photons) {
    stats.photons_global = frame->photons->global.size();
    stats.photons_caustic = frame->photons->caustic.size();
  }
  GiAccumulator local;
  GiAccumulator& acc = acc_out ? *acc_out : local;
  acc = GiAccumulator{};
  Stopwatch sw;
  stats.rays = render_gi_pass(*frame, settings, static_cast<uint32_t>(settings.spp), acc, executor);
  if (cancelled(settings.progress)) return Error{"", 0, "cancelled"};
  stats.ms_render = sw.milliseconds();
  stats.samples = static_cast<uint64_t>(settings.spp) * static_cast<uint64_t>(width) *
                  static_cast<uint64_t>(height);
  stats.mean_variance = acc.mean_variance();
  acc.to_image(image);
  return stats;
}

}  // namespace candela::light
