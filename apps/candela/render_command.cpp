// The render subcommand: options -> load -> render (per view) -> write.
#include "render_command.h"

#include <cstdio>
#include <map>

#include "aov_output.h"
#include "core/timer.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "io/views_file.h"
#include "raster/frame_memory.h"
#include "raster/supersample.h"
#include "scene/demo.h"

namespace candela::app {
namespace {

template <class T>
std::map<std::string, T> choices(std::initializer_list<std::pair<const std::string, T>> l) {
  return std::map<std::string, T>(l);
}

void print_stats(const raster::RasterStats& s, const io::LoadStats& load, int threads) {
  std::fprintf(
      stderr,
      "load:      %zu meshes, %zu triangles, %zu faces dropped, %zu warnings\n"
      "instances: %zu drawn (%zu inside, %zu intersecting), %zu culled by the frustum\n"
      "vertex:    %zu vertices                         %8.2f ms\n"
      "geometry:  %zu triangles submitted               %8.2f ms\n"
      "           %zu invalid (NaN/inf or bad index), %zu degenerate, %zu back/front culled\n"
      "           %zu clipped, %zu rejected by clipping, %zu produced by clipping\n"
      "raster:    %zu triangles set up, %zu tile bins    %8.2f ms (%d threads)\n"
      "fragment:  %zu covered, %zu failed the depth test, %zu discarded (alpha), %zu shaded\n"
      "edges:     %zu drawn, %zu pixels\n"
      "total:     %.2f ms\n",
      load.meshes_loaded, load.triangles_loaded, load.faces_dropped, load.warnings.size(),
      s.instances - s.instances_culled, s.instances_inside, s.instances_intersecting,
      s.instances_culled, s.vertices, s.ms_vertex, s.triangles_submitted, s.ms_geometry,
      s.triangles_invalid, s.triangles_degenerate, s.triangles_culled, s.triangles_clipped,
      s.triangles_clip_rejected, s.triangles_from_clipping, s.triangles_rasterized, s.tile_bins,
      s.ms_raster, threads, s.fragments_covered, s.depth_failures, s.fragments_discarded,
      s.fragments_shaded, s.edges_drawn, s.edge_pixels, s.ms_total);
}

int fail(const Error& e) {
  std::fprintf(stderr, "candela: %s\n", e.to_string().c_str());
  return 1;
}

// out.png -> out_007.png for view 7 of several.
std::string view_path(const std::string& path, size_t index, size_t count) {
  if (count <= 1 || path.empty()) return path;
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%03zu", index);
  const size_t dot = path.rfind('.'), slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
  raster::RasterSettings& rs = o.raster;
  auto* render = app.add_subcommand(
      "render", "render a scene file (JSON, glTF, OBJ; none: the built-in demo) to PNG");
  render->add_option("scene", o.scene_path, "scene file; omitted: the built-in demo");
  render->add_option("-o,--output", o.output, "output PNG")->capture_default_str();
  render->add_option("--width", o.width, "image width (overrides the scene)")
      ->check(CLI::PositiveNumber);
  render->add_option("--height", o.height, "image height (overrides the scene)")
      ->check(CLI::PositiveNumber);
  render->add_option("--threads", rs.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  render->add_option("--shading", o.shading, "override every material: flat, gouraud, phong, unlit")
      ->transform(CLI::CheckedTransformer(
          choices<scene::ShadingMode>({{"flat", scene::ShadingMode::Flat},
                                       {"gouraud", scene::ShadingMode::Gouraud},
                                       {"phong", scene::ShadingMode::Phong},
                                       {"unlit", scene::ShadingMode::Unlit}})));
  render->add_option("--cull", rs.cull, "face culling: back, front, none")
      ->transform(
          CLI::CheckedTransformer(choices<raster::CullMode>({{"back", raster::CullMode::Back},
                                                             {"front", raster::CullMode::Front},
                                                             {"none", raster::CullMode::None}})));
  render->add_option("--front-face", rs.front_face, "winding of front faces: ccw, cw")
      ->transform(CLI::CheckedTransformer(choices<raster::FrontFace>(
          {{"ccw", raster::FrontFace::CounterClockwise}, {"cw", raster::FrontFace::Clockwise}})));
  render
      ->add_option("--rasterizer", rs.rasterizer,
                   "tiled (default, parallel) or scanline (reference)")
      ->transform(CLI::CheckedTransformer(
          choices<raster::RasterizerKind>({{"tiled", raster::RasterizerKind::Tiled},
                                           {"scanline", raster::RasterizerKind::Scanline}})));
  render
      ->add_option("--depth-func", rs.depth_func,
                   "depth test: less, lequal, greater, gequal, equal, always")
      ->transform(CLI::CheckedTransformer(
          choices<raster::DepthFunc>({{"less", raster::DepthFunc::Less},
                                      {"lequal", raster::DepthFunc::LessEqual},
                                      {"greater", raster::DepthFunc::Greater},
                                      {"gequal", raster::DepthFunc::GreaterEqual},
                                      {"equal", raster::DepthFunc::Equal},
                                      {"always", raster::DepthFunc::Always}})));
  render
      ->add_option("--hidden-surface", rs.hidden_surface,
                   "zbuffer (default) or painter (sort, no z-buffer)")
      ->transform(CLI::CheckedTransformer(
          choices<raster::HiddenSurface>({{"zbuffer", raster::HiddenSurface::ZBuffer},
                                          {"painter", raster::HiddenSurface::Painter}})));
  render->add_option("--aa", o.aa, "anti-aliasing: none, msaa2, msaa4, msaa8, ssaa2, ssaa3, ssaa4")
      ->check(CLI::IsMember({"none", "msaa2", "msaa4", "msaa8", "ssaa2", "ssaa3", "ssaa4"}))
      ->capture_default_str();
  render->add_flag_callback(
      "--wireframe", [&o] { o.raster.edges = raster::EdgeMode::Wireframe; },
      "draw every triangle edge as a 3D line instead of the surfaces");
  render->add_flag_callback(
      "--edges", [&o] { o.raster.edges = raster::EdgeMode::Overlay; },
      "draw the visible triangle edges over the shaded surfaces");
  render
      ->add_option("--line-clip", o.raster.line_clip,
                   "clipper of the --wireframe/--edges lines: liang-barsky (default) or "
                   "cohen-sutherland")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, raster::LineClip>{
              {"liang-barsky", raster::LineClip::LiangBarsky},
              {"cohen-sutherland", raster::LineClip::CohenSutherland}},
          CLI::ignore_case));
  render->add_option("--depth", o.depth_path, "also write the depth buffer as a grey PNG");
  render
      ->add_option("--aov", o.aovs,
                   "extra outputs: depth, distance, normal, normal_view, id, material_id, mask, "
                   "albedo, uv, all")
      ->delimiter(',');
  render->add_option("--aov-out", o.aov_output,
                     "AOV file: NAME.exr (one layer each) or a prefix for .npy/.png files");
  render->add_option("--views", o.views_path,
                     "render every camera of a views file from one loaded scene");
  render->add_option("--camera", o.camera, "glTF: the camera to use, by name or index");
  render->add_flag("--allow-outside-paths", o.allow_outside_paths,
                   "glTF: allow buffer/image URIs outside the file's folder");
  render->add_flag("--stats", o.stats, "print what every stage did and how long it took");
  add_trace_options(*render, o.trace);
  return render;
}

int run_render(RenderOptions o) {
  o.raster.shading = o.shading;
  o.raster.progress = true;
  io::LoadStats load;
  scene::Scene scene;
  if (o.scene_path.empty()) {
    scene = scene::make_demo_scene();
  } else {
    io::LoadOptions lo;
    lo.camera = o.camera;
    lo.allow_outside_paths = o.allow_outside_paths;
    auto loaded = io::load_scene_file(o.scene_path, lo, &load);
    if (!loaded) return fail(loaded.error());
    scene = std::move(loaded).value();
  }
  for (const std::string& w : load.warnings)
    std::fprintf(stderr, "candela: warning: %s\n", w.c_str());

  uint32_t aovs = 0;
  if (!o.aovs.empty()) {
    auto bits = parse_aov_list(o.aovs);
    if (!bits) return fail(bits.error());
    aovs = *bits;
    if (o.aov_output.empty()) {
      const size_t dot = o.output.rfind('.');
      o.aov_output = (dot == std::string::npos ? o.output : o.output.substr(0, dot)) + "_aov.exr";
    }
  }
  const int msaa = o.aa.rfind("msaa", 0) == 0 ? std::stoi(o.aa.substr(4)) : 1;
  const int ssaa = o.aa.rfind("ssaa", 0) == 0 ? std::stoi(o.aa.substr(4)) : 1;
  if (msaa > 1 && o.raster.rasterizer == raster::RasterizerKind::Scanline) {
    std::fprintf(stderr, "candela: --aa %s needs the tiled rasterizer\n", o.aa.c_str());
    return 2;
  }

  std::vector<scene::Camera> cameras{scene.camera};
  if (!o.views_path.empty()) {
    auto views = io::load_views_file(o.views_path);
    if (!views) return fail(views.error());
    cameras = std::move(views).value();
  }
  const int width = o.width.value_or(scene.image.width),
            height = o.height.value_or(scene.image.height);
  if (o.trace.renderer != "raster") {
    if (cameras.size() > 1 || aovs || !o.depth_path.empty() || o.aa != "none") {
      std::fprintf(stderr,
                   "candela: --views, --aov, --depth and --aa are rasterizer options (the ray "
                   "tracers use --spp)\n");
      return 2;
    }
    return run_trace(scene, o.trace, o.output, o.stats, o.raster.threads, width, height);
  }
  auto fb = raster::make_framebuffer(width, height, false, aovs, msaa);
  if (!fb) return fail(fb.error());
  raster::FrameMemory memory;
  std::vector<double> view_ms;
  for (size_t v = 0; v < cameras.size(); ++v) {
    scene.camera = cameras[v];
    Stopwatch sw;
    auto stats = ssaa > 1 ? raster::render_supersampled(scene, o.raster, ssaa, *fb, &memory)
                          : raster::render(scene, o.raster, *fb, &memory);
    if (!stats) {
      Error e = stats.error();
      if (e.file.empty()) e.file = o.scene_path.empty() ? "built-in demo" : o.scene_path;
      return fail(e);
    }
    view_ms.push_back(sw.milliseconds());
    if (auto w = io::write_png(view_path(o.output, v, cameras.size()), raster::to_srgb8(*fb)); !w)
      return fail(w.error());
    if (!o.depth_path.empty()) {
      raster::DepthRange range;
      const Image8 depth = raster::depth_to_gray8(*fb, &range);
      const std::string path = view_path(o.depth_path, v, cameras.size());
      if (auto w = io::write_png(path, depth); !w) return fail(w.error());
      if (range.lo <= range.hi)
        std::fprintf(stderr, "depth: window depth %.6f (white) to %.6f (darkest) in %s\n", range.lo,
                     range.hi, path.c_str());
      else
        std::fprintf(stderr, "depth: nothing drawn, %s is black\n", path.c_str());
    }
    if (aovs)
      if (auto w = write_aovs(*fb, view_path(o.aov_output, v, cameras.size())); !w)
        return fail(w.error());
    if (o.stats) print_stats(*stats, load, o.raster.threads);
  }
  if (cameras.size() > 1) {
    double total = 0;
    for (double ms : view_ms) total += ms;
    std::fprintf(stderr, "views: %zu rendered, %.2f ms per view on average\n", cameras.size(),
                 total / double(cameras.size()));
  }
  return 0;
}

}  // namespace candela::app
