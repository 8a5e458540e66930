// render(scene, options) (candela/render.h): resolve the options into a Job (size, camera,
// AOVs, progress), dispatch to the renderer, time it.
#include <candela/render.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "core/fixed.h"
#include "core/timer.h"
#include "render/convert.h"
#include "render/errors.h"
#include "render/job.h"
#include "render/scene_impl.h"

namespace candela {
namespace {

using api::raise;

struct RendererName {
  Renderer renderer;
  const char* name;
};
constexpr RendererName kRenderers[] = {{Renderer::Raster, "raster"},
                                       {Renderer::Whitted, "whitted"},
                                       {Renderer::Path, "path"},
                                       {Renderer::Photon, "photon"},
                                       {Renderer::Radiosity, "radiosity"}};

// The size a render gets: the options', else the OpenCV camera's own, else the scene's; one of
// width and height given keeps the default's aspect for the other.
void resolve_size(const RenderOptions& o, const scene::Scene& s, const scene::Camera& cam, int& w,
                  int& h) {
  if (o.width < 0 || o.height < 0)
    raise("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
          " is negative");
  int dw = s.image.width, dh = s.image.height;
  if (cam.opencv) dw = cam.opencv->width, dh = cam.opencv->height;
  w = o.width, h = o.height;
  if (w == 0 && h == 0)
    w = dw, h = dh;
  else if (w == 0 && dh > 0)
    w = std::max(1, int(std::lround(double(h) * dw / dh)));
  else if (h == 0 && dw > 0)
    h = std::max(1, int(std::lround(double(w) * dh / dw)));
  if (w < 1 || h < 1)
    raise("image size " + std::to_string(w) + "x" + std::to_string(h) + " is empty");
  if (w > kMaxImageSize || h > kMaxImageSize)
    raise("image size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the maximum of " +
          std::to_string(kMaxImageSize) + " pixels per side");
}

}  // namespace

const char* renderer_name(Renderer r) {
  for (const RendererName& n : kRenderers)
    if (n.renderer == r) return n.name;
  return "?";
}

std::optional<Renderer> parse_renderer(const std::string& name) {
  for (const RendererName& n : kRenderers)
    if (name == n.name) return n.renderer;
  return std::nullopt;
}

std::vector<std::string> ignored_scene_features(const Scene& scene, Renderer r) {
  const scene::Scene& s = scene.impl().scene;
  std::vector<std::string> out;
  size_t attenuated = 0, punctual = s.lights.size();
  for (const scene::Light& l : s.lights)
    std::visit(
        [&](const auto& light) {
          if constexpr (requires { light.attenuation; }) {
            const scene::Attenuation& a = light.attenuation;
            attenuated += a.constant != 1 || a.linear != 0 || a.quadratic != 0;
          }
        },
        l);
  const auto count = [](size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  if ((r == Renderer::Path || r == Renderer::Photon) && attenuated > 0)
    out.push_back("the attenuation of " + count(attenuated, "light") + " is ignored: --renderer " +
                  renderer_name(r) + " falls off as 1/d^2, as light does");
  if (r == Renderer::Radiosity && punctual > 0)
    out.push_back(count(punctual, "point, spot or directional light") +
                  (punctual == 1 ? " casts" : " cast") +
                  " no light in radiosity, where only emitting surfaces shine");
  return out;
}

std::vector<std::string> unused_options(const RenderOptions& o) {
  const RenderOptions d;
  const Renderer r = o.renderer;
  const bool raster = r == Renderer::Raster, whitted = r == Renderer::Whitted;
  const bool gi = r == Renderer::Path || r == Renderer::Photon;
  const bool rays = whitted || gi;
  std::vector<std::string> out;
  const auto add = [&](bool unused, bool changed, const char* name) {
    if (unused && changed) out.push_back(name);
  };
  add(!rays, o.spp != d.spp, "spp");
  add(!rays, o.seed != d.seed, "seed");
  add(!rays, o.max_depth != d.max_depth, "max_depth");
  add(!raster, o.antialias != d.antialias, "antialias");
  add(!gi, o.time_budget_s != d.time_budget_s, "time_budget_s");
  add(!gi, bool(o.preview), "preview");
  const RasterOptions& ra = o.raster;
  add(!raster, ra.cull != d.raster.cull, "raster.cull");
  add(!raster, ra.front_face != d.raster.front_face, "raster.front_face");
  add(!raster, ra.rasterizer != d.raster.rasterizer, "raster.rasterizer");
  add(!raster, ra.depth_func != d.raster.depth_func, "raster.depth_func");
  add(!raster, ra.hidden_surface != d.raster.hidden_surface, "raster.hidden_surface");
  add(!raster, ra.shading.has_value(), "raster.shading");
  add(!raster, ra.edges != d.raster.edges, "raster.edges");
  add(!raster, ra.line_clip != d.raster.line_clip, "raster.line_clip");
  add(!raster, ra.keep_window_depth, "raster.keep_window_depth");
  const NprOptions& n = ra.npr;
  add(!raster,
      n.toon_bands != d.raster.npr.toon_bands || n.lines || n.image_edges || n.hatching ||
          n.line_width != d.raster.npr.line_width ||
          n.crease_angle_deg != d.raster.npr.crease_angle_deg ||
          n.hatch_scale != d.raster.npr.hatch_scale || n.line_color != d.raster.npr.line_color,
      "raster.npr");
  const TraceOptions& t = o.trace;
  add(!rays, t.filter != d.trace.filter, "trace.filter");
  add(!whitted, t.min_weight != d.trace.min_weight, "trace.min_weight");
  add(!rays, t.accel != d.trace.accel, "trace.accel");
  add(!whitted, t.tessellate != d.trace.tessellate, "trace.tessellate");
  add(!whitted, t.shadows != d.trace.shadows, "trace.shadows");
  add(!gi, t.light_pick != d.trace.light_pick, "trace.light_pick");
  const PhotonOptions& p = o.photon;
  add(r != Renderer::Photon, p.global_photons != d.photon.global_photons, "photon.global_photons");
  add(r != Renderer::Photon, p.caustic_photons != d.photon.caustic_photons,
      "photon.caustic_photons");
  add(r != Renderer::Photon, p.k_nearest != d.photon.k_nearest, "photon.k_nearest");
  add(r != Renderer::Photon, p.max_radius != d.photon.max_radius, "photon.max_radius");
  add(r != Renderer::Photon, p.gather_rays != d.photon.gather_rays, "photon.gather_rays");
  const RadiosityOptions& q = o.radiosity;
  const bool rad = r == Renderer::Radiosity;
  add(!rad, q.max_patch_area != d.radiosity.max_patch_area, "radiosity.max_patch_area");
  add(!rad, q.hemicube_res != d.radiosity.hemicube_res, "radiosity.hemicube_res");
  add(!rad, q.threshold != d.radiosity.threshold, "radiosity.threshold");
  add(!rad, q.max_shots != d.radiosity.max_shots, "radiosity.max_shots");
  add(!rad, !q.load_solution.empty(), "radiosity.load_solution");
  add(!rad, !q.save_solution.empty(), "radiosity.save_solution");
  return out;
}

namespace api {

void check(const Status& result, const Job& job, const char* stage) {
  if (result) return;
  if (cancelled(job.progress)) throw Cancelled(stage);
  raise(result.error());
}

}  // namespace api

namespace api {

Job resolve(const Scene& scene, const RenderOptions& options, Progress* progress) {
  const scene::Scene& s = scene.impl().scene;
  scene::Camera camera = options.camera ? to_internal(*options.camera) : s.camera;
  int width = 0, height = 0;
  resolve_size(options, s, camera, width, height);
  if (options.threads < 0) raise("threads must be 0 (all cores) or more");
  if (options.spp < 0) raise("spp must be 0 (the renderer's default) or more");
  if (!(options.time_budget_s >= 0) || !std::isfinite(options.time_budget_s))
    raise("time_budget_s must be 0 or more");
  uint32_t aovs = 0;
  for (Aov a : options.aovs) {
    if (static_cast<int>(a) >= kAovCount) raise("unknown AOV");
    aovs |= aov_bit(a);
  }
  return Job{s, options, std::move(camera), width, height, aovs, progress};
}

}  // namespace api

Frame render(const Scene& scene, const RenderOptions& options) {
  Stopwatch total;
  Progress progress(options.progress);
  const api::Job job = api::resolve(scene, options, options.progress ? &progress : nullptr);
  const int width = job.width, height = job.height;
  Frame frame;
  frame.width = width, frame.height = height;
  frame.renderer = options.renderer;
  frame.tone = options.tone;
  switch (options.renderer) {
    case Renderer::Raster:
      api::render_raster(job, frame);
      break;
    case Renderer::Whitted:
      api::render_whitted(job, frame);
      break;
    case Renderer::Path:
    case Renderer::Photon:
      api::render_path_or_photon(job, frame);
      break;
    case Renderer::Radiosity:
      api::render_radiosity(job, frame);
      break;
    default:
      raise("unknown renderer");
  }
  frame.stats.ms_total = total.milliseconds();
  return frame;
}

namespace api {

void check_rect(const PixelRect& r, const Job& job) {
  if (r.x < 0 || r.y < 0 || r.width < 1 || r.height < 1 || r.x + r.width > job.width ||
      r.y + r.height > job.height)
    raise("tile " + std::to_string(r.width) + "x" + std::to_string(r.height) + " at (" +
          std::to_string(r.x) + ", " + std::to_string(r.y) + ") lies outside the " +
          std::to_string(job.width) + "x" + std::to_string(job.height) + " picture");
}

}  // namespace api

std::array<int, 2> render_size(const Scene& scene, const RenderOptions& options) {
  const api::Job job = api::resolve(scene, options, nullptr);
  return {job.width, job.height};
}

FrameStats render_tiles(const Scene& scene, const RenderOptions& options,
                        const std::function<std::optional<PixelRect>()>& next,
                        const std::function<void(const PixelRect&, Frame&)>& done) {
  if (!options.aovs.empty()) raise("tiles: colour only (render AOVs with render())");
  if (options.time_budget_s > 0) raise("tiles: a time budget needs render()");
  Stopwatch total;
  Progress progress(options.progress);
  const api::Job job = api::resolve(scene, options, options.progress ? &progress : nullptr);
  FrameStats stats;
  if (options.renderer == Renderer::Whitted || options.renderer == Renderer::Path ||
      options.renderer == Renderer::Photon) {
    api::render_tiles_traced(job, next, done, stats);
  } else {
    // The rasterizer and radiosity draw the whole picture at once; the tiles are parts of it.
    const Frame whole = render(scene, options);
    Frame tile;
    tile.renderer = whole.renderer, tile.tone = whole.tone;
    while (const std::optional<PixelRect> r = next()) {
      api::check_rect(*r, job);
      tile.width = r->width, tile.height = r->height;
      tile.color.resize(size_t(r->width) * size_t(r->height) * 3);
      for (int row = 0; row < r->height; ++row) {
        const float* src =
            &whole.color[(size_t(r->y + row) * size_t(job.width) + size_t(r->x)) * 3];
        std::copy(src, src + size_t(r->width) * 3, &tile.color[size_t(row) * size_t(r->width) * 3]);
      }
      done(*r, tile);
    }
    stats.spp = whole.stats.spp;
  }
  stats.ms_total = total.milliseconds();
  return stats;
}

}  // namespace candela
