// Textures of the scene model: images with their mip chain, and how a material samples them.
// Texels are stored linear (sRGB colour textures are decoded on load; data maps such as
// normal or metal-roughness maps are kept as stored), four channels (RGBA), rows bottom to top;
// the uv convention is in shading/texture.h.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"

namespace candela::scene {

using TextureId = uint32_t;

struct Texel {
  float r = 0, g = 0, b = 0, a = 1;
};

struct MipLevel {
  int width = 0, height = 0;
  std::vector<Texel> texels;  // width * height, row-major
};

struct Texture {
  std::string name;              // file or glTF image name, for messages
  std::vector<MipLevel> levels;  // levels[0] is the full image; box-filtered down to 1x1
};

// Whether a level's size and texel count agree (a level that does not is never sampled).
inline bool level_ok(const MipLevel& l) {
  return l.width > 0 && l.height > 0 &&
         l.texels.size() == static_cast<size_t>(l.width) * static_cast<size_t>(l.height);
}

// Builds levels[1..] from levels[0] by 2x2 box filtering (odd sizes: the last row/column is
// averaged in), down to 1x1: the mip chain is part of the texture, built once when it is made.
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
