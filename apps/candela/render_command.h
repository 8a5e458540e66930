// `candela render [SCENE] -o OUT.png`: load a scene (JSON, glTF, OBJ; none: the
// built-in demo), render it with any renderer through the public API
// (candela::render), write the picture, the depth image and the AOVs; with
// --views, every camera of a views file from the one loaded scene. Exit status
// 0 / 1 (bad input) / 2 (usage). The options are grouped per renderer, one file
// each: raster_options.cpp, trace_options.cpp (Whitted and what every ray
// tracer shares), gi_options.cpp (path, photon), radiosity_options.cpp; an
// option given to a renderer that does not use it is a warning, not silence.
#pragma once
#include <candela/candela.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace candela::app {

struct RenderCommand {
  std::string scene_path;
  std::string output = "out.png";
  std::string depth_path;         // --depth: the view depth (the depth AOV) as a grey PNG
  std::vector<std::string> aovs;  // --aov names
  std::string aov_output;         // .exr, or a prefix for .npy/.png files
  std::string views_path;
  std::string camera;  // glTF camera by name or index
  bool allow_outside_paths = false;
  bool strict = false;
  LoadLimits limits;  // --max-memory, --max-instances, --max-triangles
  bool stats = false;
  std::string time_budget;    // --time ("30s")
  double write_every_s = 10;  // progressive: image writes this often
  std::string hdr_path;       // --hdr: linear colour as EXR
  std::string debug_pixel;    // --debug-pixel x,y
  std::string distribute;     // under mpirun: views or tiles (default: views with --views)
  int tile_size = 64;         // --distribute tiles
  RenderOptions options;
};

CLI::App* add_render_command(CLI::App& app, RenderCommand& c);
int run_render(RenderCommand c);

// The scene of the command (its file or the demo) and the cameras of its views file (one unset
// camera without one). Throw candela::Exception naming the file.
Scene load_scene(const RenderCommand& c);
std::vector<std::optional<Camera>> load_cameras(const RenderCommand& c, const SceneInfo& info);
// Under mpirun (distributed_render.cpp): the views or the tiles of the command across the ranks.
// Returns the exit status; -1 when candela was built without MPI or not started by mpirun.
int run_render_distributed(RenderCommand& c, const std::vector<Aov>& aovs);

// The per-renderer option groups (one file each).
void add_raster_options(CLI::App& render, RenderOptions& o);
void add_npr_options(CLI::App& render, RenderOptions& o);
void add_trace_options(CLI::App& render, RenderOptions& o);
void add_gi_options(CLI::App& render, RenderCommand& c);
void add_radiosity_options(CLI::App& render, RadiosityOptions& o);

}  // namespace candela::app
