// render_views (candela/distributed.h): one WorkQueue item per view; the rank that renders a
// view writes it, so no picture crosses the network.
#include <candela/distributed.h>
#include <candela/error.h>

#include "work_queue.h"

namespace candela::distributed {

size_t render_views(const Session& session, const Scene& scene, const RenderOptions& options,
                    const std::vector<Camera>& cameras,
                    const std::function<void(size_t, Frame&)>& write) {
  WorkQueue queue(MPI_COMM_WORLD, cameras.size());
  size_t rendered = 0;
  RenderOptions o = options;
  while (const std::optional<size_t> view = queue.next()) {
    o.camera = cameras[*view];
    try {
      Frame frame = render(scene, o);
      write(*view, frame);
    } catch (const std::exception& e) {
      session.abort("view " + std::to_string(*view) + ": " + e.what());
    }
    ++rendered;
  }
  queue.finish();
  return rendered;
}

}  // namespace candela::distributed
