// Texture decoding: an image file or an encoded image in memory in, a scene::Texture out
// (stb_image; its implementation lives in libstb). 8-bit images keep their bytes (Srgb8 when
// srgb is set, else Unorm8: decoded at lookup, scene/texture.h); 16-bit ones are decoded through
// the IEC 61966-2-1 formula (core/srgb.h) when srgb is set and stored as half floats; alpha is
// always linear. Rows are flipped from the file's top-to-bottom order to the bottom-to-top order
// of scene/texture.h, then the mip chain is box-filtered.
// The checks before decoding are in check_declared_size (and check_png_chunks).
#include "io/texture_file.h"

#include <stb_image.h>

#include <cctype>
#include <climits>
#include <cstring>
#include <vector>

#include "core/half.h"
#include "core/srgb.h"
#include "io/file_access.h"

namespace candela::io {
namespace {

// Deflate's largest expansion: 258 bytes from about 2 bits, so at most 1032 bytes out per byte in.
constexpr uint64_t kDeflateMaxRatio = 1032;

// A PNG's chunks, walked before stb_image sees them: each chunk's length (its 4-byte big-endian
// prefix) must fit in the bytes that follow, or stb_image would allocate what a corrupt IDAT
// declares (up to 2 GiB) before finding that the data is not there. Stops at IEND.
Status check_png_chunks(const uint8_t* data, size_t size, const std::string& name) {
  size_t at = 8;  // after the signature
  while (at < size) {
    if (size - at < 12)
      return Error{
          name, 0,
          "PNG is cut short inside the chunk at byte " + std::to_string(at) + " (truncated?)"};
    const uint64_t length = (uint64_t(data[at]) << 24) | (uint64_t(data[at + 1]) << 16) |
                            (uint64_t(data[at + 2]) << 8) | uint64_t(data[at + 3]);
    const std::string type(reinterpret_cast<const char*>(data + at + 4), 4);
    if (length > size - at - 12) {
      std::string shown;
      for (char c : type) shown += std::isalnum(static_cast<unsigned char>(c)) ? c : '?';
      return Error{name, 0,
                   "PNG chunk " + shown + " at byte " + std::to_string(at) + " declares " +
                       std::to_string(length) + " bytes; only " + std::to_string(size - at - 12) +
                       " follow (truncated or corrupt)"};
    }
    at += 12 + size_t(length);
    if (type == "IEND") break;
  }
  return {};
}

// The header's size against the limit, the data present and the budget, before decoding.
Status check_declared_size(const uint8_t* data, size_t size, const std::string& name, int w, int h,
                           int n, bool is16, Budget& budget) {
  const int max = budget.limits().max_texture_size;
  if (w <= 0 || h <= 0 || w > max || h > max)
    return Error{name, 0,
                 "image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is out of range (textures are at most " + std::to_string(max) + " a side)",
                 true};
  const uint64_t pixels = uint64_t(w) * uint64_t(h);
  uint64_t least = 0;  // the fewest bytes that can hold the declared image
  const char* format = nullptr;
  if (size >= 8 && std::memcmp(data, "\x89PNG\r\n\x1a\n", 8) == 0) {
    format = "PNG";
    least = pixels * uint64_t(n) * (is16 ? 2 : 1) / kDeflateMaxRatio;
    if (auto ok = check_png_chunks(data, size, name); !ok) return ok;
  } else if (size >= 2 && data[0] == 0xFF && data[1] == 0xD8) {
    format = "JPEG";
    least = (uint64_t(w + 7) / 8) * (uint64_t(h + 7) / 8) / 8;
  }
  if (format && size < least)
    return Error{name, 0,
                 std::string(format) + " declares " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels, which need at least " + std::to_string(least) + " bytes; it has " +
                     std::to_string(size) + " (truncated?)"};
  // stb_image's 4-channel buffer, the stored texels with their mip chain (4/3: 4 bytes a texel,
  // 8 as halves) and the mip build's float copy of level 1 (a quarter of the texels).
  const uint64_t bytes = pixels * 4 * (is16 ? 2 : 1) + pixels * (is16 ? 8 : 4) * 4 / 3 +
                         pixels * sizeof(scene::Texel) / 4;
  return budget.charge(bytes, name,
                       "texture of " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
}

Result<scene::Texture> decode(const uint8_t* data, size_t size, const std::string& name, bool srgb,
                              int expected_w, int expected_h, Budget& budget) {
  if (size == 0) return Error{name, 0, "image data is empty"};
  if (size > static_cast<size_t>(INT_MAX)) return Error{name, 0, "image data is too large"};
  const int len = static_cast<int>(size);
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &n))
    return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
  const bool is16 = stbi_is_16_bit_from_memory(data, len);
  if (auto ok = check_declared_size(data, size, name, w, h, n, is16, budget); !ok)
    return ok.error();
  if ((expected_w > 0 && expected_w != w) || (expected_h > 0 && expected_h != h))
    return Error{name, 0,
                 "image is " + std::to_string(w) + "x" + std::to_string(h) + " but declares " +
                     std::to_string(expected_w) + "x" + std::to_string(expected_h)};
  scene::MipLevel level;
  level.width = w, level.height = h;
  const size_t row_values = size_t(w) * 4;
  if (is16) {
    stbi_us* px = stbi_load_16_from_memory(data, len, &w, &h, &n, 4);
    if (!px) return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
    constexpr float k = 1.0f / 65535.0f;
    level.format = scene::TexelFormat::Half;
    level.halves.resize(row_values * size_t(h));
    for (int y = 0; y < h; ++y) {
      const stbi_us* row = px + size_t(h - 1 - y) * row_values;  // file rows top to bottom
      uint16_t* out = level.halves.data() + size_t(y) * row_values;
      for (size_t i = 0; i < row_values; ++i) {
        const float v = row[i] * k;
        out[i] = half_from_float(srgb && i % 4 != 3 ? linear_from_srgb(v) : v);
      }
    }
    stbi_image_free(px);
  } else {
    stbi_uc* px = stbi_load_from_memory(data, len, &w, &h, &n, 4);
    if (!px) return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
    level.format = srgb ? scene::TexelFormat::Srgb8 : scene::TexelFormat::Unorm8;
    level.bytes.resize(row_values * size_t(h));
    for (int y = 0; y < h; ++y)  // file rows top to bottom
      std::memcpy(level.bytes.data() + size_t(y) * row_values, px + size_t(h - 1 - y) * row_values,
                  row_values);
    stbi_image_free(px);
  }
  scene::Texture tex;
  tex.name = name;
  tex.levels.push_back(std::move(level));
  scene::build_mipmaps(tex);
  return tex;
}

}  // namespace

Result<scene::Texture> load_texture_from_memory(const uint8_t* data, size_t size,
                                                const std::string& name, bool srgb,
                                                int expected_width, int expected_height,
                                                Budget* budget) {
  Budget local;
  try {
    return decode(data, size, name, srgb, expected_width, expected_height,
                  budget ? *budget : local);
  } catch (const std::exception& e) {  // allocation failure
    return Error{name, 0, std::string("cannot load image: ") + e.what()};
  }
}

Result<scene::Texture> load_texture(const std::string& path, bool srgb, Budget* budget) {
  Budget local;
  Budget& b = budget ? *budget : local;
  try {
    auto bytes = read_file(path, "texture", b);
    if (!bytes) return bytes.error();
    return decode(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size(), path, srgb, 0, 0,
                  b);
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load texture: ") + e.what()};
  }
}

scene::Texture missing_texture(const std::string& name) {
  scene::Texture t;
  t.name = name;
  t.levels.push_back(scene::MipLevel{1, 1, {scene::Texel{1, 0, 1, 1}}});
  return t;
}

}  // namespace candela::io
