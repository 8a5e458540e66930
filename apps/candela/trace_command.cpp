// The ray tracer on the command line (see trace_command.h): options to TraceSettings, render,
// PNG out, --stats; and `candela bench`'s ray-tracing figures, medians after warm-up.
#include "trace_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "color/dither.h"
#include "color/tone_map.h"
#include "core/srgb.h"
#include "core/timer.h"
#include "io/exr_file.h"
#include "io/image_file.h"
#include "io/obj.h"
#include "io/radiosity_file.h"
#include "io/scene_file.h"
#include "light/photon_map.h"
#include "light/radiosity.h"
#include "light/render_gi.h"
#include "trace/render.h"

namespace candela::app {

void add_trace_options(CLI::App& r, TraceOptions& o) {
  r.add_option("--renderer", o.renderer,
               "raster (default), whitted (recursive ray tracing), path (path tracing), photon "
               "(photon mapping) "
               "or radiosity (progressive refinement, hemicube form factors)")
      ->check(CLI::IsMember({"raster", "whitted", "path", "photon", "radiosity"}))
      ->capture_default_str();
  r.add_option("--spp", o.spp, "ray tracer: samples per pixel (stratified, jittered)")
      ->check(CLI::Range(1, trace::kMaxSpp));
  r.add_option("--filter", o.filter, "ray tracer: pixel filter, box or tent")
      ->check(CLI::IsMember({"box", "tent"}));
  r.add_option("--seed", o.seed, "ray tracer: seed of the sample positions");
  r.add_option("--max-depth", o.max_depth,
               "ray tracer: recursion depth (default 8); path/photon: the safety cap on bounces "
               "of paths and photons (default 64; Russian roulette ends them)")
      ->check(CLI::Range(0, trace::kMaxTraceDepth));
  r.add_option("--min-weight", o.min_weight, "ray tracer: path weight below which recursion stops")
      ->check(CLI::Range(0.0f, 1.0f));
  r.add_option("--accel", o.accel, "ray tracer: bvh (default), grid or none (brute force)")
      ->check(CLI::IsMember({"bvh", "grid", "none"}));
  r.add_flag(
      "--tessellate", o.tessellate,
      "ray tracer: intersect the triangles of spheres, planes and cubes, not the exact shapes");
  r.add_option("--time", o.time_budget,
               "path/photon: render progressively for this long (30s, 2m, 500ms)");
  r.add_option("--write-every", o.write_every_s,
               "path/photon with --time: seconds between image writes");
  r.add_option("--hdr", o.hdr_path, "path/photon: also write the raw linear radiance as EXR");
  r.add_option("--exposure", o.exposure,
               "path/photon: exposure in EV (times 2^EV) before tone mapping");
  r.add_option("--tonemap", o.tonemap, "path/photon: clamp (default), reinhard or filmic")
      ->check(CLI::IsMember({"clamp", "none", "reinhard", "filmic"}));
  r.add_option("--dither", o.dither,
               "path/photon: 8-bit quantisation: none, ordered (Bayer) or floyd-steinberg")
      ->check(CLI::IsMember({"none", "round", "ordered", "bayer", "floyd-steinberg", "fs"}));
  r.add_option("--photons", o.photons, "photon: photons emitted for the global map")
      ->check(CLI::Range(0, 100000000));
  r.add_option("--caustic-photons", o.caustic_photons,
               "photon: photons emitted for the caustic map")
      ->check(CLI::Range(0, 100000000));
  r.add_option("--k-nearest", o.k_nearest, "photon: photons per radiance estimate")
      ->check(CLI::Range(1, 10000));
  r.add_option("--gather", o.gather,
               "photon: final-gather rays per sample (0: show the global map)")
      ->check(CLI::Range(0, 4096));
  r.add_option("--photon-radius", o.photon_radius,
               "photon: maximum search radius (0: 5% of the scene radius)");
  r.add_option("--light-pick", o.light_pick,
               "path/photon: pick lights by power (default) or uniform")
      ->check(CLI::IsMember({"power", "uniform"}));
  r.add_option("--patch-area", o.patch_area,
               "radiosity: maximum patch area in world units^2 (default 0.0005: 4360 patches on "
               "the Cornell box)")
      ->check(CLI::PositiveNumber);
  r.add_option("--hemicube", o.hemicube_res, "radiosity: hemicube face resolution in pixels (even)")
      ->check(CLI::Range(2, 4096));
  r.add_option(
       "--unshot", o.radiosity_threshold,
       "radiosity: stop when the unshot power is at most this fraction of the emitted power "
       "(default 0.01; --stats prints the fraction reached)")
      ->check(CLI::Range(0.0f, 1.0f));
  r.add_option("--max-shots", o.max_shots,
               "radiosity: at most this many shots (0: 50 x the patch count)");
  r.add_option("--save-radiosity", o.save_radiosity,
               "radiosity: write the solution (patch geometry + radiance per vertex)");
  r.add_option("--load-radiosity", o.load_radiosity,
               "radiosity: draw a saved solution instead of solving");
}

namespace {

trace::TraceSettings settings_from(const TraceOptions& o, int threads) {
  trace::TraceSettings s;
  s.threads = threads;
  s.spp = o.spp;
  s.filter = o.filter == "tent" ? trace::PixelFilter::Tent : trace::PixelFilter::Box;
  s.seed = o.seed;
  if (o.max_depth >= 0) s.max_depth = o.max_depth;
  s.min_weight = o.min_weight;
  s.accel = o.accel == "grid"   ? trace::AccelKind::Grid
            : o.accel == "none" ? trace::AccelKind::None
                                : trace::AccelKind::Bvh;
  s.tessellate = o.tessellate;
  return s;
}

void print_trace_stats(const trace::TraceStats& s, const std::string& accel) {
  const trace::RayCounts& r = s.rays;
  const trace::SceneBuildStats& b = s.build;
  std::fprintf(
      stderr,
      "scene:     %zu instances (%zu analytic, %zu dropped), %zu meshes built, %zu graph edges "
      "cut\n"
      "triangles: %zu kept, %zu invalid (NaN/inf or bad index), %zu degenerate\n"
      "accel:     %s, %zu nodes, %zu leaves, SAH cost %.2f   build %8.2f ms (+%.2f ms top level)\n"
      "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction = %llu; %llu alpha "
      "pass-throughs\n"
      "render:    %.2f ms on %d threads, %.2f Mrays/s\n"
      "depth:    ",
      b.instances, b.instances_analytic, b.instances_dropped, b.meshes_built, b.edges_cut,
      b.triangles, b.triangles_invalid, b.triangles_degenerate, accel.c_str(), b.nodes, b.leaves,
      b.sah_cost, b.ms_meshes, b.ms_top, static_cast<unsigned long long>(r.primary),
      static_cast<unsigned long long>(r.shadow), static_cast<unsigned long long>(r.reflection),
      static_cast<unsigned long long>(r.refraction), static_cast<unsigned long long>(r.total()),
      static_cast<unsigned long long>(r.alpha), s.ms_render, s.threads, s.mrays_per_s());
  size_t last = 0;
  for (size_t d = 0; d < r.depth.size(); ++d)
    if (r.depth[d]) last = d;
  for (size_t d = 0; d <= last; ++d)
    std::fprintf(stderr, " %zu:%llu", d, static_cast<unsigned long long>(r.depth[d]));
  std::fprintf(stderr, "\n");
  if (r.nonfinite)
    std::fprintf(stderr, "warning:   %llu non-finite radiance values replaced by black\n",
                 static_cast<unsigned long long>(r.nonfinite));
}

light::GiSettings gi_settings_from(const TraceOptions& o, int threads) {
  light::GiSettings g;
  g.method = o.renderer == "photon" ? light::GiMethod::Photon : light::GiMethod::Path;
  g.threads = threads;
  g.spp = o.spp;
  g.seed = o.seed;
  g.filter = o.filter == "tent" ? trace::PixelFilter::Tent : trace::PixelFilter::Box;
  if (o.max_depth >= 0) g.path.max_depth = g.photon.max_bounces = o.max_depth;
  g.accel = o.accel == "grid"   ? trace::AccelKind::Grid
            : o.accel == "none" ? trace::AccelKind::None
                                : trace::AccelKind::Bvh;
  g.photon.global_photons = o.photons;
  g.photon.caustic_photons = o.caustic_photons;
  g.photon.k_nearest = o.k_nearest;
  g.photon.gather_rays = o.gather;
  g.photon.max_radius = o.photon_radius;
  g.light_pick = o.light_pick == "uniform" ? light::LightPick::Uniform : light::LightPick::Power;
  g.progress = true;
  return g;
}

// "30s", "2m", "500ms", "1h" or plain seconds; negative when unreadable.
double parse_seconds(const std::string& t) {
  size_t pos = 0;
  double v = -1;
  try {
    v = std::stod(t, &pos);
  } catch (...) {
    return -1;
  }
  const std::string unit = t.substr(pos);
  if (unit.empty() || unit == "s") return v;
  if (unit == "ms") return v / 1e3;
  if (unit == "m" || unit == "min") return v * 60;
  if (unit == "h") return v * 3600;
  return -1;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Status write_gi_image(const light::GiAccumulator& acc, const TraceOptions& o,
                      const std::string& path) {
  trace::TraceImage img;
  acc.to_image(img);
  if (ends_with(path, ".exr") || !o.hdr_path.empty()) {
    std::vector<io::ExrChannel> ch{{"R", {}}, {"G", {}}, {"B", {}}};
    for (const Color& c : img.pixels)
      ch[0].values.push_back(c.x), ch[1].values.push_back(c.y), ch[2].values.push_back(c.z);
    const std::string exr = ends_with(path, ".exr") ? path : o.hdr_path;
    if (auto w = io::write_exr(exr, img.width, img.height, ch); !w) return w.error();
    if (ends_with(path, ".exr")) return {};
  }
  color::ToneCurve curve = color::ToneCurve::Clamp;
  color::Dither dither = color::Dither::Round;
  color::parse_tone_curve(o.tonemap, curve);
  color::parse_dither(o.dither, dither);
  std::vector<float> encoded(img.pixels.size() * 3);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const Color d = color::tone_map(img.pixels[i], curve, o.exposure);
    encoded[3 * i] = srgb_from_linear(d.x);
    encoded[3 * i + 1] = srgb_from_linear(d.y);
    encoded[3 * i + 2] = srgb_from_linear(d.z);
  }
  Image8 out;
  out.width = img.width, out.height = img.height, out.channels = 3;
  out.pixels = color::quantize8(encoded, img.width, img.height, 3, dither);
  return io::write_png(path, out);
}

void print_gi_stats(const light::GiStats& s) {
  std::fprintf(
      stderr,
      "scene:     %zu instances (%zu analytic), %zu triangles   build %.2f ms\n"
      "photons:   %zu global, %zu caustic stored   %.2f ms\n"
      "rays:      %llu camera, %llu bounce/gather, %llu shadow = %llu; %llu alpha pass-throughs\n"
      "render:    %llu samples in %.2f ms on %d threads: %.3f Msamples/s, %.2f Mrays/s\n"
      "variance:  mean per-pixel variance of the luminance estimate %.3g (std error %.3g)\n",
      s.build.instances, s.build.instances_analytic, s.build.triangles, s.ms_build,
      s.photons_global, s.photons_caustic, s.ms_photons,
      static_cast<unsigned long long>(s.rays.camera),
      static_cast<unsigned long long>(s.rays.bounce),
      static_cast<unsigned long long>(s.rays.shadow),
      static_cast<unsigned long long>(s.rays.total()),
      static_cast<unsigned long long>(s.rays.alpha), static_cast<unsigned long long>(s.samples),
      s.ms_render, s.threads, s.samples_per_s() / 1e6,
      s.ms_render > 0 ? s.rays.total() / (s.ms_render * 1e3) : 0, s.mean_variance,
      std::sqrt(s.mean_variance));
  if (s.rays.nonfinite)
    std::fprintf(stderr, "warning:   %llu non-finite samples replaced by black\n",
                 static_cast<unsigned long long>(s.rays.nonfinite));
}

int run_gi(const scene::Scene& scene, const TraceOptions& o, const std::string& output, bool stats,
           int threads, int width, int height) {
  const light::GiSettings g = gi_settings_from(o, threads);
  const auto fail = [](const Error& e) {
    std::fprintf(stderr, "candela: %s\n", e.to_string().c_str());
    return 1;
  };
  light::GiAccumulator acc;
  light::GiStats st;
  if (o.time_budget.empty()) {
    trace::TraceImage img;
    auto r = light::render_gi(scene, g, width, height, img, &acc);
    if (!r) return fail(r.error());
    st = *r;
  } else {
    const double budget = parse_seconds(o.time_budget);
    if (!(budget > 0)) {
      std::fprintf(stderr,
                   "candela: --time: expected a duration such as 30s, 2m or 500ms, got \"%s\"\n",
                   o.time_budget.c_str());
      return 2;
    }
    parallel::Executor ex(threads);
    auto prepared = light::prepare_gi(scene, g, width, height, ex);
    if (!prepared) return fail(prepared.error());
    const std::unique_ptr<light::GiFrame>& frame = *prepared;
    st.threads = ex.threads();
    st.build = frame->trace.stats;
    st.ms_build = frame->ms_build;
    st.ms_photons = frame->ms_photons;
    if (frame->photons)
      st.photons_global = frame->photons->global.size(),
      st.photons_caustic = frame->photons->caustic.size();
    light::GiSettings pass = g;
    pass.progress = false;
    const uint32_t batch = static_cast<uint32_t>(std::max(4, o.spp));
    Stopwatch sw, since_write;
    while (sw.milliseconds() < budget * 1e3) {
      st.rays.add(light::render_gi_pass(*frame, pass, batch, acc, ex));
      std::fprintf(stderr, "\rgi: %u spp, %.1f s", acc.samples, sw.milliseconds() / 1e3);
      if (since_write.milliseconds() >= o.write_every_s * 1e3) {
        if (auto w = write_gi_image(acc, o, output); !w) return fail(w.error());
        since_write = Stopwatch{};
      }
    }
    std::fprintf(stderr, "\n");
    st.ms_render = sw.milliseconds();
    st.samples = uint64_t{acc.samples} * uint64_t(width) * uint64_t(height);
    st.mean_variance = acc.mean_variance();
  }
  if (auto w = write_gi_image(acc, o, output); !w) return fail(w.error());
  if (stats) print_gi_stats(st);
  return 0;
}

int run_radiosity(const scene::Scene& scene, const TraceOptions& o, const std::string& output,
                  bool stats, int threads, int width, int height) {
  const auto fail = [](const Error& e) {
    std::fprintf(stderr, "candela: %s\n", e.to_string().c_str());
    return 1;
  };
  light::RadiositySolution sol;
  light::RadiosityStats st;
  const bool loaded = !o.load_radiosity.empty();
  if (loaded) {
    auto l = io::load_radiosity(o.load_radiosity);
    if (!l) return fail(l.error());
    sol.surfaces = std::move(l).value();
  } else {
    light::RadiositySettings rs;
    rs.max_patch_area = o.patch_area;
    rs.hemicube_res = o.hemicube_res;
    rs.threshold = o.radiosity_threshold;
    rs.max_shots = o.max_shots;
    rs.threads = threads;
    auto r = light::solve_radiosity(scene, rs, &st);
    if (!r) return fail(r.error());
    sol = std::move(r).value();
  }
  if (!o.save_radiosity.empty())
    if (auto w = io::save_radiosity(o.save_radiosity, sol.surfaces); !w) return fail(w.error());
  trace::TraceImage img;
  double ms_draw = 0;
  if (auto d = light::draw_radiosity(sol, scene, width, height, threads, img, &ms_draw); !d)
    return fail(d.error());
  light::GiAccumulator acc;
  acc.width = width, acc.height = height, acc.samples = 1;
  acc.sum = img.pixels;
  acc.sum_sq.assign(img.pixels.size(), 0);
  if (auto w = write_gi_image(acc, o, output); !w) return fail(w.error());
  if (stats) {
    size_t vertices = 0, triangles = 0;
    for (const scene::Mesh& m : sol.surfaces)
      vertices += m.vertex_count(), triangles += m.triangle_count();
    if (loaded)
      std::fprintf(stderr, "radiosity: loaded %s: %zu surfaces, %zu patches, %zu vertices\n",
                   o.load_radiosity.c_str(), sol.surfaces.size(), triangles, vertices);
    else
      std::fprintf(
          stderr,
          "radiosity: %zu patches (max area %g), %zu surfaces, %zu vertices   subdivide %.2f ms\n"
          "solve:     %zu shots in %.2f ms: form factors %.2f ms, shooting %.2f ms\n"
          "hemicube:  %d px, %zu faces rendered (top %dx%d, sides %dx%d), %.3g fragments\n"
          "unshot:    %.4g of the emitted power (threshold %g)\n",
          st.patches, o.patch_area, st.surfaces, st.vertices, st.ms_subdivide, st.shots,
          st.ms_solve, st.ms_form_factors, st.ms_shoot, st.hemicube_res, st.hemicube_renders,
          st.hemicube_res, st.hemicube_res, st.hemicube_res, st.hemicube_res / 2,
          double(st.hemicube_fragments), st.unshot_fraction(), o.radiosity_threshold);
    std::fprintf(stderr, "display:   %dx%d Gouraud in %.2f ms\n", width, height, ms_draw);
  }
  return 0;
}

}  // namespace

int run_trace(const scene::Scene& scene, const TraceOptions& o, const std::string& output_png,
              bool stats, int threads, int width, int height) {
  if (o.renderer == "radiosity")
    return run_radiosity(scene, o, output_png, stats, threads, width, height);
  if (o.renderer == "path" || o.renderer == "photon")
    return run_gi(scene, o, output_png, stats, threads, width, height);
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

}  // namespace candela::app
