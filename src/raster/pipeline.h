// The rasterization pipeline: the one place that knows the stage order.
//   scene graph -> instances -> [object cull] -> vertex transform and lighting ->
//   [triangle cull] -> clip (homogeneous) -> divide + viewport + snap -> setup -> bin ->
//   scan (tiled or scanline) -> interpolate -> depth test -> shade -> framebuffer ->
//   [non-photorealistic passes: hatching -> image-space edges -> feature lines]
// In: a Scene and settings. Out: the framebuffer and what every stage did (RasterStats).
// The picture is bit-identical for any thread count: geometry runs in submission order and
// every tile applies its triangles in that order.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/progress.h"
#include "core/result.h"
#include "raster/framebuffer.h"
#include "raster/geometry/clip_line.h"
#include "raster/geometry/cull.h"
#include "raster/npr/npr_settings.h"
#include "raster/rasterize/triangle_setup.h"
#include "scene/scene.h"

namespace candela::raster {

enum class RasterizerKind : uint8_t { Tiled, Scanline };
enum class DepthFunc : uint8_t { Less, LessEqual, Greater, GreaterEqual, Equal, Always };
enum class HiddenSurface : uint8_t { ZBuffer, Painter };
// Triangle edges as lines: none, instead of the surfaces (every edge), or over the shaded
// surfaces, depth-tested against them (the visible edges).
enum class EdgeMode : uint8_t { None, Wireframe, Overlay };

// --debug-pixel: the set-up triangles whose coverage includes one pixel's centre, in submission
// order (what the depth test then sees, nearest not yet decided), with their window depth there.
struct CoveringTriangle {
  scene::NodeId node = 0;
  scene::MaterialId material = 0;
  uint32_t primitive = 0;  // index in its mesh
  float window_z = 0;
  bool front_facing = true, blended = false;
};
struct DebugPixel {
  int x = 0, y = 0;  // window pixel (y up)
  std::vector<CoveringTriangle> covering;
};

struct RasterSettings {
  int threads = 0;  // 0: all cores
  RasterizerKind rasterizer = RasterizerKind::Tiled;
  CullMode cull = CullMode::Back;
  FrontFace front_face = FrontFace::CounterClockwise;
  DepthFunc depth_func = DepthFunc::Less;
  HiddenSurface hidden_surface = HiddenSurface::ZBuffer;
  std::optional<scene::ShadingMode> shading;  // overrides every material's shading frequency
  EdgeMode edges = EdgeMode::None;
  Color edge_color{1, 1, 1};
  LineClip line_clip = LineClip::LiangBarsky;  // the clipper of the edges' 3D lines
  npr::NprSettings npr;  // toon shading, feature lines, image-space edges, hatching (docs/npr.md)
  bool count_overdraw = false;   // count fragments per pixel (watertightness tests, --overdraw)
  Progress* progress = nullptr;  // told the fraction of instances drawn; can cancel
  const scene::Camera* camera = nullptr;  // when set, drawn from instead of scene.camera
  DebugPixel* debug = nullptr;            // when set, records the triangles covering its pixel
};

struct RasterStats {
  size_t instances = 0, instances_culled = 0, instances_inside = 0, instances_intersecting = 0;
  size_t vertices = 0;
  size_t triangles_submitted = 0;
  size_t triangles_invalid = 0;        // NaN/inf coordinates or bad indices
  size_t triangles_degenerate = 0;     // zero snapped area
  size_t triangles_culled = 0;         // back (or front) faces
  size_t triangles_clipped = 0;        // sent through the clipper
  size_t triangles_clip_rejected = 0;  // entirely outside one plane
  size_t triangles_from_clipping = 0;  // produced by fanning clipped polygons
  size_t triangles_rasterized = 0;     // set up and binned
  size_t tile_bins = 0;                // (triangle, tile) pairs
  size_t fragments_covered = 0;        // pixel centres inside a triangle
  size_t depth_failures = 0;
  size_t fragments_discarded = 0;  // alpha test (MASK materials)
  size_t fragments_shaded = 0;
  size_t edges_drawn = 0, edge_pixels = 0;  // --wireframe / --edges
  // --npr: feature edges drawn by kind, their pixels, image-space edge and hatched pixels.
  size_t npr_silhouettes = 0, npr_creases = 0, npr_boundaries = 0, npr_line_pixels = 0;
  size_t npr_image_edge_pixels = 0, npr_hatched_pixels = 0;
  double ms_vertex = 0, ms_geometry = 0, ms_raster = 0, ms_npr = 0, ms_total = 0;
};

struct FrameMemory;  // frame_memory.h

// Renders scene into fb (which sets the size; the scene's image size is the caller's business)
// and returns the stats, or an error for a bad camera (or "cancelled" when settings.progress
// was cancelled). `memory`, when given, is reused across
// calls; without it the buffers are allocated for this frame alone.
Result<RasterStats> render(const scene::Scene& scene, const RasterSettings& settings,
                           Framebuffer& fb, FrameMemory* memory = nullptr);

}  // namespace candela::raster
