// A rendered Frame: linear float colour and the requested AOVs as plain row-major arrays, TOP
// row first (numpy's (H, W, C), matplotlib's imshow and PIL's order), pixel (column i, row j) at
// index (j * width + i) * channels. Every renderer fills every AOV it was asked for, from the
// surface seen through each pixel's centre (never anti-aliased, so labels stay exact):
//   depth        1  float   view-space depth of the surface (distance along the view direction;
//                           OpenCV's z); +inf where no surface
//   distance     1  float   distance along the pixel's ray from the eye (orthographic: from the
//                           eye's plane); +inf where no surface
//   normal       3  float   unit surface normal, world space, facing the camera; 0 where none
//   normal_view  3  float   the same in view space (x right, y up, z towards the camera)
//   object_id    1  uint32  ObjectId of the surface; 0 where none
//   triangle_id  1  uint32  1 + the triangle's index in its mesh; 0 where none (and for the
//                           ray tracers' exact spheres, planes, boxes and disks, which have no
//                           triangles: render with trace.tessellate for their ids)
//   material_id  1  uint32  MaterialId; 0 where none
//   mask         1  float   coverage: 1 opaque surface, alpha of blended ones over it, 0 none
//   albedo       3  float   base colour x vertex colour x colour texture, linear
//   uv           2  float   texture coordinates
//   overdraw     1  uint32  the rasterizer: fragments written to the pixel; the ray tracers:
//                           surfaces the pixel-centre ray crosses (depth complexity)
#pragma once
#include <candela/export.h>
#include <candela/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace candela {

enum class Renderer : uint8_t { Raster, Whitted, Path, Photon, Radiosity };

enum class Aov : uint8_t {
  Depth,
  Distance,
  Normal,
  NormalView,
  ObjectId,
  TriangleId,
  MaterialId,
  Mask,
  Albedo,
  Uv,
  Overdraw,
};
constexpr int kAovCount = 11;

CANDELA_API const char* aov_name(Aov aov);  // "depth", "normal_view", "triangle_id", ...
CANDELA_API int aov_channels(Aov aov);
CANDELA_API bool aov_is_integer(Aov aov);  // uint32 (ids, overdraw) or float
// The name, or nullopt; "id" is accepted for object_id.
CANDELA_API std::optional<Aov> parse_aov(const std::string& name);

// The display transform of the 8-bit view: exposure (times 2^EV), a tone curve, sRGB encoding,
// quantisation (docs/global-illumination.md, "Display").
enum class ToneCurve : uint8_t { Clamp, Reinhard, Filmic };
enum class Dither : uint8_t { None, Ordered, FloydSteinberg };
struct ToneMapping {
  ToneCurve curve = ToneCurve::Clamp;
  float exposure = 0;  // EV
  Dither dither = Dither::None;
};

struct FrameStats {
  double ms_total = 0;   // the whole render call
  uint32_t spp = 0;      // samples per pixel taken (progressive renders: as many as fitted)
  std::string report{};  // what every stage did, as `candela render --stats` prints it
};

struct CANDELA_API Frame {
  int width = 0, height = 0;
  Renderer renderer = Renderer::Raster;
  ToneMapping tone{};          // the render's, used by to_srgb8
  std::vector<float> color{};  // 3 per pixel, linear RGB
  std::vector<float> depth{}, distance{}, normal{}, normal_view{}, mask{}, albedo{}, uv{};
  std::vector<uint32_t> object_id{}, triangle_id{}, material_id{}, overdraw{};
  // The rasterizer with raster.keep_window_depth: its z-buffer, 1 per pixel, top row first
  // (window depth in [0, 1), 1 where nothing was drawn; multisampled: the pixel centre's).
  std::vector<float> window_depth{};
  FrameStats stats{};

  bool has(Aov aov) const;
  // The AOV's values (empty when not rendered): floats for float AOVs, else empty, and the
  // uint32 ones for the others.
  const std::vector<float>* floats(Aov aov) const;
  const std::vector<uint32_t>* integers(Aov aov) const;
};

// The colour as 8-bit sRGB, 3 per pixel, top row first, through `tone` (Frame::tone by default).
CANDELA_API std::vector<uint8_t> to_srgb8(const Frame& frame);
CANDELA_API std::vector<uint8_t> to_srgb8(const std::vector<float>& linear_rgb, int width,
                                          int height, const ToneMapping& tone);

}  // namespace candela
