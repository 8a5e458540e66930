// The --stats texts (see stats_report.h); the wording is what `candela render --stats` has
// always printed.
#include "render/stats_report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace candela::api {
namespace {

[[gnu::format(printf, 2, 3)]] void append(std::string& out, const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  if (n > 0) out.append(buf, std::min(size_t(n), sizeof buf - 1));
}

unsigned long long u(uint64_t v) {
  return static_cast<unsigned long long>(v);
}

}  // namespace

std::string raster_report(const raster::RasterStats& s, int threads) {
  std::string o;
  append(o, "instances: %zu drawn (%zu inside, %zu intersecting), %zu culled by the frustum\n",
         s.instances - s.instances_culled, s.instances_inside, s.instances_intersecting,
         s.instances_culled);
  append(o, "vertex:    %zu vertices                         %8.2f ms\n", s.vertices, s.ms_vertex);
  append(o, "geometry:  %zu triangles submitted               %8.2f ms\n", s.triangles_submitted,
         s.ms_geometry);
  append(o,
         "           %zu invalid (NaN/inf or bad index), %zu degenerate, %zu back/front culled\n",
         s.triangles_invalid, s.triangles_degenerate, s.triangles_culled);
  append(o, "           %zu clipped, %zu rejected by clipping, %zu produced by clipping\n",
         s.triangles_clipped, s.triangles_clip_rejected, s.triangles_from_clipping);
  append(o, "raster:    %zu triangles set up, %zu tile bins    %8.2f ms (%d threads)\n",
         s.triangles_rasterized, s.tile_bins, s.ms_raster, threads);
  append(o,
         "fragment:  %zu covered, %zu failed the depth test, %zu discarded (alpha), %zu shaded\n",
         s.fragments_covered, s.depth_failures, s.fragments_discarded, s.fragments_shaded);
  append(o, "edges:     %zu drawn, %zu pixels\n", s.edges_drawn, s.edge_pixels);
  if (s.ms_npr > 0)
    append(o,
           "npr:       %zu silhouette, %zu crease, %zu boundary edges, %zu line pixels, %zu "
           "image-edge pixels, %zu hatched %8.2f ms\n",
           s.npr_silhouettes, s.npr_creases, s.npr_boundaries, s.npr_line_pixels,
           s.npr_image_edge_pixels, s.npr_hatched_pixels, s.ms_npr);
  append(o, "total:     %.2f ms\n", s.ms_total);
  return o;
}

std::string whitted_report(const trace::TraceStats& s, Accel accel) {
  const trace::RayCounts& r = s.rays;
  const trace::SceneBuildStats& b = s.build;
  const char* accel_name = accel == Accel::Grid   ? "grid"
                           : accel == Accel::None ? "none"
                           : accel == Accel::Kd   ? "kd"
                                                  : "bvh";
  std::string o;
  append(o,
         "scene:     %zu instances (%zu analytic, %zu dropped), %zu meshes built, %zu graph edges "
         "cut\n",
         b.instances, b.instances_analytic, b.instances_dropped, b.meshes_built, b.edges_cut);
  append(o, "triangles: %zu kept, %zu invalid (NaN/inf or bad index), %zu degenerate\n",
         b.triangles, b.triangles_invalid, b.triangles_degenerate);
  append(o,
         "accel:     %s, %zu nodes, %zu leaves, SAH cost %.2f   build %8.2f ms (+%.2f ms top "
         "level)\n",
         accel_name, b.nodes, b.leaves, b.sah_cost, b.ms_meshes, b.ms_top);
  append(o,
         "rays:      %llu primary, %llu shadow, %llu reflection, %llu refraction = %llu; %llu "
         "alpha pass-throughs\n",
         u(r.primary), u(r.shadow), u(r.reflection), u(r.refraction), u(r.total()), u(r.alpha));
  append(o, "render:    %.2f ms on %d threads, %.2f Mrays/s\n", s.ms_render, s.threads,
         s.mrays_per_s());
  o += "depth:    ";
  size_t last = 0;
  for (size_t d = 0; d < r.depth.size(); ++d)
    if (r.depth[d]) last = d;
  for (size_t d = 0; d <= last; ++d) append(o, " %zu:%llu", d, u(r.depth[d]));
  o += "\n";
  if (r.nonfinite)
    append(o, "warning:   %llu non-finite radiance values replaced by black\n", u(r.nonfinite));
  return o;
}

std::string gi_report(const light::GiStats& s) {
  std::string o;
  append(o, "scene:     %zu instances (%zu analytic), %zu triangles   build %.2f ms\n",
         s.build.instances, s.build.instances_analytic, s.build.triangles, s.ms_build);
  append(o, "photons:   %zu global, %zu caustic stored   %.2f ms\n", s.photons_global,
         s.photons_caustic, s.ms_photons);
  append(o,
         "rays:      %llu camera, %llu bounce/gather, %llu shadow = %llu; %llu alpha "
         "pass-throughs\n",
         u(s.rays.camera), u(s.rays.bounce), u(s.rays.shadow), u(s.rays.total()), u(s.rays.alpha));
  append(o, "render:    %llu samples in %.2f ms on %d threads: %.3f Msamples/s, %.2f Mrays/s\n",
         u(s.samples), s.ms_render, s.threads, s.samples_per_s() / 1e6,
         s.ms_render > 0 ? double(s.rays.total()) / (s.ms_render * 1e3) : 0);
  append(o, "variance:  mean per-pixel variance of the luminance estimate %.3g (std error %.3g)\n",
         s.mean_variance, std::sqrt(s.mean_variance));
  if (s.rays.nonfinite)
    append(o, "warning:   %llu non-finite samples replaced by black\n", u(s.rays.nonfinite));
  return o;
}

std::string radiosity_report(const RadiosityReport& r) {
  const light::RadiosityStats& st = r.stats;
  std::string o;
  if (!r.loaded_from.empty()) {
    size_t vertices = 0, triangles = 0;
    for (const scene::Mesh& m : r.solution->surfaces)
      vertices += m.vertex_count(), triangles += m.triangle_count();
    append(o, "radiosity: loaded %s: %zu surfaces, %zu patches, %zu vertices\n",
           r.loaded_from.c_str(), r.solution->surfaces.size(), triangles, vertices);
  } else {
    append(o,
           "radiosity: %zu patches (max area %g), %zu surfaces, %zu vertices   subdivide %.2f ms\n",
           st.patches, double(r.max_patch_area), st.surfaces, st.vertices, st.ms_subdivide);
    append(o, "solve:     %zu shots in %.2f ms: form factors %.2f ms, shooting %.2f ms\n", st.shots,
           st.ms_solve, st.ms_form_factors, st.ms_shoot);
    append(o, "hemicube:  %d px, %zu faces rendered (top %dx%d, sides %dx%d), %.3g fragments\n",
           st.hemicube_res, st.hemicube_renders, st.hemicube_res, st.hemicube_res, st.hemicube_res,
           st.hemicube_res / 2, double(st.hemicube_fragments));
    append(o, "unshot:    %.4g of the emitted power (threshold %g)\n", st.unshot_fraction(),
           double(r.threshold));
  }
  append(o, "display:   %dx%d Gouraud in %.2f ms\n", r.width, r.height, r.ms_draw);
  return o;
}

}  // namespace candela::api
