// PNG writing: an Image8 (rows top to bottom, 1, 3 or 4 channels) in, a file on disk out,
// through stb_image_write (its implementation lives in libstb). The image is checked first so
// stb never reads past the pixel buffer; a failed write is an Error naming the path.
#include "io/image_file.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

#include "core/fixed.h"

namespace candela::io {

Status write_png(const std::string& path, const Image8& image) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageSize ||
      image.height > kMaxImageSize)
    return Error{path, 0,
                 "cannot write a " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " image"};
  if (image.channels != 1 && image.channels != 3 && image.channels != 4)
    return Error{path, 0, "unsupported channel count " + std::to_string(image.channels)};
  const size_t stride = static_cast<size_t>(image.width) * image.channels;
  if (image.pixels.size() != stride * image.height)
    return Error{path, 0, "pixel buffer size does not match width * height * channels"};
  const int ok = stbi_write_png(path.c_str(), image.width, image.height, image.channels,
                                image.pixels.data(), static_cast<int>(stride));
  if (!ok) return Error{path, 0, "cannot write PNG (unwritable folder or disk full?)"};
  return {};
}

Status write_jpeg(const std::string& path, const Image8& image, int quality) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageSize ||
      image.height > kMaxImageSize)
    return Error{path, 0,
                 "cannot write a " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " image"};
  if (image.channels != 1 && image.channels != 3)
    return Error{path, 0,
                 "JPEG holds grey or RGB, not " + std::to_string(image.channels) + " channels"};
  if (quality < 1 || quality > 100) return Error{path, 0, "JPEG quality must be 1 to 100"};
  if (image.pixels.size() != size_t(image.width) * image.height * image.channels)
    return Error{path, 0, "pixel buffer size does not match width * height * channels"};
  if (!stbi_write_jpg(path.c_str(), image.width, image.height, image.channels, image.pixels.data(),
                      quality))
    return Error{path, 0, "cannot write JPEG (unwritable folder or disk full?)"};
  return {};
}

Result<Image8> read_png(const std::string& path, int channels) {
  if (channels != 0 && channels != 1 && channels != 3 && channels != 4)
    return Error{path, 0, "unsupported channel count " + std::to_string(channels)};
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n))
    return Error{path, 0, std::string("cannot read image: ") + stbi_failure_reason()};
  if (w <= 0 || h <= 0 || w > kMaxImageSize || h > kMaxImageSize)
    return Error{path, 0,
                 "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range"};
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, channels);
  if (!data) return Error{path, 0, std::string("cannot decode image: ") + stbi_failure_reason()};
  if (channels == 0) channels = n;
  Image8 img{w, h, channels, std::vector<uint8_t>(size_t(w) * h * channels)};
  std::memcpy(img.pixels.data(), data, img.pixels.size());
  stbi_image_free(data);
  return img;
}

}  // namespace candela::io
