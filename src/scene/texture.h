// Textures of the scene model: images with their mip chain, and how a material samples them.
// Texels are four channels (RGBA), rows bottom to top (the uv convention is in
// shading/texture.h), stored in one of four formats, the same for every level of a texture:
//   Srgb8:  4 bytes a texel, colour sRGB-encoded as an 8-bit file stores it (colour textures);
//           decoded at lookup, before filtering, by a 256-entry table (core/srgb.h).
//   Unorm8: 4 bytes, k / 255 (8-bit data maps: normal, metal-roughness, occlusion; alpha).
//   Half:   8 bytes, IEEE half floats, linear (16-bit PNGs, the API's float images).
//   Float:  16 bytes, linear floats (textures built by hand; the missing-texture magenta).
// Alpha is always linear (k x (1/255), as the 8-bit decoder always took it). A lookup decodes
// texels to linear floats (texel_at) and then filters, so level 0 of an 8-bit texture samples
// bit-identically to the float texels it used to be decoded into on load. Mip levels are
// box-filtered in linear light and stored back in the texture's format (rounded to the nearest
// code).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/half.h"
#include "core/srgb.h"
#include "core/vec.h"

namespace candela::scene {

using TextureId = uint32_t;

struct Texel {
  float r = 0, g = 0, b = 0, a = 1;
};

enum class TexelFormat : uint8_t { Float, Srgb8, Unorm8, Half };

struct MipLevel {
  int width = 0, height = 0;
  std::vector<Texel> texels;  // Float: width * height, row-major
  TexelFormat format = TexelFormat::Float;
  std::vector<uint8_t> bytes{};    // Srgb8, Unorm8: 4 per texel, row-major
  std::vector<uint16_t> halves{};  // Half: 4 per texel, row-major
};

struct Texture {
  std::string name;              // file or glTF image name, for messages
  std::vector<MipLevel> levels;  // levels[0] is the full image; box-filtered down to 1x1
};

// Whether a level's size and storage agree (a level that does not is never sampled).
inline bool level_ok(const MipLevel& l) {
  if (l.width <= 0 || l.height <= 0) return false;
  const size_t n = static_cast<size_t>(l.width) * static_cast<size_t>(l.height);
  switch (l.format) {
    case TexelFormat::Float:
      return l.texels.size() == n;
    case TexelFormat::Srgb8:
    case TexelFormat::Unorm8:
      return l.bytes.size() == 4 * n;
    case TexelFormat::Half:
      break;
  }
  return l.halves.size() == 4 * n;
}

// Texel i (row-major index) of a level that is level_ok, decoded to linear floats. srgb8: the
// table of linear_from_srgb8_table() (callers that fetch many texels look it up once).
inline Texel texel_at(const MipLevel& l, size_t i, const float* srgb8) {
  switch (l.format) {
    case TexelFormat::Float:
      return l.texels[i];
    case TexelFormat::Srgb8: {
      const uint8_t* p = &l.bytes[4 * i];
      return {srgb8[p[0]], srgb8[p[1]], srgb8[p[2]], float(p[3]) * (1.0f / 255.0f)};
    }
    case TexelFormat::Unorm8: {
      const uint8_t* p = &l.bytes[4 * i];
      return {float(p[0]) / 255.0f, float(p[1]) / 255.0f, float(p[2]) / 255.0f,
              float(p[3]) * (1.0f / 255.0f)};
    }
    case TexelFormat::Half:
      break;
  }
  const uint16_t* p = &l.halves[4 * i];
  return {float_from_half(p[0]), float_from_half(p[1]), float_from_half(p[2]),
          float_from_half(p[3])};
}
inline Texel texel_at(const MipLevel& l, size_t i) {
  return texel_at(l, i, linear_from_srgb8_table().data());
}

// A level of w x h texels in `format`, from linear texels (row-major): colour encoded to sRGB
// (Srgb8), or each channel rounded to its nearest code (Unorm8: round(255 v) of v clamped to
// [0, 1]; Half: nearest half, finite values beyond +-65504 clamped to it).
MipLevel make_level(int width, int height, TexelFormat format, const std::vector<Texel>& linear);

// The bytes the texels of every level take.
size_t texture_bytes(const Texture& tex);

// Builds levels[1..] from levels[0] by 2x2 box filtering of the decoded texels (odd sizes: the
// last row/column is averaged in), down to 1x1, each stored in level 0's format: the mip chain
// is part of the texture, built once when it is made.
void build_mipmaps(Texture& tex);

enum class Wrap : uint8_t { Repeat, MirroredRepeat, Clamp };
enum class Filter : uint8_t { Nearest, Bilinear, Trilinear };

// KHR_texture_transform: uv' = T * R * S * uv (offset, rotation in radians, scale).
struct UvTransform {
  Vec2 offset{0, 0};
  float rotation = 0;
  Vec2 scale{1, 1};
};

// A material's reference to a texture.
struct TextureRef {
  TextureId texture = UINT32_MAX;  // UINT32_MAX: none
  Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
  Filter filter = Filter::Trilinear;
  UvTransform transform;
  bool valid() const { return texture != UINT32_MAX; }
};

}  // namespace candela::scene
