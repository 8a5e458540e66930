// Texture decoding: an image file or an encoded image in memory in, a scene::Texture out
// (stb_image; its implementation lives in libstb). 8-bit images are decoded through a 256-entry
// table of the IEC 61966-2-1 transfer function (core/srgb.h) when srgb is set, 16-bit ones
// through the formula; alpha is always linear. Rows are flipped from the file's top-to-bottom
// order to the bottom-to-top order of scene/texture.h, then the mip chain is box-filtered.
#include "io/texture_file.h"

#include <stb_image.h>

#include <array>
#include <climits>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/fixed.h"
#include "core/srgb.h"

namespace candela::io {
namespace {

Result<scene::Texture> decode(const uint8_t* data, size_t size, const std::string& name, bool srgb,
                              int expected_w, int expected_h) {
  if (size == 0) return Error{name, 0, "image data is empty"};
  if (size > static_cast<size_t>(INT_MAX)) return Error{name, 0, "image data is too large"};
  const int len = static_cast<int>(size);
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &n))
    return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
  if (w <= 0 || h <= 0 || w > kMaxImageSize || h > kMaxImageSize)
    return Error{name, 0,
                 "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range"};
  if ((expected_w > 0 && expected_w != w) || (expected_h > 0 && expected_h != h))
    return Error{name, 0,
                 "image is " + std::to_string(w) + "x" + std::to_string(h) + " but declares " +
                     std::to_string(expected_w) + "x" + std::to_string(expected_h)};
  scene::MipLevel level{w, h, std::vector<scene::Texel>(size_t(w) * size_t(h))};
  const auto store = [&](auto* pixels, auto to_linear, float scale) {
    for (int y = 0; y < h; ++y) {
      const auto* row = pixels + size_t(h - 1 - y) * size_t(w) * 4;  // file rows top to bottom
      scene::Texel* out = level.texels.data() + size_t(y) * size_t(w);
      for (int x = 0; x < w; ++x, row += 4)
        out[x] = {to_linear(row[0]), to_linear(row[1]), to_linear(row[2]), float(row[3]) * scale};
    }
  };
  if (stbi_is_16_bit_from_memory(data, len)) {
    stbi_us* px = stbi_load_16_from_memory(data, len, &w, &h, &n, 4);
    if (!px) return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
    constexpr float k = 1.0f / 65535.0f;
    store(
        px, [&](stbi_us v) { return srgb ? linear_from_srgb(v * k) : v * k; }, k);
    stbi_image_free(px);
  } else {
    stbi_uc* px = stbi_load_from_memory(data, len, &w, &h, &n, 4);
    if (!px) return Error{name, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
    std::array<float, 256> table;
    for (int i = 0; i < 256; ++i)
      table[size_t(i)] = srgb ? linear_from_srgb(i / 255.0f) : i / 255.0f;
    store(
        px, [&](stbi_uc v) { return table[v]; }, 1.0f / 255.0f);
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
                                                int expected_width, int expected_height) {
  try {
    return decode(data, size, name, srgb, expected_width, expected_height);
  } catch (const std::exception& e) {  // allocation failure
    return Error{name, 0, std::string("cannot load image: ") + e.what()};
  }
}

Result<scene::Texture> load_texture(const std::string& path, bool srgb) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{path, 0, "cannot open texture (missing or not a file)"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, "cannot open texture"};
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) return Error{path, 0, "cannot read texture"};
  return load_texture_from_memory(bytes.data(), bytes.size(), path, srgb);
}

scene::Texture missing_texture(const std::string& name) {
  scene::Texture t;
  t.name = name;
  t.levels.push_back(scene::MipLevel{1, 1, {scene::Texel{1, 0, 1, 1}}});
  return t;
}

}  // namespace candela::io
