// Radiosity's options of `candela render` (render_command.h).
#include "cli_options.h"
#include "render_command.h"

namespace candela::app {

void add_radiosity_options(CLI::App& r, RadiosityOptions& o) {
  add_float(r, "--patch-area", o.max_patch_area, 0, 1e30,
            "radiosity: maximum patch area in world units^2 (default 0.0005: 4360 patches on the "
            "Cornell box)",
            true);
  add_int(r, "--hemicube", o.hemicube_res, 2, 4096,
          "radiosity: hemicube face resolution in pixels, even (default 128)");
  add_float(r, "--unshot", o.threshold, 0, 1,
            "radiosity: stop when the unshot power is at most this fraction of the emitted power "
            "(default 0.01; --stats prints the fraction reached)");
  r.add_option("--max-shots", o.max_shots,
               "radiosity: at most this many shots (0: 50 x the patch count)");
  r.add_option("--save-radiosity", o.save_solution,
               "radiosity: write the solution (patch geometry + radiance per vertex)");
  r.add_option("--load-radiosity", o.load_solution,
               "radiosity: draw a saved solution instead of solving");
}

}  // namespace candela::app
