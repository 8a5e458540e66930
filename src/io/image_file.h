// Writing images to disk (PNG through stb_image_write). The only place that encodes files.
#pragma once
#include <string>

#include "core/image.h"
#include "core/result.h"

namespace candela::io {

// Writes an 8-bit PNG. Errors name the file (unwritable folder, bad size).
Result<bool> write_png(const std::string& path, const Image8& image);

}  // namespace candela::io
