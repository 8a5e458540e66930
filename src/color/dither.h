// Quantisation of encoded (e.g. sRGB) values in [0, 1] to 8 bits: in width x height x channels
// floats (row-major, top row first), out bytes. Round: nearest code (banding on gradients).
// Ordered: Bayer's 8x8 threshold matrix (Bayer 1973) added before truncation, so each pixel's
// expected code equals 255 v. Floyd-Steinberg error diffusion (Floyd and Steinberg 1976,
// weights 7, 3, 5, 1 / 16, left to right): each region's mean is kept to within a code.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace candela::color {

enum class Dither : uint8_t { Round, Ordered, FloydSteinberg };

std::vector<uint8_t> quantize8(const std::vector<float>& values, int width, int height,
                               int channels, Dither dither);

// "none"/"round", "ordered"/"bayer", "floyd-steinberg"/"fs"; false for anything else.
bool parse_dither(const std::string& name, Dither& out);

}  // namespace candela::color
