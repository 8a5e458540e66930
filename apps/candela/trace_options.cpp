// The ray tracers' shared options and Whitted's own, of `candela render`
// (render_command.h).
#include "cli_options.h"
#include "render_command.h"

namespace candela::app {

void add_trace_options(CLI::App& r, RenderOptions& o) {
  TraceOptions& t = o.trace;
  add_int(r, "--spp", o.spp, 1, 1 << 20,
          "ray tracers: samples per pixel (default 1 whitted, 16 path and photon)");
  add_enum(r, "--filter", t.filter, {{"box", PixelFilter::Box}, {"tent", PixelFilter::Tent}},
           "ray tracers: pixel filter", "box");
  r.add_option("--seed", o.seed, "ray tracers: seed of the sample positions and paths");
  add_int(r, "--max-depth", o.max_depth, 0, 64,
          "ray tracers: bounces (default 8 whitted; path and photon: 64, a safety cap, as "
          "Russian roulette ends paths and photons)");
  add_enum(r, "--accel", t.accel,
           {{"bvh", Accel::Bvh}, {"grid", Accel::Grid}, {"kd", Accel::Kd}, {"none", Accel::None}},
           "ray tracers: acceleration structure (kd: SAH kd-tree; none: brute force)", "bvh");
  add_float(r, "--min-weight", t.min_weight, 0, 1,
            "whitted: path weight below which recursion stops (default 1/256)");
  r.add_flag("--tessellate", t.tessellate,
             "whitted: intersect the triangles of spheres, planes and cubes, not the exact shapes");
  add_enum(r, "--shadows", t.shadows,
           {{"opaque", Shadows::Opaque}, {"filtered", Shadows::Filtered}},
           "whitted: shadow rays blocked by every surface, or filtered through transparent ones "
           "(their transmission and absorption)",
           "opaque");
}

}  // namespace candela::app
