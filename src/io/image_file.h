// Reading and writing images (PNG through stb_image and stb_image_write). The only place that
// decodes or encodes image files.
#pragma once
#include <string>

#include "core/image.h"
#include "core/result.h"

namespace candela::io {

// Reads an 8-bit PNG (or any format stb_image decodes) with `channels` channels (1, 3 or 4;
// 0: as stored). Errors name the file (missing, truncated, not an image, too large).
Result<Image8> read_png(const std::string& path, int channels = 0);

// Writes an 8-bit PNG. Errors name the file (unwritable folder, bad size).
Status write_png(const std::string& path, const Image8& image);
// Writes a baseline JPEG (grey or RGB) at quality 1..100. Errors as write_png.
Status write_jpeg(const std::string& path, const Image8& image, int quality = 95);

}  // namespace candela::io
