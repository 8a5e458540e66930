// Framebuffer allocation, clearing and resolve to 8-bit sRGB (tile order -> rows, y flipped).
#include "raster/framebuffer.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <type_traits>

#include "color/encode.h"
#include "core/fixed.h"

namespace candela::raster {

Result<Framebuffer> make_framebuffer(int width, int height, bool count_overdraw, uint32_t aovs,
                                     int samples) {
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8)
    return Error{"", 0, "MSAA takes 1, 2, 4 or 8 samples, not " + std::to_string(samples)};
  if (width < 1 || height < 1)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is empty or negative"};
  if (width > kMaxImageSize || height > kMaxImageSize)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds the maximum of " + std::to_string(kMaxImageSize) +
                     " pixels per side"};
  Framebuffer fb;
  fb.width = width;
  fb.height = height;
  fb.tiles_x = (width + kTileSize - 1) / kTileSize;
  fb.tiles_y = (height + kTileSize - 1) / kTileSize;
  const size_t n = size_t(fb.tiles_x) * fb.tiles_y * kTilePixels;
  try {
    fb.r.resize(n);
    fb.g.resize(n);
    fb.b.resize(n);
    fb.depth.resize(n, 1.0f);
    if (count_overdraw) fb.overdraw.resize(n, 0);
    fb.samples = samples;
    if (samples > 1) {
      fb.sample_r.resize(n * samples);
      fb.sample_g.resize(n * samples);
      fb.sample_b.resize(n * samples);
      fb.sample_depth.resize(n * samples, 1.0f);
    }
    AovBuffers& a = fb.aov;
    a.enabled = aovs;
    if (aovs & kAovDepth) a.depth.resize(n);
    if (aovs & kAovDistance) a.distance.resize(n);
    if (aovs & kAovMask) a.mask.resize(n);
    for (int c = 0; c < 3; ++c) {
      if (aovs & kAovNormalWorld) a.normal_world[c].resize(n);
      if (aovs & kAovNormalView) a.normal_view[c].resize(n);
      if (aovs & kAovAlbedo) a.albedo[c].resize(n);
    }
    for (int c = 0; c < 2; ++c)
      if (aovs & kAovUv) a.uv[c].resize(n);
    if (aovs & kAovObjectId) a.object_id.resize(n);
    if (aovs & kAovMaterialId) a.material_id.resize(n);
    if (aovs & kAovTriangleId) a.triangle_id.resize(n);
  } catch (const std::bad_alloc&) {
    return Error{"", 0,
                 "image buffers of " + std::to_string(width) + "x" + std::to_string(height) +
                     " do not fit in memory"};
  }
  return fb;
}

void clear(Framebuffer& fb, Color background, float depth) {
  std::fill(fb.r.begin(), fb.r.end(), background.x);
  std::fill(fb.g.begin(), fb.g.end(), background.y);
  std::fill(fb.b.begin(), fb.b.end(), background.z);
  std::fill(fb.depth.begin(), fb.depth.end(), depth);
  std::fill(fb.overdraw.begin(), fb.overdraw.end(), uint16_t{0});
  std::fill(fb.sample_r.begin(), fb.sample_r.end(), background.x);
  std::fill(fb.sample_g.begin(), fb.sample_g.end(), background.y);
  std::fill(fb.sample_b.begin(), fb.sample_b.end(), background.z);
  std::fill(fb.sample_depth.begin(), fb.sample_depth.end(), depth);
  AovBuffers& a = fb.aov;
  const auto zero = [](auto& v) {
    std::fill(v.begin(), v.end(), typename std::decay_t<decltype(v)>::value_type{});
  };
  zero(a.depth), zero(a.distance), zero(a.mask), zero(a.object_id), zero(a.material_id);
  zero(a.triangle_id);
  for (int c = 0; c < 3; ++c) zero(a.normal_world[c]), zero(a.normal_view[c]), zero(a.albedo[c]);
  zero(a.uv[0]), zero(a.uv[1]);
}

void resolve_samples(Framebuffer& fb) {
  if (fb.samples <= 1) return;
  const size_t n = fb.r.size(), s = static_cast<size_t>(fb.samples);
  const float inv = 1.0f / static_cast<float>(fb.samples);
  for (size_t i = 0; i < n; ++i) {
    float r = 0, g = 0, b = 0;
    for (size_t k = 0; k < s; ++k)
      r += fb.sample_r[i * s + k], g += fb.sample_g[i * s + k], b += fb.sample_b[i * s + k];
    fb.r[i] = r * inv, fb.g[i] = g * inv, fb.b[i] = b * inv;
  }
}

Image8 to_srgb8(const Framebuffer& fb) {
  return color::encode_srgb8(fb.width, fb.height, [&](int x, int y) {
    const size_t i = fb.index(x, fb.height - 1 - y);  // the framebuffer's rows run bottom up
    return Color{fb.r[i], fb.g[i], fb.b[i]};
  });
}

Image8 depth_to_gray8(const Framebuffer& fb, DepthRange* range) {
  DepthRange r;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const float d = fb.depth[fb.index(x, y)];
      if (d < 1.0f) r.lo = std::min(r.lo, d), r.hi = std::max(r.hi, d);
    }
  Image8 img{fb.width, fb.height, 1, std::vector<uint8_t>(size_t(fb.width) * fb.height, 0)};
  const float span = r.hi > r.lo ? r.hi - r.lo : 1.0f;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const float d = fb.depth[fb.index(x, y)];
      if (d >= 1.0f) continue;
      const float t = 1.0f - (d - r.lo) / span;  // nearest white
      // Covered pixels map to 1..255 so that the farthest one stays distinct from the background.
      img.pixels[size_t(fb.height - 1 - y) * fb.width + x] =
          static_cast<uint8_t>(std::lround(std::clamp(1.0f + t * 254.0f, 1.0f, 255.0f)));
    }
  if (range) *range = r;
  return img;
}

}  // namespace candela::raster
