// The rasterizer's non-photorealistic options of `candela render` (render_command.h,
// docs/npr.md): --npr takes a comma-separated list of passes, the rest their parameters.
#include <sstream>

#include "cli_options.h"
#include "render_command.h"

namespace candela::app {

void add_npr_options(CLI::App& r, RenderOptions& o) {
  NprOptions& n = o.raster.npr;
  // Parsed before --toon-bands is applied (CLI11 runs option callbacks in command-line order),
  // so "toon" sets the default bands only when none were given yet.
  r.add_option_function<std::string>(
       "--npr",
       [&n](const std::string& list) {
         std::stringstream in(list);
         std::string item;
         bool any = false;
         while (std::getline(in, item, ',')) {
           any = true;
           if (item == "toon") {
             if (n.toon_bands == 0) n.toon_bands = 3;
           } else if (item == "lines") {
             n.lines = true;
           } else if (item == "edges") {
             n.image_edges = true;
           } else if (item == "hatch") {
             n.hatching = true;
           } else {
             throw CLI::ValidationError(
                 "--npr", "expected a comma-separated list of toon, lines, edges, hatch, got \"" +
                              item + "\"");
           }
         }
         if (!any)
           throw CLI::ValidationError("--npr",
                                      "expected a comma-separated list of toon, lines, edges, "
                                      "hatch, got nothing");
       },
       "raster: non-photorealistic passes, any of toon (cel shading for every material), lines "
       "(silhouettes, creases, boundaries), edges (image-space depth and normal edges), hatch "
       "(pencil hatching)")
      ->type_name("toon,lines,edges,hatch");
  add_int(
      r, "--toon-bands", n.toon_bands, 2, 16,
      "raster: bands of --npr toon (default 3); materials with \"model\": \"toon\" keep theirs");
  add_int(r, "--line-width", n.line_width, 1, 16,
          "raster: width of --npr lines in pixels (default 1)");
  add_float(r, "--crease-angle", n.crease_angle_deg, 0, 180,
            "raster: dihedral angle in degrees above which an edge is a crease (--npr lines, "
            "edges; default 60)",
            true);
  add_float(r, "--hatch-scale", n.hatch_scale, 0.25, 16,
            "raster: screen pixels per texel of the --npr hatch strokes (default 1)");
}

}  // namespace candela::app
