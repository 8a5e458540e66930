// Float and integer array outputs for AOVs (depth, normals, ids, masks): multi-layer float
// OpenEXR (tinyexr), NumPy .npy arrays, and 16-bit grey PNG. Images are row-major with rows top
// to bottom, as image files store them (the framebuffer's bottom-to-top rows are flipped by the
// caller). Errors name the file.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace candela::io {

// One channel of an EXR: a full "layer.channel" name (e.g. "depth.Z", "normal.X", "R") and
// width * height values.
struct ExrChannel {
  std::string name;
  std::vector<float> values;
};

// Writes one single-part scanline EXR, 32-bit float channels, ZIP compression. Channels are
// stored sorted by name (as OpenEXR requires); names must be unique, 1..255 bytes.
Status write_exr(const std::string& path, int width, int height,
                 const std::vector<ExrChannel>& channels);

// NumPy .npy format 1.0, little-endian, C order, with the given shape (e.g. {height, width, 3});
// the product of the shape must equal the number of values.
Status write_npy(const std::string& path, const std::vector<float>& values,
                 const std::vector<size_t>& shape);
Status write_npy(const std::string& path, const std::vector<uint32_t>& values,
                 const std::vector<size_t>& shape);
Status write_npy(const std::string& path, const std::vector<uint16_t>& values,
                 const std::vector<size_t>& shape);

// 16-bit greyscale PNG (colour type 0, bit depth 16; zlib, with CRCs) of width * height values.
Status write_png16(const std::string& path, int width, int height,
                   const std::vector<uint16_t>& values);

}  // namespace candela::io
