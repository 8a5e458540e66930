// 16-bit grey PNG: width * height values (rows top to bottom) in, a PNG file out (PNG spec,
// ISO/IEC 15948: signature, IHDR with bit depth 16 and colour type 0, one zlib-compressed IDAT
// of rows each led by filter byte 0 with big-endian samples, IEND; every chunk's CRC-32 from
// zlib). stb_image_write only writes 8-bit, hence this writer. Written atomically
// (io/atomic_write.h).
#include <zlib.h>

#include "core/fixed.h"
#include "io/atomic_write.h"
#include "io/exr_file.h"

namespace candela::io {
namespace {

void put32(std::vector<unsigned char>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

void chunk(std::vector<unsigned char>& out, const char* type,
           const std::vector<unsigned char>& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put32(out, static_cast<uint32_t>(crc));
}

}  // namespace

Status write_png16(const std::string& path, int width, int height,
                   const std::vector<uint16_t>& values) {
  if (width <= 0 || height <= 0 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{
        path, 0,
        "cannot write a " + std::to_string(width) + "x" + std::to_string(height) + " image"};
  const size_t w = size_t(width), h = size_t(height);
  if (values.size() != w * h) return Error{path, 0, "value count does not match width * height"};
  std::vector<unsigned char> raw;
  raw.reserve(h * (1 + 2 * w));
  for (size_t y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    for (size_t x = 0; x < w; ++x) {
      const uint16_t v = values[y * w + x];
      raw.push_back(static_cast<unsigned char>(v >> 8));
      raw.push_back(static_cast<unsigned char>(v & 0xff));
    }
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    return Error{path, 0, "cannot compress PNG data"};
  packed.resize(packed_size);
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  put32(ihdr, uint32_t(width));
  put32(ihdr, uint32_t(height));
  ihdr.insert(ihdr.end(),
              {16, 0, 0, 0, 0});  // bit depth, colour type grey, deflate, filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", packed);
  chunk(png, "IEND", {});
  return write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), "PNG");
}

}  // namespace candela::io
