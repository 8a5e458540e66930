// Radiosity behind render() (candela/render.h): solve (or load a saved solution), optionally
// save it, draw it from the job's camera; the AOVs come from a rasterizer pass over the scene
// itself (the solution's patches are the scene's surfaces cut smaller, so ids and geometry are
// the scene's, as the other renderers give them).
#include "io/radiosity_file.h"
#include "light/radiosity.h"
#include "raster/pipeline.h"
#include "render/errors.h"
#include "render/job.h"
#include "render/stats_report.h"

namespace candela::api {

void render_radiosity(const Job& job, Frame& frame) {
  const RadiosityOptions& o = job.options.radiosity;
  light::RadiositySolution solution;
  light::RadiosityStats stats;
  RadiosityReport rep;
  if (!o.load_solution.empty()) {
    solution.surfaces = take(io::load_radiosity(o.load_solution));
    rep.loaded_from = o.load_solution;
  } else {
    light::RadiositySettings rs;
    rs.max_patch_area = o.max_patch_area;
    rs.hemicube_res = o.hemicube_res;
    rs.threshold = o.threshold;
    rs.max_shots = o.max_shots;
    rs.threads = job.options.threads;
    rs.progress = job.progress;
    solution = take_checked(light::solve_radiosity(job.scene, rs, &stats), job, "radiosity");
  }
  if (!o.save_solution.empty())
    check(io::save_radiosity(o.save_solution, solution.surfaces), job, "radiosity");
  scene::Scene view;  // what draw_radiosity reads of the scene: camera, environment, background
  view.camera = job.camera;
  view.environment = job.scene.environment;
  view.image.background = job.scene.image.background;
  trace::TraceImage image;
  double ms_draw = 0;
  check(light::draw_radiosity(solution, view, job.width, job.height, job.options.threads, image,
                              &ms_draw),
        job, "radiosity");
  frame.color.resize(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) frame.color[3 * i + size_t(c)] = image.pixels[i][c];
  if (job.aovs) {
    raster::RasterSettings rs = raster_settings(job);
    raster::Framebuffer fb = take(raster::make_framebuffer(
        job.width, job.height, job.wants(Aov::Overdraw), raster_aov_bits(job)));
    take_checked(raster::render(job.scene, rs, fb), job, "aovs");
    take_raster_aovs(fb, job, frame);
  }
  frame.stats.spp = 1;
  rep.stats = stats;
  rep.solution = &solution;
  rep.max_patch_area = o.max_patch_area;
  rep.threshold = o.threshold;
  rep.width = job.width, rep.height = job.height;
  rep.ms_draw = ms_draw;
  frame.stats.report = radiosity_report(rep);
}

}  // namespace candela::api
