// `candela render --renderer whitted|path|photon|radiosity`: the ray tracers' options and runs.
// Wiring (main.cpp): add_trace_options(*render, trace_options) after the render options; in
// run_render, once the scene is loaded and the size known,
//   if (trace_options.renderer == "whitted") return run_trace(scene, trace_options, output, ...);
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace candela::app {

struct TraceOptions {
  std::string renderer = "raster";  // "raster", "whitted", "path", "photon" or "radiosity"
  int spp = 1;
  std::string filter = "box";  // box or tent
  uint64_t seed = 0;
  int max_depth = -1;  // -1: the renderer's default (Whitted 8, path/photon kGiMaxBounces)
  float min_weight = 1.0f / 256;
  std::string accel = "bvh";  // bvh, grid or none
  bool tessellate = false;
  // Global illumination (path, photon; docs/global-illumination.md).
  std::string time_budget;        // --time: progressive rendering until it runs out ("30s")
  double write_every_s = 10;      // progressive: image writes this often
  std::string hdr_path;           // --hdr: raw linear radiance as EXR
  float exposure = 0;             // EV
  std::string tonemap = "clamp";  // clamp, reinhard, filmic
  std::string dither = "none";    // none, ordered, floyd-steinberg
  int photons = 200000, caustic_photons = 200000, k_nearest = 100, gather = 1;
  float photon_radius = 0;
  std::string light_pick = "power";  // path/photon: power or uniform
  // Radiosity (--renderer radiosity; docs/global-illumination.md).
  float patch_area = 0.0005f;         // --patch-area: maximum patch area, world units^2
  int hemicube_res = 128;             // --hemicube: pixels along a full hemicube face
  float radiosity_threshold = 0.01f;  // --unshot: stop below this fraction of the emitted power
  size_t max_shots = 0;               // --max-shots (0: 50 x patches)
  std::string save_radiosity, load_radiosity;  // --save-radiosity / --load-radiosity FILE
};

// Adds --renderer, --spp, --filter, --seed, --max-depth, --min-weight, --accel, --tessellate and
// the GI options --time, --write-every, --hdr, --exposure, --tonemap, --dither, --photons,
// --caustic-photons, --k-nearest, --gather, --photon-radius, and radiosity's --patch-area,
// --hemicube, --unshot, --max-shots, --save-radiosity, --load-radiosity.
// Wiring: run_render calls run_trace for every renderer other than "raster".
void add_trace_options(CLI::App& render_subcommand, TraceOptions& options);

// Ray traces `scene` at width x height into output_png; --stats goes to stderr. threads <= 0:
// all cores. Returns the exit status (0, or 1 with a message on stderr).
int run_trace(const scene::Scene& scene, const TraceOptions& options, const std::string& output_png,
              bool stats, int threads, int width, int height);

}  // namespace candela::app
