// Colour-space conversions: in a colour in one space, out the same colour in another.
// RGB <-> HSV and HSL (Smith 1978, "Color gamut transform pairs"; hue in degrees [0, 360),
// saturation and value/lightness in [0, 1]); linear sRGB <-> CIE 1931 XYZ with the D65 matrices
// of IEC 61966-2-1 (sRGB), and XYZ <-> xyY (chromaticity and luminance).
#pragma once
#include "core/vec.h"

namespace candela::color {

struct Hsv {
  float h = 0, s = 0, v = 0;
};
struct Hsl {
  float h = 0, s = 0, l = 0;
};

Hsv hsv_from_rgb(Color rgb);
Color rgb_from_hsv(Hsv hsv);
Hsl hsl_from_rgb(Color rgb);
Color rgb_from_hsl(Hsl hsl);

Vec3 xyz_from_linear_srgb(Color rgb);  // Y = relative luminance, white (1,1,1) -> D65 (Y = 1)
Color linear_srgb_from_xyz(Vec3 xyz);
Vec3 xyy_from_xyz(Vec3 xyz);  // (x, y, Y); black maps to the D65 white point's xy
Vec3 xyz_from_xyy(Vec3 xyy);

// Relative luminance of linear sRGB (the Y row of the matrix).
inline float luminance(Color c) {
  return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

}  // namespace candela::color
