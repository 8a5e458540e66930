// One render call resolved (render.cpp): the internal scene, the camera, the size, the AOVs as a
// bit set, the progress sink; and the renderers' entry points, one file each, which fill a
// Frame. Shared helpers: rows of the rasterizer's tiled, bottom-up planes into the Frame's
// interleaved, top-down arrays.
#pragma once
#include <candela/frame.h>
#include <candela/render.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/progress.h"
#include "light/render_gi.h"
#include "parallel/parallel_for.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "scene/scene.h"
#include "trace/camera_rays.h"
#include "trace/render.h"
#include "trace/trace_scene.h"

namespace candela::api {

constexpr uint32_t aov_bit(Aov a) {
  return 1u << static_cast<unsigned>(a);
}

struct Job {
  const scene::Scene& scene;
  const RenderOptions& options;
  scene::Camera camera;
  int width = 0, height = 0;
  uint32_t aovs = 0;  // aov_bit set
  Progress* progress = nullptr;
  bool wants(Aov a) const { return (aovs & aov_bit(a)) != 0; }
};

// The job of render(scene, options): size, camera, AOVs checked and resolved.
Job resolve(const Scene& scene, const RenderOptions& options, Progress* progress);

void render_raster(const Job& job, Frame& frame);
void render_whitted(const Job& job, Frame& frame);
void render_path_or_photon(const Job& job, Frame& frame);
void render_radiosity(const Job& job, Frame& frame);

// render_tiles (candela/render.h): the ray tracers trace only each rectangle's pixels, from a
// scene prepared once; check_rect throws for a rectangle outside the job's picture.
using TileSource = std::function<std::optional<PixelRect>()>;
using TileSink = std::function<void(const PixelRect&, Frame&)>;
void render_tiles_traced(const Job& job, const TileSource& next, const TileSink& done,
                         FrameStats& stats);
void check_rect(const PixelRect& rect, const Job& job);
trace::TraceSettings whitted_settings(const Job& job);
light::GiSettings gi_settings(const Job& job);

// The internal result of a library call that may have been cancelled: Cancelled when the
// progress sink was, the error as an Exception otherwise.
void check(const Status& result, const Job& job, const char* stage);
template <class T>
T take_checked(Result<T> result, const Job& job, const char* stage) {
  if (!result) check(Status(result.error()), job, stage);
  return std::move(result).value();
}

// The rasterizer's settings for the job (raster options, threads, progress, camera).
raster::RasterSettings raster_settings(const Job& job);
// The rasterizer's AovBit set for the job's AOVs (overdraw is a framebuffer option instead).
uint32_t raster_aov_bits(const Job& job);
// Allocates frame's AOV arrays for job.aovs (ids 0, floats 0, depth and distance +inf).
void allocate_aovs(const Job& job, Frame& frame);
// Moves the rasterizer's AOV planes (and overdraw counts) into the frame, releasing each plane
// as it goes; background depth and distance become +inf.
void take_raster_aovs(raster::Framebuffer& fb, const Job& job, Frame& frame);
// The colour planes into frame.color; the colour, depth and sample planes are released.
void take_raster_color(raster::Framebuffer& fb, Frame& frame);

// The ray tracers' AOVs: one ray through each pixel centre into the prepared scene.
void trace_aovs(const trace::TraceScene& scene, const trace::CameraRays& camera, const Job& job,
                parallel::Executor& executor, Frame& frame);

}  // namespace candela::api
