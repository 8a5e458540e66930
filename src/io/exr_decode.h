// OpenEXR decoding for environment maps: the bytes of a file in, float RGB texels (rows top to
// bottom) out, through tinyexr's lower-level calls so that every allocation it makes is freed on
// every path (its LoadEXR leaks the image of a truncated file). Single-part scanline or tiled
// images; channels R, G and B (any pixel type, converted to float), or a single channel read as
// grey. The data window's size is checked against kMaxEnvironmentWidth x kMaxEnvironmentHeight
// and the budget before any pixel is decoded. Errors name the file.
#pragma once
#include <string>
#include <string_view>

#include "core/limits.h"
#include "core/result.h"
#include "io/radiance_hdr.h"

namespace candela::io {

// True when the bytes start with the OpenEXR magic number.
bool is_openexr(std::string_view bytes);

Result<HdrImage> decode_openexr(std::string_view bytes, const std::string& name, Budget& budget);

}  // namespace candela::io
