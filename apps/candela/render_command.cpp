// The render subcommand: options -> candela::Scene::load -> candela::render
// (per view) -> files.
#include "render_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli_options.h"
#include "debug_pixel.h"
#include "limit_options.h"
#include "render_output.h"

namespace candela::app {
namespace {

int fail(const Exception& e) {
  std::fprintf(stderr, "candela: %s\n", e.what());
  return 1;
}

int usage(const std::string& message) {
  std::fprintf(stderr, "candela: %s\n", message.c_str());
  return 2;
}

// Progress on stderr for renders that take more than a second: "\rstage: 42%",
// a line per stage.
class ProgressPrinter {
 public:
  bool operator()(double fraction, const std::string& stage) {
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    if (s < 1 && !printing_) return true;
    if (printing_ && stage != stage_) std::fprintf(stderr, "\n");
    printing_ = true;
    stage_ = stage;
    std::fprintf(stderr, "\r%s: %3d%%", stage.c_str(), int(fraction * 100));
    return true;
  }
  void finish() {
    if (printing_) std::fprintf(stderr, "\n");
    printing_ = false;
    start_ = Clock::now();
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
  bool printing_ = false;
  std::string stage_;
};

void print_load(const SceneInfo& info) {
  std::fprintf(stderr, "load:      %zu meshes, %zu triangles, %zu faces dropped, %zu warnings\n",
               info.meshes, info.triangles, info.faces_dropped, info.warnings.size());
}

// The command-line flag of an option named by candela::unused_options ("raster.cull" ->
// "--cull").
std::string flag_of(const std::string& api) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"spp", "--spp"},
      {"seed", "--seed"},
      {"max_depth", "--max-depth"},
      {"antialias", "--aa"},
      {"time_budget_s", "--time"},
      {"preview", "--write-every"},
      {"raster.cull", "--cull"},
      {"raster.front_face", "--front-face"},
      {"raster.rasterizer", "--rasterizer"},
      {"raster.depth_func", "--depth-func"},
      {"raster.hidden_surface", "--hidden-surface"},
      {"raster.shading", "--shading"},
      {"raster.edges", "--wireframe/--edges"},
      {"raster.line_clip", "--line-clip"},
      {"trace.filter", "--filter"},
      {"trace.min_weight", "--min-weight"},
      {"trace.accel", "--accel"},
      {"trace.tessellate", "--tessellate"},
      {"trace.shadows", "--shadows"},
      {"trace.light_pick", "--light-pick"},
      {"photon.global_photons", "--photons"},
      {"photon.caustic_photons", "--caustic-photons"},
      {"photon.k_nearest", "--k-nearest"},
      {"photon.max_radius", "--photon-radius"},
      {"photon.gather_rays", "--gather"},
      {"radiosity.max_patch_area", "--patch-area"},
      {"radiosity.hemicube_res", "--hemicube"},
      {"radiosity.threshold", "--unshot"},
      {"radiosity.max_shots", "--max-shots"},
      {"radiosity.load_solution", "--load-radiosity"},
      {"radiosity.save_solution", "--save-radiosity"}};
  for (const auto& [name, flag] : kFlags)
    if (api == name) return flag;
  return api;
}

}  // namespace

Scene load_scene(const RenderCommand& c) {
  if (c.scene_path.empty()) return Scene::demo();
  LoadOptions lo;
  lo.camera = c.camera;
  lo.allow_outside_paths = c.allow_outside_paths;
  lo.strict = c.strict;
  lo.limits = c.limits;
  // Long loads say where they are (on a terminal, once they have taken half a second).
  bool shown = false;
  const auto start = std::chrono::steady_clock::now();
  if (isatty(2))
    lo.progress = [&](const std::string& file, const std::string& stage, uint64_t done,
                      uint64_t total) {
      if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500)) return true;
      std::fprintf(stderr, "\rload: %s: %s (%llu of %llu)\033[K", file.c_str(), stage.c_str(),
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
      shown = true;
      return true;
    };
  try {
    Scene s = Scene::load(c.scene_path, lo);
    if (shown) std::fprintf(stderr, "\r\033[K");
    return s;
  } catch (...) {
    if (shown) std::fprintf(stderr, "\r\033[K");
    throw;
  }
}

std::vector<std::optional<Camera>> load_cameras(const RenderCommand& c, const SceneInfo& info) {
  std::vector<std::optional<Camera>> cameras{std::nullopt};
  if (c.views_path.empty()) return cameras;
  const RenderOptions& o = c.options;
  const int w = o.width > 0 ? o.width : info.width, h = o.height > 0 ? o.height : info.height;
  cameras.clear();
  std::vector<std::string> warnings;
  const std::vector<Camera> views =
      load_views(c.views_path, float(w) / float(h), c.limits, &warnings);
  for (const std::string& warning : warnings)
    std::fprintf(stderr, "candela: warning: %s\n", warning.c_str());
  for (const Camera& cam : views) cameras.push_back(cam);
  return cameras;
}

CLI::App* add_render_command(CLI::App& app, RenderCommand& c) {
  RenderOptions& o = c.options;
  auto* r = app.add_subcommand(
      "render", "render a scene file (JSON, glTF, OBJ; none: the built-in demo) to an image");
  r->add_option("scene", c.scene_path, "scene file; omitted: the built-in demo");
  r->add_option("-o,--output", c.output,
                std::string("output picture: ") + color_extensions() + " (.exr, .npy: linear)")
      ->capture_default_str();
  add_enum(*r, "--renderer", o.renderer,
           {{"raster", Renderer::Raster},
            {"whitted", Renderer::Whitted},
            {"path", Renderer::Path},
            {"photon", Renderer::Photon},
            {"radiosity", Renderer::Radiosity}},
           "the rasterizer, Whitted ray tracing, path tracing, photon mapping or radiosity "
           "(progressive refinement, hemicube form factors)",
           "raster");
  add_int(*r, "--width", o.width, 1, 16384, "image width (overrides the scene)");
  add_int(*r, "--height", o.height, 1, 16384, "image height (overrides the scene)");
  add_int(*r, "--threads", o.threads, 0, 4096,
          "worker threads, 0: all cores (the picture is the same for any count)");
  r->add_option("--depth", c.depth_path,
                "also write the view depth (the depth AOV): .png grey, nearest white (range "
                "printed), or .npy/.exr floats");
  r->add_option("--aov", c.aovs,
                "extra outputs, every renderer: depth, distance, normal, normal_view, object_id "
                "(or id), triangle_id, material_id, mask, albedo, uv, overdraw, all")
      ->delimiter(',');
  r->add_option("--aov-out", c.aov_output,
                "AOV file: NAME.exr (one layer each) or a prefix for .npy/.png files");
  r->add_option("--views", c.views_path,
                "render every camera of a views file from one loaded scene (docs/scene-format.md, "
                "\"Views\"): OUT_000.png, OUT_001.png, ...");
  r->add_option("--camera", c.camera, "glTF: the camera to use, by name or index");
  r->add_flag("--allow-outside-paths", c.allow_outside_paths,
              "allow files a scene or model refers to (meshes, maps, MTL, textures, glTF "
              "buffers and images) outside its folder");
  add_scene_limit_options(*r, c.limits, c.strict);
  r->add_flag("--stats", c.stats, "print what every stage did and how long it took");
  r->add_option("--debug-pixel", c.debug_pixel,
                "replay pixel x,y (column, row from the top) through the renderer and print what "
                "each stage or bounce did")
      ->type_name("X,Y");
  r->add_option("--hdr", c.hdr_path, "also write the linear colour as EXR");
  r->add_option("--exposure", o.tone.exposure, "display: exposure in EV (times 2^EV)");
  add_enum(*r, "--tonemap", o.tone.curve,
           {{"clamp", ToneCurve::Clamp},
            {"none", ToneCurve::Clamp, false},
            {"reinhard", ToneCurve::Reinhard},
            {"filmic", ToneCurve::Filmic}},
           "display: tone curve", "clamp");
  add_enum(*r, "--dither", o.tone.dither,
           {{"none", Dither::None},
            {"round", Dither::None, false},
            {"ordered", Dither::Ordered},
            {"bayer", Dither::Ordered, false},
            {"floyd-steinberg", Dither::FloydSteinberg},
            {"fs", Dither::FloydSteinberg, false}},
           "display: 8-bit quantisation (ordered: Bayer)", "none");
  r->add_option("--distribute", c.distribute,
                "under mpirun (docs/distributed.md): views (each rank renders whole views, the "
                "default with --views), tiles (one frame's tiles across the ranks, gathered "
                "to rank 0; the default without --views) or data (raster: each rank draws its "
                "share of the meshes, z-composited by binary swap); one process renders as usual");
  add_int(*r, "--tile-size", c.tile_size, 8, 4096, "--distribute tiles: tile side in pixels");
  add_raster_options(*r, o);
  add_npr_options(*r, o);
  add_trace_options(*r, o);
  add_gi_options(*r, c);
  add_radiosity_options(*r, o.radiosity);
  return r;
}

int run_render(RenderCommand c) {
  RenderOptions& o = c.options;
  if (o.antialias >= Antialias::Msaa2 && o.antialias <= Antialias::Msaa8 &&
      o.raster.rasterizer == Rasterizer::Scanline)
    return usage("--aa msaa* needs the tiled rasterizer");
  if (!output_extension_ok(c.output))
    return usage("-o " + c.output + ": candela writes " + color_extensions() +
                 " pictures; name the output with one of those");
  if (!c.hdr_path.empty() && !has_extension(c.hdr_path, ".exr"))
    return usage("--hdr " + c.hdr_path + ": expected a .exr file");
  if (!c.time_budget.empty()) {
    o.time_budget_s = parse_seconds(c.time_budget);
    if (!(o.time_budget_s > 0))
      return usage("--time: expected a duration such as 30s, 2m or 500ms, got \"" + c.time_budget +
                   "\"");
  }
  std::vector<Aov> aovs;
  for (const std::string& name : c.aovs) {
    if (name == "all") {
      for (int a = 0; a < kAovCount; ++a) aovs.push_back(static_cast<Aov>(a));
      continue;
    }
    const auto a = parse_aov(name);
    if (!a) {
      std::fprintf(stderr,
                   "candela: unknown AOV '%s' (depth, distance, normal, normal_view, object_id, "
                   "triangle_id, material_id, mask, albedo, uv, overdraw, all)\n",
                   name.c_str());
      return 1;
    }
    aovs.push_back(*a);
  }
  if (!aovs.empty() && c.aov_output.empty()) c.aov_output = strip_extension(c.output) + "_aov.exr";
  o.aovs = aovs;
  if (!c.depth_path.empty()) o.aovs.push_back(Aov::Depth);

  if (const int status = run_render_distributed(c, aovs); status >= 0) return status;
  if (!c.distribute.empty() && c.distribute != "views" && c.distribute != "tiles" &&
      c.distribute != "data")
    return usage("--distribute: expected views, tiles or data, got \"" + c.distribute + "\"");

  for (const std::string& name : unused_options(o))
    std::fprintf(stderr, "candela: warning: %s does not apply to --renderer %s (ignored)\n",
                 flag_of(name).c_str(), renderer_name(o.renderer));
  if (!c.time_budget.empty() && o.renderer != Renderer::Path && o.renderer != Renderer::Photon)
    std::fprintf(stderr, "candela: warning: --time does not apply to --renderer %s (ignored)\n",
                 renderer_name(o.renderer));

  try {
    const Scene scene = load_scene(c);
    const SceneInfo info = scene.info();
    for (const std::string& w : info.warnings)
      std::fprintf(stderr, "candela: warning: %s\n", w.c_str());
    for (const std::string& w : ignored_scene_features(scene, o.renderer))
      std::fprintf(stderr, "candela: warning: %s\n", w.c_str());
    const std::vector<std::optional<Camera>> cameras = load_cameras(c, info);
    if (!c.debug_pixel.empty()) return run_debug_pixel(scene, o, c.debug_pixel);

    ProgressPrinter printer;
    o.progress = [&printer](double f, const std::string& stage) { return printer(f, stage); };
    if (o.time_budget_s > 0) {
      // Progressive: every pass prints the samples so far, every --write-every
      // writes the picture.
      auto since_write = std::chrono::steady_clock::now();
      const auto start = since_write;
      const std::string out = c.output;
      const double every = c.write_every_s;
      o.preview_interval_s = std::min(0.5, every);
      // The clocks by value: this block's locals are gone when the render calls back.
      o.preview = [since_write, start, out, every](const Frame& preview) mutable {
        const auto now = std::chrono::steady_clock::now();
        std::fprintf(stderr, "\r%s: %u spp, %.1f s", renderer_name(preview.renderer),
                     preview.stats.spp, std::chrono::duration<double>(now - start).count());
        if (std::chrono::duration<double>(now - since_write).count() >= every) {
          write_color(preview, out);
          since_write = now;
        }
      };
      o.progress = nullptr;
    }

    // One view failing does not cost the others: each finished view's files are written (each
    // atomically), the failure is reported naming the view, and the exit status says so.
    std::vector<double> view_ms;
    std::vector<size_t> failed;
    for (size_t v = 0; v < cameras.size(); ++v) {
      o.camera = cameras[v];
      try {
        Frame frame;
        try {
          frame = render(scene, o);
        } catch (const Cancelled&) {
          throw;
        } catch (const Exception& e) {  // name the scene, as its loading errors do
          if (!e.file().empty()) throw;
          throw Exception(c.scene_path.empty() ? "built-in demo" : c.scene_path, 0, e.message());
        }
        printer.finish();
        if (o.time_budget_s > 0) std::fprintf(stderr, "\n");
        view_ms.push_back(frame.stats.ms_total);
        write_outputs(frame, c, aovs, v, cameras.size());
        if (c.stats) {
          print_load(info);
          print_load_stats(info.load);
          std::fputs(frame.stats.report.c_str(), stderr);
        }
      } catch (const Cancelled&) {
        throw;
      } catch (const Exception& e) {
        printer.finish();
        if (cameras.size() == 1) throw;
        std::fprintf(stderr, "candela: view %zu of %s failed: %s\n", v, c.views_path.c_str(),
                     e.what());
        failed.push_back(v);
      }
    }
    if (cameras.size() > 1) {
      double total = 0;
      for (double ms : view_ms) total += ms;
      std::fprintf(stderr, "views: %zu rendered, %.2f ms per view on average\n", view_ms.size(),
                   view_ms.empty() ? 0.0 : total / double(view_ms.size()));
    }
    if (!failed.empty()) {
      std::string list;
      for (size_t v : failed) list += (list.empty() ? "" : ", ") + std::to_string(v);
      std::fprintf(stderr, "candela: %zu of %zu views failed (%s); the others were written\n",
                   failed.size(), cameras.size(), list.c_str());
      return 1;
    }
  } catch (const Exception& e) {
    return fail(e);
  }
  return 0;
}

}  // namespace candela::app
