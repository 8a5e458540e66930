// `mpirun -np N candela render ...` (candela/distributed.h, docs/distributed.md): every rank
// loads the scene and the views; when any rank fails to, every rank stops with the first
// failing rank's message before rendering. Then --distribute views (each view rendered and
// written once, by the rank that rendered it), tiles (one frame, written by rank 0) or data
// (each rank rasterizes its share of the draws; z-composited, written by rank 0). --stats
// prints each rank's share, times, bytes sent and peak memory (getrusage's maximum RSS).
#include <sys/resource.h>

#include <cstdio>

#include "render_command.h"
#include "render_output.h"

#ifdef CANDELA_HAVE_MPI
#include <candela/distributed.h>
#endif

namespace candela::app {

#ifndef CANDELA_HAVE_MPI

int run_render_distributed(RenderCommand&, const std::vector<Aov>&) {
  return -1;
}

#else

int run_render_distributed(RenderCommand& c, const std::vector<Aov>& aovs) {
  if (!distributed::launched_by_mpi()) return -1;
  const distributed::Session session;
  const bool root = session.rank() == 0;
  const auto refuse = [&](const std::string& message) {
    if (root) std::fprintf(stderr, "candela: %s\n", message.c_str());
    return 1;
  };
  const std::string mode = !c.distribute.empty()   ? c.distribute
                           : !c.views_path.empty() ? "views"
                                                   : "tiles";
  if (mode != "views" && mode != "tiles" && mode != "data")
    return refuse("--distribute: expected views, tiles or data, got \"" + mode + "\"");
  if (mode != "views" &&
      (!c.views_path.empty() || !c.options.aovs.empty() || c.options.time_budget_s > 0))
    return refuse("--distribute " + mode +
                  " renders one frame's colour: without --views, --aov, --depth "
                  "and --time");
  if (!c.debug_pixel.empty()) return refuse("--debug-pixel runs in one process, not under mpirun");

  Scene scene;
  std::vector<Camera> cameras;
  std::string error;
  try {
    if (mode == "data") distributed::check_data_options(c.options);
    scene = load_scene(c);
    for (const std::optional<Camera>& cam : load_cameras(c, scene.info()))
      if (cam) cameras.push_back(*cam);
  } catch (const Exception& e) {
    error = e.what();
  }
  if (const std::string first = session.first_error(error); !first.empty()) return refuse(first);

  RenderOptions& o = c.options;
  o.progress = nullptr;  // N ranks' progress lines would interleave
  if (mode == "views") {
    const size_t mine = distributed::render_views(
        session, scene, o, cameras,
        [&](size_t view, Frame& frame) { write_outputs(frame, c, aovs, view, cameras.size()); });
    if (c.stats)
      std::fprintf(stderr, "views: rank %d of %d rendered %zu of %zu\n", session.rank(),
                   session.size(), mine, cameras.size());
    return 0;
  }
  Frame frame;
  if (mode == "data") {
    distributed::DataStats st;
    try {
      frame = distributed::render_frame_data(session, std::move(scene), o, &st);
    } catch (const Exception& e) {
      session.abort(e.what());
    }
    if (c.stats) {
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      std::fprintf(stderr,
                   "data: rank %d of %d: draws %zu..%zu (%zu triangles), render %.1f ms, "
                   "composite %.1f ms, %zu bytes sent, peak RSS %ld MB, CPU %.2f s\n",
                   session.rank(), session.size(), st.first_draw, st.end_draw, st.triangles,
                   st.ms_render, st.ms_composite, st.bytes_sent, usage.ru_maxrss / 1024,
                   double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec));
    }
  } else {
    frame = distributed::render_frame_tiles(session, scene, o, c.tile_size);
  }
  if (!root) return 0;
  try {
    write_outputs(frame, c, aovs, 0, 1);
  } catch (const Exception& e) {
    session.abort(e.what());
  }
  if (c.stats)
    std::fprintf(stderr, "%s: %dx%d across %d ranks in %.1f ms\n", mode.c_str(), frame.width,
                 frame.height, session.size(), frame.stats.ms_total);
  return 0;
}

#endif

}  // namespace candela::app
