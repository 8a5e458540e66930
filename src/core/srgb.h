// Colour encoding at the output: linear values to sRGB (IEC 61966-2-1) and back.
#pragma once
#include <array>
#include <cstdint>

namespace candela {

float srgb_from_linear(float v);  // exact transfer function, v clamped to [0, 1]
float linear_from_srgb(float v);
// Linear value to the nearest 8-bit sRGB code (rounded in the encoded domain, as the exact
// formula would be), through a table: the same answer as round(255 * srgb_from_linear(v)).
uint8_t srgb8_from_linear(float v);
// The linear value of every 8-bit sRGB code k, linear_from_srgb(k / 255.0f): how 8-bit colour
// textures decode at lookup (scene/texture.h). Built on first use, immutable.
const std::array<float, 256>& linear_from_srgb8_table();

}  // namespace candela
