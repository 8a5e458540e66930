// The candela command line: parse arguments -> load scene -> render -> write images.
//   candela render [SCENE.json] -o OUT.png [options]   (no scene: the built-in demo)
//   candela draw DRAWING.svg -o OUT.png [--width W --height H]
//   candela bench [--only mesh,fill,setup] [--threads 1,2]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "commands.h"
#include "draw_command.h"
#include "core/timer.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "scene/demo.h"

namespace candela::app {
namespace {

struct RenderOptions {
  std::string scene_path;
  std::string output = "out.png";
  std::optional<int> width, height;
  int threads = 0;
  std::string shading, cull = "back", front_face = "ccw", rasterizer = "tiled";
  std::string depth_func = "less", hidden_surface = "zbuffer";
  std::string depth_path;
  bool stats = false;
};

void print_stats(const raster::RasterStats& s, const io::LoadStats& load, int threads) {
  std::fprintf(stderr,
               "load:      %zu meshes, %zu triangles, %zu faces dropped, %zu warnings\n"
               "instances: %zu drawn (%zu inside, %zu intersecting), %zu culled by the frustum\n"
               "vertex:    %zu vertices                         %8.2f ms\n"
               "geometry:  %zu triangles submitted               %8.2f ms\n"
               "           %zu invalid (NaN/inf or bad index), %zu degenerate, %zu back/front culled\n"
               "           %zu clipped, %zu rejected by clipping, %zu produced by clipping\n"
               "raster:    %zu triangles set up, %zu tile bins    %8.2f ms (%d threads)\n"
               "fragment:  %zu covered, %zu failed the depth test, %zu shaded\n"
               "total:     %.2f ms\n",
               load.meshes_loaded, load.triangles_loaded, load.faces_dropped, load.warnings.size(),
               s.instances - s.instances_culled, s.instances_inside, s.instances_intersecting,
               s.instances_culled, s.vertices, s.ms_vertex, s.triangles_submitted, s.ms_geometry,
               s.triangles_invalid, s.triangles_degenerate, s.triangles_culled, s.triangles_clipped,
               s.triangles_clip_rejected, s.triangles_from_clipping, s.triangles_rasterized,
               s.tile_bins, s.ms_raster, threads, s.fragments_covered, s.depth_failures,
               s.fragments_shaded, s.ms_total);
}

int run_render(const RenderOptions& o, const raster::RasterSettings& settings) {
  io::LoadStats load;
  scene::Scene scene;
  if (o.scene_path.empty()) {
    scene = scene::make_demo_scene();
  } else {
    auto loaded = io::load_scene_file(o.scene_path, &load);
    if (!loaded) {
      std::fprintf(stderr, "candela: %s\n", loaded.error().to_string().c_str());
      return 1;
    }
    scene = std::move(loaded).value();
  }
  for (const std::string& w : load.warnings) std::fprintf(stderr, "candela: warning: %s\n", w.c_str());
  const int width = o.width.value_or(scene.image.width), height = o.height.value_or(scene.image.height);
  auto fb = raster::make_framebuffer(width, height);
  if (!fb) {
    std::fprintf(stderr, "candela: %s\n", fb.error().to_string().c_str());
    return 1;
  }
  auto stats = raster::render(scene, settings, *fb);
  if (!stats) {
    Error e = stats.error();
    if (e.file.empty()) e.file = o.scene_path.empty() ? "built-in demo" : o.scene_path;
    std::fprintf(stderr, "candela: %s\n", e.to_string().c_str());
    return 1;
  }
  if (auto w = io::write_png(o.output, raster::to_srgb8(*fb)); !w) {
    std::fprintf(stderr, "candela: %s\n", w.error().to_string().c_str());
    return 1;
  }
  if (!o.depth_path.empty()) {
    raster::DepthRange range;
    const Image8 depth = raster::depth_to_gray8(*fb, &range);
    if (auto w = io::write_png(o.depth_path, depth); !w) {
      std::fprintf(stderr, "candela: %s\n", w.error().to_string().c_str());
      return 1;
    }
    if (range.lo <= range.hi)
      std::fprintf(stderr, "depth: window depth %.6f (white) to %.6f (darkest) in %s\n", range.lo,
                   range.hi, o.depth_path.c_str());
    else
      std::fprintf(stderr, "depth: nothing drawn, %s is black\n", o.depth_path.c_str());
  }
  if (o.stats) print_stats(*stats, load, settings.threads > 0 ? settings.threads : 0);
  return 0;
}

template <class T>
std::map<std::string, T> choices(std::initializer_list<std::pair<const std::string, T>> l) {
  return std::map<std::string, T>(l);
}

}  // namespace
}  // namespace candela::app

int main(int argc, char** argv) {
  using namespace candela;
  using namespace candela::app;
  CLI::App cli{"candela: a CPU renderer (rasterization pipeline)"};
  cli.require_subcommand(1);

  RenderOptions ro;
  raster::RasterSettings rs;
  std::optional<scene::ShadingMode> shading;
  auto* render = cli.add_subcommand("render", "render a scene file (or the built-in demo) to PNG");
  render->add_option("scene", ro.scene_path, "scene file (JSON); omitted: the built-in demo");
  render->add_option("-o,--output", ro.output, "output PNG")->capture_default_str();
  render->add_option("--width", ro.width, "image width (overrides the scene)")->check(CLI::PositiveNumber);
  render->add_option("--height", ro.height, "image height (overrides the scene)")->check(CLI::PositiveNumber);
  render->add_option("--threads", rs.threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  render->add_option("--shading", shading, "override every material: flat, gouraud, phong, unlit")
      ->transform(CLI::CheckedTransformer(choices<scene::ShadingMode>({{"flat", scene::ShadingMode::Flat},
                                                                       {"gouraud", scene::ShadingMode::Gouraud},
                                                                       {"phong", scene::ShadingMode::Phong},
                                                                       {"unlit", scene::ShadingMode::Unlit}})));
  render->add_option("--cull", rs.cull, "face culling: back, front, none")
      ->transform(CLI::CheckedTransformer(choices<raster::CullMode>(
          {{"back", raster::CullMode::Back}, {"front", raster::CullMode::Front}, {"none", raster::CullMode::None}})));
  render->add_option("--front-face", rs.front_face, "winding of front faces: ccw, cw")
      ->transform(CLI::CheckedTransformer(choices<raster::FrontFace>(
          {{"ccw", raster::FrontFace::CounterClockwise}, {"cw", raster::FrontFace::Clockwise}})));
  render->add_option("--rasterizer", rs.rasterizer, "tiled (default, parallel) or scanline (reference)")
      ->transform(CLI::CheckedTransformer(choices<raster::RasterizerKind>(
          {{"tiled", raster::RasterizerKind::Tiled}, {"scanline", raster::RasterizerKind::Scanline}})));
  render->add_option("--depth-func", rs.depth_func, "depth test: less, lequal, greater, gequal, equal, always")
      ->transform(CLI::CheckedTransformer(choices<raster::DepthFunc>({{"less", raster::DepthFunc::Less},
                                                                     {"lequal", raster::DepthFunc::LessEqual},
                                                                     {"greater", raster::DepthFunc::Greater},
                                                                     {"gequal", raster::DepthFunc::GreaterEqual},
                                                                     {"equal", raster::DepthFunc::Equal},
                                                                     {"always", raster::DepthFunc::Always}})));
  render->add_option("--hidden-surface", rs.hidden_surface, "zbuffer (default) or painter (sort, no z-buffer)")
      ->transform(CLI::CheckedTransformer(choices<raster::HiddenSurface>(
          {{"zbuffer", raster::HiddenSurface::ZBuffer}, {"painter", raster::HiddenSurface::Painter}})));
  render->add_option("--depth", ro.depth_path, "also write the depth buffer as a grey PNG");
  render->add_flag("--stats", ro.stats, "print what every stage did and how long it took");

  BenchOptions bo;
  auto* bench = cli.add_subcommand("bench", "rasterizer benchmarks: mesh (bunny), fill, setup");
  bench->add_option("--only", bo.only, "benchmarks to run: mesh, fill, setup")->delimiter(',');
  bench->add_option("--threads", bo.threads, "thread counts")->delimiter(',')->check(CLI::PositiveNumber);
  bench->add_option("--frames", bo.frames, "measured frames (median reported)")->check(CLI::PositiveNumber);
  bench->add_option("--warmup", bo.warmup, "frames before measuring")->check(CLI::NonNegativeNumber);
  bo.data_dir = CANDELA_DEFAULT_DATA;
  bench->add_option("--data", bo.data_dir, "folder of the shared test data (meshes/)")->capture_default_str();

  DrawOptions dopt;
  CLI::App* draw = add_draw_command(cli, dopt);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  rs.shading = shading;
  rs.progress = true;
  if (render->parsed()) return run_render(ro, rs);
  if (draw->parsed()) return run_draw(dopt);
  return run_bench(bo);
}
