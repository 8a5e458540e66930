// Texture storage and the mip chain (texture.h): formats encoded from linear texels, and 2x2
// box filtering level by level, as OpenGL's glGenerateMipmap is usually implemented (GL 4.6
// section 8.14.4 leaves the filter open).
#include "scene/texture.h"

#include <algorithm>
#include <cmath>

namespace candela::scene {

namespace {

constexpr float kHalfMax = 65504;

uint8_t unorm8(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
}

uint16_t half(float v) {
  return half_from_float(std::isfinite(v) ? std::clamp(v, -kHalfMax, kHalfMax) : v);
}

}  // namespace

MipLevel make_level(int width, int height, TexelFormat format, const std::vector<Texel>& linear) {
  MipLevel l;
  l.width = width, l.height = height, l.format = format;
  switch (format) {
    case TexelFormat::Float:
      l.texels = linear;
      break;
    case TexelFormat::Srgb8:
    case TexelFormat::Unorm8:
      l.bytes.resize(4 * linear.size());
      for (size_t i = 0; i < linear.size(); ++i) {
        const Texel& t = linear[i];
        uint8_t* p = &l.bytes[4 * i];
        if (format == TexelFormat::Srgb8)
          p[0] = srgb8_from_linear(t.r), p[1] = srgb8_from_linear(t.g),
          p[2] = srgb8_from_linear(t.b);
        else
          p[0] = unorm8(t.r), p[1] = unorm8(t.g), p[2] = unorm8(t.b);
        p[3] = unorm8(t.a);
      }
      break;
    case TexelFormat::Half:
      l.halves.resize(4 * linear.size());
      for (size_t i = 0; i < linear.size(); ++i) {
        const Texel& t = linear[i];
        uint16_t* p = &l.halves[4 * i];
        p[0] = half(t.r), p[1] = half(t.g), p[2] = half(t.b), p[3] = half(t.a);
      }
      break;
  }
  return l;
}

size_t texture_bytes(const Texture& tex) {
  size_t bytes = 0;
  for (const MipLevel& l : tex.levels)
    bytes += l.texels.size() * sizeof(Texel) + l.bytes.size() + l.halves.size() * sizeof(uint16_t);
  return bytes;
}

void build_mipmaps(Texture& tex) {
  if (tex.levels.empty()) return;
  tex.levels.resize(1);
  if (!level_ok(tex.levels[0])) return;
  const TexelFormat format = tex.levels[0].format;
  const float* srgb8 = linear_from_srgb8_table().data();
  int src_w = tex.levels[0].width, src_h = tex.levels[0].height;
  size_t count = 1;
  for (int w = src_w, h = src_h; w > 1 || h > 1; w = std::max(1, w / 2), h = std::max(1, h / 2))
    ++count;
  tex.levels.reserve(count);  // level 0 stays where it is while level 1 is read from it
  // Each level is averaged from the previous one's linear values: level 0's decoded texels, then
  // the float averages kept from the level before (not the codes stored), so a stored level is
  // the float chain's value rounded once. Only a quarter of level 0 is ever held as floats.
  std::vector<Texel> src, dst;
  const MipLevel& level0 = tex.levels[0];
  const auto at = [&](int x, int y) {
    const size_t i = size_t(y) * size_t(src_w) + size_t(x);
    return src.empty() ? texel_at(level0, i, srgb8) : src[i];
  };
  while (src_w > 1 || src_h > 1) {
    const int dst_w = std::max(1, src_w / 2), dst_h = std::max(1, src_h / 2);
    dst.assign(static_cast<size_t>(dst_w) * static_cast<size_t>(dst_h), Texel{});
    for (int j = 0; j < dst_h; ++j) {
      // Source rows of this output row: 2j and 2j+1 (one row when the source has one), plus the
      // odd last row on the last output row.
      const int y0 = src_h == 1 ? 0 : 2 * j;
      const int y1 = src_h == 1 ? 0 : (j == dst_h - 1 ? src_h - 1 : 2 * j + 1);
      for (int i = 0; i < dst_w; ++i) {
        const int x0 = src_w == 1 ? 0 : 2 * i;
        const int x1 = src_w == 1 ? 0 : (i == dst_w - 1 ? src_w - 1 : 2 * i + 1);
        Texel sum{0, 0, 0, 0};
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const Texel t = at(x, y);
            sum.r += t.r, sum.g += t.g, sum.b += t.b, sum.a += t.a;
          }
        const float n = static_cast<float>((y1 - y0 + 1) * (x1 - x0 + 1));
        dst[static_cast<size_t>(j) * static_cast<size_t>(dst_w) + static_cast<size_t>(i)] = {
            sum.r / n, sum.g / n, sum.b / n, sum.a / n};
      }
    }
    tex.levels.push_back(make_level(dst_w, dst_h, format, dst));
    std::swap(src, dst);
    src_w = dst_w, src_h = dst_h;
  }
}

}  // namespace candela::scene
