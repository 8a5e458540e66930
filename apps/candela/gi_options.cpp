// Path tracing's and photon mapping's options of `candela render`
// (render_command.h).
#include "cli_options.h"
#include "render_command.h"

namespace candela::app {

void add_gi_options(CLI::App& r, RenderCommand& c) {
  RenderOptions& o = c.options;
  r.add_option("--time", c.time_budget,
               "path/photon: render progressively for this long (30s, 2m, 500ms)");
  add_float(r, "--write-every", c.write_every_s, 0, 1e9,
            "path/photon with --time: seconds between image writes (default 10)", true);
  add_enum(r, "--light-pick", o.trace.light_pick,
           {{"power", LightPick::Power}, {"uniform", LightPick::Uniform}},
           "path/photon: pick lights by power or uniformly", "power");
  PhotonOptions& p = o.photon;
  add_int(r, "--photons", p.global_photons, 0, 100000000,
          "photon: photons emitted for the global map (default 200000)");
  add_int(r, "--caustic-photons", p.caustic_photons, 0, 100000000,
          "photon: photons emitted for the caustic map (default 200000)");
  add_int(r, "--k-nearest", p.k_nearest, 1, 10000,
          "photon: photons per radiance estimate (default 100)");
  add_int(r, "--gather", p.gather_rays, 0, 4096,
          "photon: final-gather rays per sample, 0: show the global map (default 1)");
  add_float(r, "--photon-radius", p.max_radius, 0, 1e30,
            "photon: maximum search radius, 0: 5% of the scene radius");
}

}  // namespace candela::app
