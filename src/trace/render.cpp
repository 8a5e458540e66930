// The ray tracer's frame loop (see render.h): build the trace scene, then one parallel_for over
// tiles; each tile owns its pixels and its ray counters, summed in tile order afterwards.
#include "trace/render.h"

#include <atomic>
#include <string>

#include "color/encode.h"
#include "core/fixed.h"
#include "core/timer.h"
#include "trace/camera_rays.h"

namespace candela::trace {

namespace {

Result<bool> check_settings(const TraceSettings& settings, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be between 1 and " + std::to_string(kMaxImageSize) + " per side"};
  if (settings.spp < 1 || settings.spp > kMaxSpp)
    return Error{"", 0, "--spp must be between 1 and " + std::to_string(kMaxSpp)};
  if (settings.max_depth < 0 || settings.max_depth > kMaxTraceDepth)
    return Error{"", 0, "--max-depth must be between 0 and " + std::to_string(kMaxTraceDepth)};
  if (const auto& w = settings.window;
      w && (w->x < 0 || w->row < 0 || w->width < 1 || w->height < 1 || w->x + w->width > width ||
            w->row + w->height > height))
    return Error{"", 0,
                 "the pixel window lies outside the " + std::to_string(width) + "x" +
                     std::to_string(height) + " frame"};
  return true;
}

}  // namespace

Result<TraceStats> render_trace(const scene::Scene& scene, const TraceSettings& settings, int width,
                                int height, TraceImage& image) {
  if (auto ok = check_settings(settings, width, height); !ok) return ok.error();
  if (auto camera =
          make_camera_rays(settings.camera ? *settings.camera : scene.camera, width, height);
      !camera)
    return camera.error();
  parallel::Executor executor(settings.threads);
  Stopwatch build_time;
  auto ts = build_trace_scene(scene, settings.accel, settings.tessellate, executor);
  if (!ts) return ts.error();
  const double ms_build = build_time.milliseconds();
  auto stats = render_trace(*ts, settings, width, height, image, executor);
  if (stats) stats->ms_build = ms_build, stats->build = ts->stats;
  return stats;
}

Color trace_pixel(const TraceScene& ts, const CameraRays& camera, const CameraCone& cone,
                  const TraceSettings& settings, const WhittedSettings& ws, int x, int y,
                  RayCounts& counts, WhittedScratch& scratch) {
  const uint32_t spp = static_cast<uint32_t>(settings.spp);
  Color sum;
  for (uint32_t i = 0; i < spp; ++i) {
    const Vec2 off = pixel_sample_offset(static_cast<uint32_t>(x), static_cast<uint32_t>(y), i, spp,
                                         settings.seed, settings.filter);
    const Ray ray = camera_ray(camera, static_cast<float>(x) + 0.5f + off.x,
                               static_cast<float>(y) + 0.5f + off.y);
    ++counts.primary;
    sum += whitted_radiance(ts, ws, ray, camera_ray_cone(cone, ray), 0, 1.0f, counts, scratch);
  }
  return sum;
}

Result<TraceStats> render_trace(const TraceScene& ts, const TraceSettings& settings, int width,
                                int height, TraceImage& image, parallel::Executor& executor) {
  if (auto ok = check_settings(settings, width, height); !ok) return ok.error();
  auto camera =
      make_camera_rays(settings.camera ? *settings.camera : ts.scene->camera, width, height);
  if (!camera) return camera.error();
  TraceStats stats;
  stats.threads = executor.threads();
  const PixelWindow win = settings.window.value_or(PixelWindow{0, 0, width, height});
  image.width = win.width;
  image.height = win.height;
  image.pixels.assign(size_t(win.width) * win.height, Color{});
  const int tiles_x = (win.width + kTraceTile - 1) / kTraceTile;
  const int tiles_y = (win.height + kTraceTile - 1) / kTraceTile;
  const size_t tiles = size_t(tiles_x) * tiles_y;
  std::vector<RayCounts> tile_counts(tiles);
  WhittedSettings ws{settings.max_depth, settings.min_weight};
  ws.shadows = settings.shadows;
  const CameraCone cone = make_camera_cone(*camera);
  const float inv_spp = 1.0f / static_cast<float>(settings.spp);
  std::atomic<size_t> done{0};
  Stopwatch render_time;
  executor.parallel_for(tiles, 1, [&](size_t begin, size_t end) {
    WhittedScratch scratch;
    for (size_t t = begin; t < end; ++t) {
      if (cancelled(settings.progress)) return;
      RayCounts& counts = tile_counts[t];
      const int x0 = static_cast<int>(t % tiles_x) * kTraceTile;
      const int r0 = static_cast<int>(t / tiles_x) * kTraceTile;
      for (int row = r0; row < std::min(r0 + kTraceTile, win.height); ++row) {
        const int y = height - 1 - (win.row + row);  // window y is up, rows run down
        for (int x = x0; x < std::min(x0 + kTraceTile, win.width); ++x)
          image.pixels[size_t(row) * win.width + x] =
              trace_pixel(ts, *camera, cone, settings, ws, win.x + x, y, counts, scratch) * inv_spp;
      }
      report(settings.progress, double(++done) / double(tiles), "whitted");
    }
  });
  if (cancelled(settings.progress)) return Error{"", 0, "cancelled"};
  stats.ms_render = render_time.milliseconds();
  for (const RayCounts& c : tile_counts) stats.rays.add(c);
  return stats;
}

Image8 to_srgb8(const TraceImage& image) {
  return color::encode_srgb8(image.width, image.height, [&](int x, int y) {
    return image.pixels[size_t(y) * image.width + x];
  });
}

}  // namespace candela::trace
