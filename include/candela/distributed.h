// Rendering across processes with MPI (docs/distributed.md), when candela is built with
// CANDELA_MPI (libcandela_distributed): every rank loads the scene; rank 0 hands out work
// dynamically (views, or tiles of one frame), so a slow view or tile does not stall a static
// split. Rank 0 hands out work from a thread of its own and renders too. The pictures equal
// one process's: views are independent renders; a tile's pixels are the ones render() gives
// (candela::render_tiles).
// A failure on any rank (a throw from rendering or writing) prints the message with the rank and
// aborts every rank (MPI_Abort, exit status 1): no rank waits forever on one that died.
#pragma once
#include <candela/frame.h>
#include <candela/render.h>
#include <candela/scene.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace candela::distributed {

// True when this process was started by an MPI launcher (mpirun sets OMPI_COMM_WORLD_SIZE,
// PMI_SIZE or PMIX_RANK), so a program can stay a plain process otherwise.
bool launched_by_mpi();

// MPI for the life of the object (MPI_Init_thread, MPI_Finalize); one per process.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank calls it with its own outcome (empty: fine): when any rank failed, the lowest
  // failing rank's message is returned on every rank, so all stop together (a collective).
  std::string first_error(const std::string& mine) const;
  // Prints "candela: rank R: message" and ends every rank with status 1.
  [[noreturn]] void abort(const std::string& message) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Renders cameras[i] for every i across the ranks, each view once, handed out dynamically by
// rank 0; write(i, frame) runs on the rank that rendered view i (a shared filesystem, or a
// write that sends the frame on). Returns the number of views this rank rendered. Collective.
size_t render_views(const Session& session, const Scene& scene, const RenderOptions& options,
                    const std::vector<Camera>& cameras,
                    const std::function<void(size_t, Frame&)>& write);

// One frame across the ranks: tiles of tile_size pixels handed out dynamically by rank 0,
// rendered with candela::render_tiles and gathered to rank 0, which returns the whole frame
// (colour; the other ranks return an empty Frame). Pixel for pixel the frame of
// render(scene, options) at a fixed spp. Collective.
Frame render_frame_tiles(const Session& session, const Scene& scene, const RenderOptions& options,
                         int tile_size = 64);

}  // namespace candela::distributed

namespace candela::distributed {

// What render_frame_data measured on this rank.
struct DataStats {
  size_t first_draw = 0, end_draw = 0;  // this rank's share of the scene's draws
  size_t triangles = 0;                 // in the share
  double ms_render = 0, ms_composite = 0;
  size_t bytes_sent = 0;  // by this rank in compositing and the gather
};

// Sort-last: the scene's draws (Scene::draw_triangles) cut into one contiguous share per rank in
// submission order, balanced by triangles; each rank keeps only its share (the scene is
// released), rasterizes it at full size with its z-buffer, and the ranks z-composite by binary
// swap (a rank past the largest power of two first folds its picture into a partner's), then
// gather to rank 0, which returns the frame (the others an empty one). A pixel takes the
// fragment of least depth; at equal depth the lower rank's, whose draws were submitted first,
// as the one-process depth test (less) keeps the first one: the picture equals
// render(scene, options) pixel for pixel. The rasterizer only, depth test less, z-buffer, no
// anti-aliasing, no AOVs (throws candela::Exception otherwise); blended materials are not
// order-independent and are not composited exactly. Collective.
Frame render_frame_data(const Session& session, Scene&& scene, const RenderOptions& options,
                        DataStats* stats = nullptr);
// Throws candela::Exception when render_frame_data cannot composite these options exactly.
void check_data_options(const RenderOptions& options);

}  // namespace candela::distributed
