// Colour and depth targets in tile order: every 64x64 tile is one contiguous block of memory,
// owned by one thread while it renders, with the colour channels as separate planes (structure
// of arrays). Pixel (x, y) has y up: row 0 is the bottom row of the picture.
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "core/vec.h"
#include "raster/rasterize/scan.h"

namespace candela::raster {

constexpr int kTilePixels = kTileSize * kTileSize;

// Extra outputs (AOVs), per pixel, from the surface nearest the camera at the pixel centre:
// never anti-aliased, never blended (ids), so labels stay exact.
enum AovBit : uint32_t {
  kAovDepth = 1u << 0,        // linear view-space depth (distance along -z), 0 on background
  kAovDistance = 1u << 1,     // Euclidean distance to the eye, 0 on background
  kAovNormalWorld = 1u << 2,  // unit normal, world space, facing the viewer
  kAovNormalView = 1u << 3,   // unit normal, view space
  kAovObjectId = 1u << 4,     // scene node index + 1; 0 on background
  kAovMaterialId = 1u << 5,   // material index + 1; 0 on background
  kAovMask = 1u << 6,         // coverage: 1 opaque surface, alpha of blended ones, 0 background
  kAovAlbedo = 1u << 7,       // base colour times colour texture, linear
  kAovUv = 1u << 8,           // texture coordinates (u, v)
  kAovTriangleId = 1u << 9,   // index of the triangle in its mesh + 1; 0 on background
};

struct AovBuffers {
  uint32_t enabled = 0;  // AovBit mask
  std::vector<float> depth, distance, mask;
  std::vector<float> normal_world[3], normal_view[3], albedo[3], uv[2];
  std::vector<uint32_t> object_id, material_id, triangle_id;
};

struct Framebuffer {
  int width = 0, height = 0;
  int tiles_x = 0, tiles_y = 0;
  std::vector<float> r, g, b;      // linear colour
  std::vector<float> depth;        // window depth, cleared to the far value 1
  std::vector<uint16_t> overdraw;  // fragments written per pixel (only with count_overdraw)
  AovBuffers aov;
  // Multisampling: `samples` colour and depth values per pixel at slot index(x, y) * samples + s,
  // resolved into r, g, b by averaging (resolve_samples). depth then holds the pixel-centre
  // depth that drives the AOVs, which are never anti-aliased.
  int samples = 1;
  std::vector<float> sample_r, sample_g, sample_b, sample_depth;

  size_t index(int x, int y) const {
    const int tile = (y / kTileSize) * tiles_x + (x / kTileSize);
    return size_t(tile) * kTilePixels + size_t(y % kTileSize) * kTileSize + size_t(x % kTileSize);
  }
  Color color(int x, int y) const {
    const size_t i = index(x, y);
    return {r[i], g[i], b[i]};
  }
};

// Refuses sizes below 1 or above kMaxImageSize, and buffers that would not fit in memory.
// `aovs` (AovBit mask) selects the extra outputs to allocate.
Result<Framebuffer> make_framebuffer(int width, int height, bool count_overdraw = false,
                                     uint32_t aovs = 0, int samples = 1);
// The MSAA resolve: each pixel's colour is the mean of its samples (a box filter).
void resolve_samples(Framebuffer& fb);
void clear(Framebuffer& fb, Color background, float depth = 1.0f);

// Linear colour to sRGB-encoded 8-bit RGB, top row first.
Image8 to_srgb8(const Framebuffer& fb);
// One channel of a tile-ordered plane as rows, top row first (for writing AOVs).
template <class T>
std::vector<T> rows_top_first(const Framebuffer& fb, const std::vector<T>& plane) {
  std::vector<T> out(size_t(fb.width) * fb.height);
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x)
      out[size_t(fb.height - 1 - y) * fb.width + x] = plane[fb.index(x, y)];
  return out;
}
// Depth of covered pixels (depth < 1) normalised to [0, 255] over [near_value, far_value],
// nearest white; uncovered pixels black. Returns the range it used.
struct DepthRange {
  float lo = 1, hi = 0;
};
Image8 depth_to_gray8(const Framebuffer& fb, DepthRange* range = nullptr);

}  // namespace candela::raster
