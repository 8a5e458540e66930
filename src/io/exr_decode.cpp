// OpenEXR environment maps (see exr_decode.h). tinyexr (a shared library; no
// TINYEXR_IMPLEMENTATION here) parses the version and header, then decodes the image into one
// float plane per channel (HALF channels are requested as FLOAT). The header is freed by a guard
// whatever happens, also when its parse failed half-way (LoadEXR's callers that return on a
// failed header parse leak its channel list); the image by a guard once it is decoded.
#include "io/exr_decode.h"

#include <tinyexr.h>

#include <cstdint>
#include <cstring>

namespace candela::io {
namespace {

struct HeaderGuard {
  EXRHeader h;
  HeaderGuard() { InitEXRHeader(&h); }
  ~HeaderGuard() { FreeEXRHeader(&h); }
};
// The image is ours to free only once decoded: on a failed decode tinyexr frees what it
// allocated itself but leaves the pointers set, so freeing again would be a double free. It
// frees each channel's plane only up to the image's num_channels, which it sets only after a
// successful decode of a scanline image: decode() sets it beforehand, or a failed decode leaks
// every plane (found by fuzz_exr).
struct ImageGuard {
  EXRImage im;
  bool decoded = false;
  ImageGuard() { InitEXRImage(&im); }
  ~ImageGuard() {
    if (decoded) FreeEXRImage(&im);
  }
};

std::string take_error(const char* err, const char* fallback) {
  std::string msg = err ? err : fallback;
  if (err) FreeEXRErrorMessage(err);
  return msg;
}

float sample(const unsigned char* plane, int type, size_t i) {
  if (type == TINYEXR_PIXELTYPE_UINT) {
    uint32_t v;
    std::memcpy(&v, plane + 4 * i, 4);
    return float(v);
  }
  float v;
  std::memcpy(&v, plane + 4 * i, 4);
  return v;
}

}  // namespace

bool is_openexr(std::string_view bytes) {
  return bytes.size() >= 4 && static_cast<unsigned char>(bytes[0]) == 0x76 &&
         static_cast<unsigned char>(bytes[1]) == 0x2f &&
         static_cast<unsigned char>(bytes[2]) == 0x31 &&
         static_cast<unsigned char>(bytes[3]) == 0x01;
}

Result<HdrImage> decode_openexr(std::string_view bytes, const std::string& name, Budget& budget) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  EXRVersion version;
  if (ParseEXRVersionFromMemory(&version, data, bytes.size()) != TINYEXR_SUCCESS)
    return Error{name, 0, "not an OpenEXR file"};
  if (version.multipart || version.non_image)
    return Error{name, 0, "multi-part and deep OpenEXR files are not read"};
  HeaderGuard header;
  const char* err = nullptr;
  if (ParseEXRHeaderFromMemory(&header.h, &version, data, bytes.size(), &err) != TINYEXR_SUCCESS)
    return Error{name, 0, "bad OpenEXR header: " + take_error(err, "unknown error")};
  const EXRHeader& h = header.h;
  // int64: max - min + 1 of arbitrary ints overflows an int.
  const int64_t w = int64_t(h.data_window.max_x) - h.data_window.min_x + 1;
  const int64_t ht = int64_t(h.data_window.max_y) - h.data_window.min_y + 1;
  if (w < 1 || ht < 1 || w > kMaxEnvironmentWidth || ht > kMaxEnvironmentHeight)
    return Error{name, 0,
                 "the data window is " + std::to_string(w) + "x" + std::to_string(ht) +
                     " (at most " + std::to_string(kMaxEnvironmentWidth) + "x" +
                     std::to_string(kMaxEnvironmentHeight) + ")"};
  int idx[3] = {-1, -1, -1};
  std::string names;
  for (int c = 0; c < h.num_channels; ++c) {
    const std::string ch = h.channels[c].name;
    names += (c ? ", " : "") + ch;
    if (ch == "R") idx[0] = c;
    if (ch == "G") idx[1] = c;
    if (ch == "B") idx[2] = c;
  }
  if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0) {
    if (h.num_channels != 1)
      return Error{name, 0, "needs channels R, G and B or a single one; it has " + names};
    idx[0] = idx[1] = idx[2] = 0;
  }
  const uint64_t pixels = uint64_t(w) * uint64_t(ht);
  if (auto ok = budget.charge(pixels * (4 * uint64_t(h.num_channels) + sizeof(Color)), name,
                              "environment map (" + std::to_string(h.num_channels) + " channels)");
      !ok)
    return ok.error();
  for (int c = 0; c < h.num_channels; ++c)
    if (h.pixel_types[c] == TINYEXR_PIXELTYPE_HALF)
      header.h.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
  ImageGuard image;
  image.im.num_channels = h.num_channels;  // see ImageGuard
  if (LoadEXRImageFromMemory(&image.im, &header.h, data, bytes.size(), &err) != TINYEXR_SUCCESS)
    return Error{name, 0, "cannot decode OpenEXR image: " + take_error(err, "unknown error")};
  image.decoded = true;
  const EXRImage& im = image.im;
  if (im.width != w || im.height != ht || im.num_channels != h.num_channels)
    return Error{name, 0, "OpenEXR image does not match its header"};
  HdrImage out;
  out.width = int(w), out.height = int(ht);
  out.texels.assign(pixels, Color{0, 0, 0});
  const auto store = [&](unsigned char* const* planes, size_t src, size_t dst) {
    float v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = sample(planes[idx[k]], header.h.requested_pixel_types[idx[k]], src);
    out.texels[dst] = {v[0], v[1], v[2]};
  };
  if (!h.tiled) {
    if (!im.images) return Error{name, 0, "OpenEXR image has no pixels"};
    for (size_t i = 0; i < pixels; ++i) store(im.images, i, i);
    return out;
  }
  if (h.tile_size_x <= 0 || h.tile_size_y <= 0 || (im.num_tiles > 0 && !im.tiles))
    return Error{name, 0, "OpenEXR tiles are missing"};
  for (int t = 0; t < im.num_tiles; ++t) {
    const EXRTile& tile = im.tiles[t];
    for (int j = 0; j < tile.height; ++j)
      for (int i = 0; i < tile.width; ++i) {
        const int64_t x = int64_t(tile.offset_x) * h.tile_size_x + i;
        const int64_t y = int64_t(tile.offset_y) * h.tile_size_y + j;
        if (x < 0 || y < 0 || x >= w || y >= ht) continue;
        store(tile.images, size_t(j) * size_t(h.tile_size_x) + size_t(i),
              size_t(y) * size_t(w) + size_t(x));
      }
  }
  return out;
}

}  // namespace candela::io
