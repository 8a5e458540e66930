// The ray tracer's frame: in a Scene and TraceSettings, out a linear-colour image (top row
// first) and what the frame did (TraceStats). The image is cut into kTraceTile-pixel square
// tiles rendered in parallel; each pixel's samples depend only on (pixel, sample index, seed),
// so the picture is bit-identical for any thread count. One sample per pixel goes through the
// pixel centre, like the rasterizer; more are stratified, jittered and filtered
// (sampling/pixel_samples.h).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/image.h"
#include "core/progress.h"
#include "core/result.h"
#include "scene/scene.h"
#include "trace/camera_rays.h"
#include "trace/pixel_samples.h"
#include "trace/ray_cone.h"
#include "trace/trace_scene.h"
#include "trace/whitted.h"

namespace candela::trace {

constexpr int kTraceTile = 16;
constexpr int kMaxSpp = 4096;

// A rectangle of a frame's pixels (column x, row from the top), for rendering part of a frame:
// its pixels are those the whole frame has there (each pixel's samples depend on its position
// in the frame only).
struct PixelWindow {
  int x = 0, row = 0, width = 0, height = 0;
};

struct TraceSettings {
  int threads = 0;  // 0: all cores
  int spp = 1;
  PixelFilter filter = PixelFilter::Box;
  uint64_t seed = 0;
  int max_depth = 8;
  float min_weight = 1.0f / 256;
  AccelKind accel = AccelKind::Bvh;
  bool tessellate = false;                  // intersect the triangles of spheres, planes and cubes
  ShadowMode shadows = ShadowMode::Opaque;  // whitted: glass blocks lights, or filters them
  Progress* progress = nullptr;             // told the fraction of tiles done; can cancel
  const scene::Camera* camera = nullptr;    // when set, traced from instead of scene.camera
  // When set, only these pixels (inside the frame) are traced; the image is the window's size.
  std::optional<PixelWindow> window{};
};

struct TraceImage {
  int width = 0, height = 0;
  std::vector<Color> pixels;  // linear, row-major, top row first
  Color at(int x, int row) const { return pixels[size_t(row) * width + x]; }
};

struct TraceStats {
  RayCounts rays;
  SceneBuildStats build;
  double ms_build = 0, ms_render = 0;
  int threads = 0;
  double mrays_per_s() const { return ms_render > 0 ? rays.total() / (ms_render * 1e3) : 0; }
};

// Errors: a bad camera, a size out of range, spp or max_depth out of range, an index of
// refraction of 0 or below; "cancelled" when settings.progress was.
Result<TraceStats> render_trace(const scene::Scene& scene, const TraceSettings& settings, int width,
                                int height, TraceImage& image);
// The same on a scene already prepared by build_trace_scene (with settings.accel and
// tessellate), on the caller's threads: for callers that ask more of the same scene (AOVs).
// stats.build and ms_build are left to the caller.
Result<TraceStats> render_trace(const TraceScene& scene, const TraceSettings& settings, int width,
                                int height, TraceImage& image, parallel::Executor& executor);

// The sum of window pixel (x, y)'s settings.spp samples (y up), as the frame loop takes them:
// what --debug-pixel replays with ws.events set.
Color trace_pixel(const TraceScene& scene, const CameraRays& camera, const CameraCone& cone,
                  const TraceSettings& settings, const WhittedSettings& ws, int x, int y,
                  RayCounts& counts, WhittedScratch& scratch);

// Linear colour to 8-bit sRGB, top row first (as the rasterizer's output).
Image8 to_srgb8(const TraceImage& image);

}  // namespace candela::trace
