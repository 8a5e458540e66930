// render_frame_tiles (candela/distributed.h): the picture cut into tile_size squares in row
// order, one WorkQueue item each, rendered with candela::render_tiles (the scene prepared once
// per rank); a worker sends each tile's colour (floats, row by row) to rank 0, which copies it
// into the frame.
#include <candela/distributed.h>
#include <candela/error.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "work_queue.h"

namespace candela::distributed {

Frame render_frame_tiles(const Session& session, const Scene& scene, const RenderOptions& options,
                         int tile_size) {
  if (tile_size < 1) throw Exception("", 0, "tile size must be 1 or more");
  const std::array<int, 2> size = render_size(scene, options);
  const int width = size[0], height = size[1];
  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  const auto rect_of = [&](size_t t) {
    PixelRect r;
    r.x = int(t % size_t(tiles_x)) * tile_size, r.y = int(t / size_t(tiles_x)) * tile_size;
    r.width = std::min(tile_size, width - r.x), r.height = std::min(tile_size, height - r.y);
    return r;
  };
  Frame whole;
  if (session.rank() == 0) {
    whole.width = width, whole.height = height;
    whole.renderer = options.renderer, whole.tone = options.tone;
    whole.color.assign(size_t(width) * size_t(height) * 3, 0.0f);
  }
  const auto place = [&](size_t t, const float* colour) {
    const PixelRect r = rect_of(t);
    for (int row = 0; row < r.height; ++row)
      std::memcpy(&whole.color[(size_t(r.y + row) * size_t(width) + size_t(r.x)) * 3],
                  colour + size_t(row) * size_t(r.width) * 3, size_t(r.width) * 3 * sizeof(float));
  };
  WorkQueue queue(MPI_COMM_WORLD, size_t(tiles_x) * size_t(tiles_y),
                  [&](size_t t, const std::vector<char>& bytes) {
                    const PixelRect r = rect_of(t);
                    if (bytes.size() != size_t(r.width) * size_t(r.height) * 3 * sizeof(float))
                      session.abort("tile " + std::to_string(t) + " arrived with the wrong size");
                    place(t, reinterpret_cast<const float*>(bytes.data()));
                  });
  size_t current = 0;
  std::vector<char> bytes;
  FrameStats stats;
  try {
    stats = render_tiles(
        scene, options,
        [&]() -> std::optional<PixelRect> {
          const std::optional<size_t> t = queue.next();
          if (!t) return std::nullopt;
          current = *t;
          return rect_of(*t);
        },
        [&](const PixelRect&, Frame& tile) {
          if (session.rank() == 0) {
            place(current, tile.color.data());
            return;
          }
          bytes.resize(tile.color.size() * sizeof(float));
          std::memcpy(bytes.data(), tile.color.data(), bytes.size());
          queue.send_result(current, bytes);
        });
  } catch (const std::exception& e) {
    session.abort(e.what());
  }
  queue.finish();
  whole.stats.spp = stats.spp;
  whole.stats.ms_total = stats.ms_total;
  return whole;
}

}  // namespace candela::distributed
