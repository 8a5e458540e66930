// debug_pixel (candela/debug.h): the frame is rendered as render() does, with the renderers'
// records switched on for one pixel: the rasterizer's covering triangles (RasterSettings::debug),
// Whitted's ray tree (WhittedSettings::events), the path and photon tracers' vertices
// (PathSettings::events) through the same per-pixel functions the frame loops call
// (trace::trace_pixel, light::gi_sample), so the story is the renderer's own.
#include <candela/debug.h>

#include <cstdarg>
#include <cstdio>

#include "light/render_gi.h"
#include "render/errors.h"
#include "render/job.h"
#include "render/scene_impl.h"
#include "trace/render.h"

namespace candela::api {
namespace {

constexpr int kMaxDepthShown = trace::kMaxTraceDepth;

[[gnu::format(printf, 2, 3)]] void line(std::string& out, const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  out += buf;
  out += '\n';
}

std::string vec(Vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
  return buf;
}

std::string vec(const std::vector<float>& a, size_t i, int channels) {
  std::string s = "(";
  for (int c = 0; c < channels; ++c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.4g", c ? ", " : "", a[i * size_t(channels) + size_t(c)]);
    s += buf;
  }
  return s + ")";
}

std::string node_name(const scene::Scene& s, scene::NodeId node) {
  const std::string& n = node < s.nodes.size() ? s.nodes[node].name : std::string();
  return "object " + std::to_string(node + 1) + (n.empty() ? "" : " \"" + n + "\"");
}

// "triangle N" (1-based, as the triangle_id AOV), or the exact shape a ray tracer intersects.
std::string primitive_name(uint32_t triangle) {
  return triangle == trace::kNoHit ? "its exact shape" : "triangle " + std::to_string(triangle + 1);
}

std::string material_name(const scene::Scene& s, scene::MaterialId m) {
  return "material " + std::to_string(m + 1) +
         (m < s.materials.size() ? " \"" + s.materials[m].name + "\"" : "");
}

// The pixel as render() gives it: colour and every AOV.
void describe_frame(const Scene& scene, const RenderOptions& options, int x, int y,
                    std::string& out) {
  RenderOptions o = options;
  o.aovs.clear();
  for (int a = 0; a < kAovCount; ++a) o.aovs.push_back(static_cast<Aov>(a));
  o.progress = nullptr;
  o.preview = nullptr;
  const Frame f = render(scene, o);
  const size_t i = size_t(y) * size_t(f.width) + size_t(x);
  const std::vector<uint8_t> srgb = to_srgb8(f);
  line(out, "pixel:     colour %s linear, sRGB8 (%d, %d, %d)", vec(f.color, i, 3).c_str(),
       srgb[3 * i], srgb[3 * i + 1], srgb[3 * i + 2]);
  if (f.object_id[i] == 0) {
    line(out, "surface:   none (background); mask %.4g", f.mask[i]);
    return;
  }
  const scene::Scene& s = scene.impl().scene;
  line(out, "surface:   %s, %s, %s", node_name(s, f.object_id[i] - 1).c_str(),
       f.triangle_id[i] ? primitive_name(f.triangle_id[i] - 1).c_str() : "its exact shape",
       material_name(s, f.material_id[i] - 1).c_str());
  line(out, "aovs:      depth %.6g, distance %.6g, mask %.4g, overdraw %u", f.depth[i],
       f.distance[i], f.mask[i], f.overdraw[i]);
  line(out, "           normal %s, normal_view %s", vec(f.normal, i, 3).c_str(),
       vec(f.normal_view, i, 3).c_str());
  line(out, "           albedo %s, uv %s", vec(f.albedo, i, 3).c_str(), vec(f.uv, i, 2).c_str());
}

void describe_raster(const Job& job, int wx, int wy, std::string& out) {
  raster::RasterSettings rs = raster_settings(job);
  raster::DebugPixel debug;
  debug.x = wx, debug.y = wy;
  rs.debug = &debug;
  rs.progress = nullptr;
  raster::Framebuffer fb = take(raster::make_framebuffer(job.width, job.height));
  take(raster::render(job.scene, rs, fb));
  line(out, "raster:    %zu set-up triangles cover the pixel centre, in submission order:",
       debug.covering.size());
  const bool less = rs.depth_func == raster::DepthFunc::Less &&
                    rs.hidden_surface == raster::HiddenSurface::ZBuffer;
  float nearest = 1;  // the depth buffer's clear value
  for (size_t k = 0; k < debug.covering.size(); ++k) {
    const raster::CoveringTriangle& c = debug.covering[k];
    const char* verdict = "";
    if (c.blended)
      verdict = c.window_z < nearest ? "blended over what is drawn (depth not written)"
                                     : "hidden (blended, failed the depth test)";
    else if (!less)
      verdict = "(depth test other than less: see the surface below)";
    else if (c.window_z < nearest)
      verdict = "passed the depth test (nearest so far)", nearest = c.window_z;
    else
      verdict = "failed the depth test";
    line(out, "  %2zu. %s triangle %u (%s), %s face, window depth %.7f: %s", k + 1,
         node_name(job.scene, c.node).c_str(), c.primitive + 1,
         material_name(job.scene, c.material).c_str(), c.front_facing ? "front" : "back",
         c.window_z, verdict);
  }
}

void describe_whitted(const Job& job, int wx, int wy, std::string& out) {
  const RenderOptions& o = job.options;
  trace::TraceSettings s;
  s.spp = o.spp > 0 ? o.spp : 1;
  s.filter =
      o.trace.filter == PixelFilter::Tent ? trace::PixelFilter::Tent : trace::PixelFilter::Box;
  s.seed = o.seed;
  s.max_depth = o.max_depth >= 0 ? o.max_depth : 8;
  parallel::Executor executor(o.threads);
  const trace::TraceScene ts = take(
      trace::build_trace_scene(job.scene, trace::AccelKind::Bvh, o.trace.tessellate, executor));
  const trace::CameraRays camera = take(trace::make_camera_rays(job.camera, job.width, job.height));
  std::vector<trace::WhittedEvent> events;
  trace::WhittedSettings ws{s.max_depth, o.trace.min_weight, &events};
  ws.shadows = whitted_settings(job).shadows;
  trace::RayCounts counts;
  trace::WhittedScratch scratch;
  const Color sum = trace::trace_pixel(ts, camera, trace::make_camera_cone(camera), s, ws, wx, wy,
                                       counts, scratch);
  line(out, "whitted:   %d sample%s, %zu rays traced (%llu shadow rays); the mean %s", s.spp,
       s.spp == 1 ? "" : "s", events.size(), static_cast<unsigned long long>(counts.shadow),
       vec(sum * (1.0f / float(s.spp))).c_str());  // as the frame loop scales it
  std::vector<const trace::WhittedEvent*> parent(kMaxDepthShown + 1, nullptr);
  for (const trace::WhittedEvent& e : events) {
    const std::string indent(size_t(2 + 2 * (e.depth + e.layer)), ' ');
    const char* kind = "camera ray";
    const trace::WhittedEvent* up =
        e.depth > 0 ? parent[size_t(std::min(e.depth - 1, kMaxDepthShown))] : nullptr;
    if (e.layer > 0)
      kind = "behind a blended surface";
    else if (up)
      kind = dot(e.ray.d, up->normal) > 0 ? "reflection" : "refraction";
    if (!e.hit) {
      line(out, "%s%s, weight %.3g, from %s along %s: missed, background %s", indent.c_str(), kind,
           e.weight, vec(e.ray.o).c_str(), vec(e.ray.d).c_str(), vec(e.radiance).c_str());
    } else {
      line(out, "%s%s, weight %.3g: hit %s, %s, at t %.6g (%s face), %s", indent.c_str(), kind,
           e.weight, node_name(job.scene, ts.instances[e.instance].node).c_str(),
           primitive_name(e.triangle).c_str(), e.t, e.front ? "front" : "back",
           material_name(job.scene, e.material).c_str());
      line(out,
           "%s  base %s, alpha %.3g, %zu of %zu lights visible, reflectivity %.3g, "
           "transparency %.3g, emission %s -> radiance %s",
           indent.c_str(), vec(e.base).c_str(), e.alpha, e.lights_visible, e.lights_total,
           e.reflectivity, e.transparency, vec(e.emission).c_str(), vec(e.radiance).c_str());
    }
    if (e.depth <= kMaxDepthShown && e.layer == 0) parent[size_t(e.depth)] = &e;
  }
}

void describe_gi(const Job& job, int wx, int wy, std::string& out) {
  const RenderOptions& o = job.options;
  light::GiSettings g;
  g.method = o.renderer == Renderer::Photon ? light::GiMethod::Photon : light::GiMethod::Path;
  g.spp = o.spp > 0 ? o.spp : 16;
  g.seed = o.seed;
  g.filter =
      o.trace.filter == PixelFilter::Tent ? trace::PixelFilter::Tent : trace::PixelFilter::Box;
  g.path.max_depth = g.photon.max_bounces = o.max_depth >= 0 ? o.max_depth : light::kGiMaxBounces;
  g.photon.global_photons = o.photon.global_photons;
  g.photon.caustic_photons = o.photon.caustic_photons;
  g.photon.k_nearest = o.photon.k_nearest;
  g.photon.gather_rays = o.photon.gather_rays;
  g.photon.max_radius = o.photon.max_radius;
  g.light_pick = o.trace.light_pick == LightPick::Uniform ? light::LightPick::Uniform
                                                          : light::LightPick::Power;
  g.camera = &job.camera;
  parallel::Executor executor(o.threads);
  const auto frame = take(light::prepare_gi(job.scene, g, job.width, job.height, executor));
  const trace::CameraCone cone = trace::make_camera_cone(frame->camera);
  constexpr int kSamplesShown = 4;
  Color sum;
  for (int i = 0; i < g.spp; ++i) {
    std::vector<light::PathEvent> events;
    light::GiSettings traced = g;
    if (i < kSamplesShown) traced.path.events = &events;
    light::PathCounts counts;
    const Color c =
        light::gi_sample(*frame, traced, cone, uint32_t(wx), uint32_t(wy), uint32_t(i), counts);
    sum += c;
    if (i >= kSamplesShown) continue;
    line(out, "sample %d: radiance %s", i + 1, vec(c).c_str());
    for (const light::PathEvent& e : events) {
      if (!e.hit) {
        line(out, "  [%d] escaped along %s: environment %s", e.depth, vec(e.ray.d).c_str(),
             vec(e.emitted).c_str());
        continue;
      }
      line(out, "  [%d] hit %s, %s, at t %.6g, %s; throughput %s", e.depth,
           node_name(job.scene, frame->trace.instances[e.instance].node).c_str(),
           primitive_name(e.triangle).c_str(), e.t, material_name(job.scene, e.material).c_str(),
           vec(e.beta).c_str());
      line(out, "       emitted %s, %s %s", vec(e.emitted).c_str(),
           g.method == light::GiMethod::Photon ? "direct + photon maps" : "light sampled",
           vec(e.direct).c_str());
      if (e.sampled)
        line(out, "       next: %s %s, pdf %.4g", e.delta ? "delta lobe" : "sampled",
             vec(e.wi).c_str(), e.pdf);
      if (*e.end) line(out, "       ended: %s", e.end);
    }
  }
  line(out, "%s:    mean of %d samples %s", g.method == light::GiMethod::Photon ? "photon" : "path",
       g.spp, vec(sum / float(g.spp)).c_str());
}

}  // namespace
}  // namespace candela::api

namespace candela {

std::string debug_pixel(const Scene& scene, const RenderOptions& options, int x, int y) {
  const api::Job job = api::resolve(scene, options, nullptr);
  if (x < 0 || y < 0 || x >= job.width || y >= job.height)
    api::raise("debug pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
               std::to_string(job.width) + "x" + std::to_string(job.height) + " image");
  const int wx = x, wy = job.height - 1 - y;  // window coordinates, y up
  std::string out;
  api::line(out, "debug:     pixel %d,%d (column, row from the top) of %dx%d, renderer %s", x, y,
            job.width, job.height, renderer_name(options.renderer));
  const trace::CameraRays camera =
      api::take(trace::make_camera_rays(job.camera, job.width, job.height));
  const trace::Ray ray = trace::camera_ray(camera, float(wx) + 0.5f, float(wy) + 0.5f);
  api::line(out, "ray:       from %s along %s (the pixel centre)", api::vec(ray.o).c_str(),
            api::vec(ray.d).c_str());
  switch (options.renderer) {
    case Renderer::Raster:
      api::describe_raster(job, wx, wy, out);
      break;
    case Renderer::Whitted:
      api::describe_whitted(job, wx, wy, out);
      break;
    case Renderer::Path:
    case Renderer::Photon:
      api::describe_gi(job, wx, wy, out);
      break;
    case Renderer::Radiosity:
      api::line(out,
                "radiosity: the solution is view-independent; the pixel shows the patch "
                "radiance interpolated (Gouraud) over the surface below");
      break;
  }
  api::describe_frame(scene, options, x, y, out);
  return out;
}

}  // namespace candela
