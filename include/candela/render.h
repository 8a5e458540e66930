// render(scene, options) -> Frame, for every renderer: the rasterizer (Raster), Whitted ray
// tracing, path tracing, photon mapping and radiosity. One RenderOptions for all; the fields
// a renderer does not use are ignored (unused_options names them, for front ends that warn).
// Thread-safe: renders of different scenes, or of one const scene, may run at once. Each
// render runs on its own TBB task arena of `threads` threads and changes nothing process-wide.
// Throws candela::Exception for bad options or scenes, candela::Cancelled when the progress
// callback asked to stop.
#pragma once
#include <candela/camera.h>
#include <candela/export.h>
#include <candela/frame.h>
#include <candela/progress.h>
#include <candela/scene.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace candela {

enum class Antialias : uint8_t { None, Msaa2, Msaa4, Msaa8, Ssaa2, Ssaa3, Ssaa4 };
enum class Cull : uint8_t { Back, Front, None };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };
enum class Rasterizer : uint8_t { Tiled, Scanline };
enum class DepthFunc : uint8_t { Less, LessEqual, Greater, GreaterEqual, Equal, Always };
enum class HiddenSurface : uint8_t { ZBuffer, Painter };
enum class Edges : uint8_t { None, Wireframe, Overlay };
enum class LineClip : uint8_t { LiangBarsky, CohenSutherland };  // of the edges' 3D lines
enum class PixelFilter : uint8_t { Box, Tent };
enum class Accel : uint8_t { Bvh, Grid, None, Kd };
enum class LightPick : uint8_t { Power, Uniform };
// Whitted's shadow rays: every surface blocks the light (Opaque), or transparent ones pass it
// attenuated by their transmission and absorption (Filtered; docs/ray-tracing.md).
enum class Shadows : uint8_t { Opaque, Filtered };

// Non-photorealistic rendering in the rasterizer (docs/npr.md). Materials may be toon-shaded by
// the scene file ("model": "toon"); toon_bands turns every other material into toon too.
struct NprOptions {
  int toon_bands = 0;        // 0: off; 2 to 16: every non-toon material with that many bands
  bool lines = false;        // silhouette, crease and boundary edges of the meshes (object space)
  bool image_edges = false;  // depth and normal discontinuities of the picture (image space)
  bool hatching = false;     // pencil hatching by tonal art maps (screen space)
  int line_width = 1;        // pixels, 1 to 16
  float crease_angle_deg = 60;  // (0, 180): object-space creases and image-space normal edges
  float hatch_scale = 1;        // screen pixels per tonal-art-map texel, 0.25 to 16
  Float3 line_color{0, 0, 0};   // linear
};

struct RasterOptions {
  Cull cull = Cull::Back;
  FrontFace front_face = FrontFace::CounterClockwise;
  Rasterizer rasterizer = Rasterizer::Tiled;
  DepthFunc depth_func = DepthFunc::Less;
  HiddenSurface hidden_surface = HiddenSurface::ZBuffer;
  std::optional<Shading> shading{};  // overrides every material's
  Edges edges = Edges::None;
  LineClip line_clip = LineClip::LiangBarsky;  // both clip in homogeneous space, same lines
  // Keep the z-buffer in Frame::window_depth, for z-compositing pictures of parts of a scene
  // (sort-last, candela/distributed.h): the values the depth test compared.
  bool keep_window_depth = false;
  NprOptions npr{};
};

// The ray tracers (whitted, path, photon).
struct TraceOptions {
  PixelFilter filter = PixelFilter::Box;
  float min_weight = 1.0f / 256;  // whitted: path weight below which recursion stops
  Accel accel = Accel::Bvh;
  bool tessellate = false;  // whitted: intersect the triangles of built-in shapes, not the shapes
  Shadows shadows = Shadows::Opaque;        // whitted
  LightPick light_pick = LightPick::Power;  // path, photon
};

struct PhotonOptions {
  int global_photons = 200000, caustic_photons = 200000;
  int k_nearest = 100;
  float max_radius = 0;  // 0: 5% of the scene's radius
  int gather_rays = 1;   // final-gather rays per sample (0: show the global map)
};

struct RadiosityOptions {
  float max_patch_area = 0.0005f;  // world units^2
  int hemicube_res = 128;
  float threshold = 0.01f;  // stop at or below this fraction of the emitted power unshot
  size_t max_shots = 0;     // 0: 50 x the patch count
  std::string load_solution{},
      save_solution{};  // files of a solved radiosity (skip / keep the solve)
};

struct RenderOptions {
  Renderer renderer = Renderer::Raster;
  int width = 0, height = 0;              // 0: the scene's size (an OpenCV camera's own image size)
  std::optional<Camera> camera{};         // unset: the scene's camera
  int spp = 0;                            // samples per pixel; 0: 1 (whitted), 16 (path, photon)
  uint64_t seed = 0;                      // of the ray tracers' sample positions and paths
  int threads = 0;                        // 0: all cores; the picture is the same for any count
  Antialias antialias = Antialias::None;  // raster (the ray tracers sample with spp)
  std::vector<Aov> aovs{};
  ToneMapping tone{};        // of Frame::to_srgb8 (colour stays linear)
  int max_depth = -1;        // bounces; -1: 8 (whitted), 64 (path, photon: a safety cap)
  double time_budget_s = 0;  // path, photon: > 0 renders passes of spp until it runs out
  ProgressCallback progress{};
  // Path and photon with a time budget: called with the frame so far after a pass, at most
  // every preview_interval_s (e.g. to write the picture as it improves).
  std::function<void(const Frame&)> preview{};
  double preview_interval_s = 10;
  RasterOptions raster{};
  TraceOptions trace{};
  PhotonOptions photon{};
  RadiosityOptions radiosity{};
};

CANDELA_API Frame render(const Scene& scene, const RenderOptions& options);

// A rectangle of a picture's pixels: column x, row y from the top, width x height.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// The picture of render(scene, options) a rectangle at a time, the scene prepared once: next()
// gives the next rectangle (nullopt: no more), done(rect, tile) receives its colour as a Frame of
// the rectangle's size, each pixel the value render() gives it (path and photon: at a fixed spp;
// the ray tracers trace only the rectangle's pixels, the rasterizer and radiosity render the
// whole picture once and hand out parts of it). For spreading one frame over processes
// (candela/distributed.h). Colour only: throws candela::Exception for AOVs, a time budget, or a
// rectangle outside the picture.
CANDELA_API FrameStats render_tiles(const Scene& scene, const RenderOptions& options,
                                    const std::function<std::optional<PixelRect>()>& next,
                                    const std::function<void(const PixelRect&, Frame&)>& done);
// The picture's size for these options (the options', the OpenCV camera's or the scene's).
CANDELA_API std::array<int, 2> render_size(const Scene& scene, const RenderOptions& options);

// Names ("spp", "antialias", "raster.cull", "photon", ...) of the options set away from their
// defaults that `options.renderer` does not use.
CANDELA_API std::vector<std::string> unused_options(const RenderOptions& options);

// What of `scene` the renderer ignores, one sentence each (a light's attenuation in path and
// photon, which fall off as 1/d^2; the punctual lights in radiosity, where only surfaces emit),
// so that a caller can warn about it. Empty when the renderer uses everything.
CANDELA_API std::vector<std::string> ignored_scene_features(const Scene& scene, Renderer renderer);

CANDELA_API const char* renderer_name(Renderer renderer);  // "raster", "whitted", ...
CANDELA_API std::optional<Renderer> parse_renderer(const std::string& name);

}  // namespace candela
