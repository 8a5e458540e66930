// The ray tracers behind render() (candela/render.h): Whitted, path tracing and photon mapping.
// The scene is prepared once (trace::build_trace_scene, light::prepare_gi) on one executor (the
// render's task arena) and serves both the picture and the AOV rays. Path and photon render
// their samples in one pass, or with a time budget in passes of max(4, spp) until it runs out,
// handing a preview frame to options.preview between passes.
#include <algorithm>

#include "core/timer.h"
#include "light/photon_map.h"
#include "light/render_gi.h"
#include "render/errors.h"
#include "render/job.h"
#include "render/stats_report.h"
#include "trace/render.h"

namespace candela::api {
namespace {

trace::PixelFilter filter_of(const Job& job) {
  return job.options.trace.filter == PixelFilter::Tent ? trace::PixelFilter::Tent
                                                       : trace::PixelFilter::Box;
}

trace::AccelKind accel_of(const Job& job) {
  switch (job.options.trace.accel) {
    case Accel::Grid:
      return trace::AccelKind::Grid;
    case Accel::None:
      return trace::AccelKind::None;
    case Accel::Kd:
      return trace::AccelKind::Kd;
    case Accel::Bvh:
      break;
  }
  return trace::AccelKind::Bvh;
}

// pixels / samples (GiAccumulator::mean's division, so pictures match render_gi's).
void put_color(const std::vector<Color>& pixels, uint32_t samples, Frame& frame) {
  frame.color.resize(pixels.size() * 3);
  const float n = samples ? static_cast<float>(samples) : 1.0f;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Color c = pixels[i] / n;
    frame.color[3 * i] = c.x, frame.color[3 * i + 1] = c.y, frame.color[3 * i + 2] = c.z;
  }
}

}  // namespace

trace::TraceSettings whitted_settings(const Job& job) {
  const RenderOptions& o = job.options;
  trace::TraceSettings s;
  s.threads = o.threads;
  s.spp = o.spp > 0 ? o.spp : 1;
  s.filter = filter_of(job);
  s.seed = o.seed;
  s.max_depth = o.max_depth >= 0 ? o.max_depth : 8;
  s.min_weight = o.trace.min_weight;
  s.accel = accel_of(job);
  s.tessellate = o.trace.tessellate;
  s.shadows = o.trace.shadows == Shadows::Filtered ? trace::ShadowMode::Filtered
                                                   : trace::ShadowMode::Opaque;
  s.progress = job.progress;
  s.camera = &job.camera;
  if (s.spp > trace::kMaxSpp) raise("spp must be between 1 and " + std::to_string(trace::kMaxSpp));
  if (s.max_depth > trace::kMaxTraceDepth)
    raise("max_depth must be between 0 and " + std::to_string(trace::kMaxTraceDepth));
  return s;
}

void render_whitted(const Job& job, Frame& frame) {
  const RenderOptions& o = job.options;
  const trace::TraceSettings s = whitted_settings(job);
  const trace::CameraRays camera = take(trace::make_camera_rays(job.camera, job.width, job.height));
  parallel::Executor executor(s.threads);
  Stopwatch build;
  const trace::TraceScene ts =
      take(trace::build_trace_scene(job.scene, s.accel, s.tessellate, executor));
  const double ms_build = build.milliseconds();
  trace::TraceImage image;
  trace::TraceStats stats = take_checked(
      trace::render_trace(ts, s, job.width, job.height, image, executor), job, "whitted");
  stats.build = ts.stats;
  stats.ms_build = ms_build;
  put_color(image.pixels, 1, frame);
  std::vector<Color>().swap(image.pixels);
  if (job.aovs) trace_aovs(ts, camera, job, executor, frame);
  if (cancelled(job.progress)) throw Cancelled("aovs");
  frame.stats.spp = uint32_t(s.spp);
  frame.stats.report = whitted_report(stats, o.trace.accel);
}

light::GiSettings gi_settings(const Job& job) {
  const RenderOptions& o = job.options;
  light::GiSettings g;
  g.method = o.renderer == Renderer::Photon ? light::GiMethod::Photon : light::GiMethod::Path;
  g.threads = o.threads;
  g.spp = o.spp > 0 ? o.spp : 16;
  g.seed = o.seed;
  g.filter = filter_of(job);
  g.path.max_depth = g.photon.max_bounces = o.max_depth >= 0 ? o.max_depth : light::kGiMaxBounces;
  g.accel = accel_of(job);
  g.photon.global_photons = o.photon.global_photons;
  g.photon.caustic_photons = o.photon.caustic_photons;
  g.photon.k_nearest = o.photon.k_nearest;
  g.photon.gather_rays = o.photon.gather_rays;
  g.photon.max_radius = o.photon.max_radius;
  g.light_pick = o.trace.light_pick == LightPick::Uniform ? light::LightPick::Uniform
                                                          : light::LightPick::Power;
  g.progress = job.progress;
  g.camera = &job.camera;
  if (g.photon.global_photons < 0 || g.photon.caustic_photons < 0 || g.photon.k_nearest < 1 ||
      g.photon.gather_rays < 0 || !(g.photon.max_radius >= 0))
    raise(
        "photon: photon counts and gather rays must not be negative, k_nearest at least 1, "
        "max_radius not negative");
  return g;
}

void render_path_or_photon(const Job& job, Frame& frame) {
  const RenderOptions& o = job.options;
  const light::GiSettings g = gi_settings(job);
  parallel::Executor executor(g.threads);
  const std::unique_ptr<light::GiFrame> prepared = take_checked(
      light::prepare_gi(job.scene, g, job.width, job.height, executor), job, "photons");
  const light::GiFrame& f = *prepared;
  light::GiStats st;
  st.threads = executor.threads();
  st.build = f.trace.stats;
  st.ms_build = f.ms_build;
  st.ms_photons = f.ms_photons;
  if (f.photons)
    st.photons_global = f.photons->global.size(), st.photons_caustic = f.photons->caustic.size();
  light::GiAccumulator acc;
  const char* stage = g.method == light::GiMethod::Photon ? "photon" : "path";
  Stopwatch sw;
  if (o.time_budget_s <= 0) {
    st.rays = light::render_gi_pass(f, g, uint32_t(g.spp), acc, executor);
    if (cancelled(job.progress)) throw Cancelled(stage);
  } else {
    light::GiSettings pass = g;
    pass.progress = nullptr;  // the budget's fraction is the progress
    const uint32_t batch = uint32_t(std::max(4, g.spp));
    Stopwatch since_preview;
    while (sw.seconds() < o.time_budget_s) {
      st.rays.add(light::render_gi_pass(f, pass, batch, acc, executor));
      if (!report(job.progress, std::min(1.0, sw.seconds() / o.time_budget_s), stage))
        throw Cancelled(stage);
      if (o.preview && since_preview.seconds() >= o.preview_interval_s) {
        Frame preview;
        preview.width = frame.width, preview.height = frame.height;
        preview.renderer = frame.renderer, preview.tone = frame.tone;
        put_color(acc.sum, acc.samples, preview);
        preview.stats.spp = acc.samples;
        o.preview(preview);
        since_preview = Stopwatch{};
      }
    }
  }
  st.ms_render = sw.milliseconds();
  st.samples = uint64_t{acc.samples} * uint64_t(job.width) * uint64_t(job.height);
  st.mean_variance = acc.mean_variance();
  put_color(acc.sum, acc.samples, frame);
  frame.stats.spp = acc.samples;
  frame.stats.report = gi_report(st);
  if (job.aovs) trace_aovs(f.trace, f.camera, job, executor, frame);
  if (cancelled(job.progress)) throw Cancelled("aovs");
}

void render_tiles_traced(const Job& job, const TileSource& next, const TileSink& done,
                         FrameStats& stats) {
  Frame tile;
  tile.renderer = job.options.renderer;
  tile.tone = job.options.tone;
  const auto window_of = [&](const PixelRect& r) {
    check_rect(r, job);
    tile.width = r.width, tile.height = r.height;
    return trace::PixelWindow{r.x, r.y, r.width, r.height};
  };
  if (job.options.renderer == Renderer::Whitted) {
    trace::TraceSettings s = whitted_settings(job);
    parallel::Executor executor(s.threads);
    const trace::TraceScene ts =
        take(trace::build_trace_scene(job.scene, s.accel, s.tessellate, executor));
    while (const std::optional<PixelRect> r = next()) {
      s.window = window_of(*r);
      trace::TraceImage image;
      take_checked(trace::render_trace(ts, s, job.width, job.height, image, executor), job,
                   "whitted");
      put_color(image.pixels, 1, tile);
      done(*r, tile);
    }
    stats.spp = uint32_t(s.spp);
    return;
  }
  light::GiSettings g = gi_settings(job);
  parallel::Executor executor(g.threads);
  const std::unique_ptr<light::GiFrame> prepared = take_checked(
      light::prepare_gi(job.scene, g, job.width, job.height, executor), job, "photons");
  const char* stage = g.method == light::GiMethod::Photon ? "photon" : "path";
  while (const std::optional<PixelRect> r = next()) {
    g.window = window_of(*r);
    light::GiAccumulator acc;
    light::render_gi_pass(*prepared, g, uint32_t(g.spp), acc, executor);
    if (cancelled(job.progress)) throw Cancelled(stage);
    put_color(acc.sum, acc.samples, tile);
    done(*r, tile);
  }
  stats.spp = uint32_t(g.spp);
}

}  // namespace candela::api
