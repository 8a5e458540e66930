// Textures from pixel arrays: an image is width x height texels of 1 to 4 channels (grey,
// grey + alpha, RGB, RGBA), row-major with the TOP row first (as image files, numpy and PIL
// store them), either 8-bit or float. Colour textures in 8 bits are sRGB-encoded (srgb = true)
// and decoded to linear; float texels and data maps (normal, metal-roughness, occlusion:
// srgb = false) are used as given. The scene copies the texels and builds the mip chain.
#pragma once
#include <candela/types.h>

#include <cstdint>
#include <span>
#include <string>

namespace candela {

// As a texture, u8 data is kept as bytes (4 a texel, decoded at lookup) and f32 data as half
// floats (8 a texel; finite values beyond +-65504 are clamped to it).
struct ImageData {
  int width = 0, height = 0, channels = 0;  // channels 1..4
  std::span<const uint8_t> u8{};            // width * height * channels, or empty
  std::span<const float> f32{};             // or this one (exactly one of the two is set)
  bool srgb = true;                         // u8 colour data is sRGB-encoded
  std::string name{};                       // for messages and SceneInfo
};

enum class Wrap : uint8_t { Repeat, MirroredRepeat, Clamp };
enum class TextureFilter : uint8_t { Nearest, Bilinear, Trilinear };

// A material's use of a texture. uv convention: u to the right, v UP from the image's bottom
// row (OpenGL's; glTF and OBJ files are converted on load): uv (0, 0) is the bottom-left corner
// of the image, (0, 1) the top-left.
struct TextureSlot {
  TextureId texture = kNoTexture;
  Wrap wrap_u = Wrap::Repeat, wrap_v = Wrap::Repeat;
  TextureFilter filter = TextureFilter::Trilinear;
  // uv' = offset + rotate(rotation_rad) (scale * uv), as KHR_texture_transform.
  Float2 offset{0, 0};
  float rotation_rad = 0;
  Float2 scale{1, 1};
  bool valid() const { return texture != kNoTexture; }
};

}  // namespace candela
