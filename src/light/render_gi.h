// The global-illumination frame driver (path tracer and photon mapper): in a Scene and
// GiSettings, out linear HDR radiance accumulated per pixel with the sum of squared luminance,
// so the stats give each pixel's variance of the mean. Tiles of kTraceTile pixels render in
// parallel; a sample's pixel position and random stream depend only on (pixel, sample index,
// seed), so the picture is bit-identical for any thread count. Samples can be added in passes
// (progressive rendering with a time budget): pass k adds samples [first, first + count) at the
// pixel's scrambled Sobol points (sampling/sobol.h), the same whatever the pass sizes.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/progress.h"
#include "core/result.h"
#include "light/path.h"
#include "parallel/parallel_for.h"
#include "scene/scene.h"
#include "trace/camera_rays.h"
#include "trace/render.h"

namespace candela::light {

enum class GiMethod : uint8_t { Path, Photon };

struct PhotonSettings {
  int global_photons = 200000;   // emitted for the global map
  int caustic_photons = 200000;  // emitted for the caustic map (only paths L S+ D are stored)
  int k_nearest = 100;           // photons per radiance estimate
  float max_radius = 0;          // search radius (0: 5% of the scene's radius)
  int gather_rays = 0;  // final-gather rays per camera sample (0: visualise the global map)
  int max_bounces = kGiMaxBounces;  // safety cap; Russian roulette ends photons
};

struct GiSettings {
  GiMethod method = GiMethod::Path;
  int threads = 0;
  int spp = 16;
  uint64_t seed = 0;
  trace::PixelFilter filter = trace::PixelFilter::Box;
  PathSettings path;
  PhotonSettings photon;
  trace::AccelKind accel = trace::AccelKind::Bvh;
  LightPick light_pick = LightPick::Power;  // Uniform: for comparisons (--light-pick)
  // Told the fraction of the pass's tiles done (stage "path" or "photon"; "photons" around
  // the photon maps); can cancel, after which a pass skips its remaining tiles.
  Progress* progress = nullptr;
  const scene::Camera* camera = nullptr;  // when set, traced from instead of scene.camera
  // When set, a pass samples only these pixels of the frame (inside it); the accumulator is the
  // window's size.
  std::optional<trace::PixelWindow> window{};
};

struct GiAccumulator {
  int width = 0, height = 0;
  uint32_t samples = 0;        // per pixel so far
  std::vector<Color> sum;      // radiance sums, row-major, top row first
  std::vector<double> sum_sq;  // sums of squared luminance (variance estimate)
  Color mean(size_t i) const { return samples ? sum[i] / static_cast<float>(samples) : Color{}; }
  void to_image(trace::TraceImage& image) const;
  double mean_variance() const;  // mean over pixels of the luminance variance of the pixel mean
};

struct PhotonMaps;  // integrators/photon_map.h

// Everything prepared once per frame (scene.trace points at trace, so a frame never moves).
struct GiFrame {
  GiFrame();
  ~GiFrame();
  GiFrame(const GiFrame&) = delete;
  GiFrame& operator=(const GiFrame&) = delete;
  trace::CameraRays camera;
  trace::TraceScene trace;
  GiScene scene;
  std::unique_ptr<PhotonMaps> photons;
  int width = 0, height = 0;
  double ms_build = 0, ms_photons = 0;
};

struct GiStats {
  PathCounts rays;
  trace::SceneBuildStats build;
  double ms_build = 0, ms_photons = 0, ms_render = 0;
  size_t photons_global = 0, photons_caustic = 0;
  uint64_t samples = 0;  // camera samples in all
  int threads = 0;
  double mean_variance = 0;
  double samples_per_s() const;
};

// Errors: a bad camera or size, spp out of range, a bad index of refraction.
Result<std::unique_ptr<GiFrame>> prepare_gi(const scene::Scene& scene, const GiSettings& settings,
                                            int width, int height, parallel::Executor& executor);
// Adds `count` samples per pixel, numbered from acc.samples, to acc (allocated on first use).
PathCounts render_gi_pass(const GiFrame& frame, const GiSettings& settings, uint32_t count,
                          GiAccumulator& acc, parallel::Executor& executor);
// Sample `index` of window pixel (x, y) (y up), as a pass takes it: what --debug-pixel replays
// with settings.path.events set.
Color gi_sample(const GiFrame& frame, const GiSettings& settings,
                const trace::CameraCone& camera_cone, uint32_t x, uint32_t y, uint32_t index,
                PathCounts& counts);
// One-shot: prepare, settings.spp samples per pixel, image = the mean.
Result<GiStats> render_gi(const scene::Scene& scene, const GiSettings& settings, int width,
                          int height, trace::TraceImage& image, GiAccumulator* acc = nullptr);

}  // namespace candela::light
