// `candela render [SCENE] -o OUT.png`: load a scene (JSON, glTF, OBJ; none: the built-in
// demo), rasterize it, write the picture, the depth image and the AOVs; with --views, every
// camera of a views file from the one loaded scene. Exit status 0 / 1 (bad input) / 2 (usage).
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "raster/pipeline.h"
#include "trace_command.h"

namespace candela::app {

struct RenderOptions {
  std::string scene_path;
  std::string output = "out.png";
  std::optional<int> width, height;
  std::string depth_path;
  std::string aa = "none";        // none, msaa2/4/8, ssaa2/3/4
  std::vector<std::string> aovs;  // parse_aov_list names
  std::string aov_output;         // .exr, or a prefix for .npy/.png files
  std::string views_path;
  std::string camera;  // glTF camera by name or index
  bool allow_outside_paths = false;
  bool strict = false;
  Limits limits;  // --max-memory, --max-instances, --max-triangles
  bool stats = false;
  std::optional<scene::ShadingMode> shading;
  raster::RasterSettings raster;
  TraceOptions trace;  // --renderer whitted and its options
};

CLI::App* add_render_command(CLI::App& app, RenderOptions& o);
int run_render(RenderOptions o);

}  // namespace candela::app
