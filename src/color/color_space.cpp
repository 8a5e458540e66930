// RGB/HSV/HSL and sRGB/XYZ/xyY conversions (see color_space.h).
#include "color/color_space.h"

#include <algorithm>
#include <cmath>

namespace candela::color {
namespace {

float hue_of(Color c, float mx, float delta) {
  if (delta <= 0) return 0;
  float h;
  if (mx == c.x)
    h = std::fmod((c.y - c.z) / delta, 6.0f);
  else if (mx == c.y)
    h = (c.z - c.x) / delta + 2;
  else
    h = (c.x - c.y) / delta + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

// The RGB of hue h with chroma c and the offset m added.
Color from_hue(float h, float c, float m) {
  const float hp = std::fmod(std::fmod(h, 360.0f) + 360.0f, 360.0f) / 60;
  const float x = c * (1 - std::fabs(std::fmod(hp, 2.0f) - 1));
  Color r;
  if (hp < 1)
    r = {c, x, 0};
  else if (hp < 2)
    r = {x, c, 0};
  else if (hp < 3)
    r = {0, c, x};
  else if (hp < 4)
    r = {0, x, c};
  else if (hp < 5)
    r = {x, 0, c};
  else
    r = {c, 0, x};
  return r + Color{m, m, m};
}

constexpr float kD65x = 0.3127f, kD65y = 0.3290f;

}  // namespace

Hsv hsv_from_rgb(Color c) {
  const float mx = std::max({c.x, c.y, c.z}), mn = std::min({c.x, c.y, c.z});
  const float d = mx - mn;
  return {hue_of(c, mx, d), mx > 0 ? d / mx : 0, mx};
}

Color rgb_from_hsv(Hsv h) {
  const float c = h.v * h.s;
  return from_hue(h.h, c, h.v - c);
}

Hsl hsl_from_rgb(Color c) {
  const float mx = std::max({c.x, c.y, c.z}), mn = std::min({c.x, c.y, c.z});
  const float d = mx - mn, l = (mx + mn) / 2;
  const float s = d <= 0 ? 0 : d / (1 - std::fabs(2 * l - 1));
  return {hue_of(c, mx, d), s, l};
}

Color rgb_from_hsl(Hsl h) {
  const float c = (1 - std::fabs(2 * h.l - 1)) * h.s;
  return from_hue(h.h, c, h.l - c / 2);
}

Vec3 xyz_from_linear_srgb(Color c) {
  return {0.4124f * c.x + 0.3576f * c.y + 0.1805f * c.z,
          0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z,
          0.0193f * c.x + 0.1192f * c.y + 0.9505f * c.z};
}

Color linear_srgb_from_xyz(Vec3 v) {
  return {3.2406f * v.x - 1.5372f * v.y - 0.4986f * v.z,
          -0.9689f * v.x + 1.8758f * v.y + 0.0415f * v.z,
          0.0557f * v.x - 0.2040f * v.y + 1.0570f * v.z};
}

Vec3 xyy_from_xyz(Vec3 v) {
  const float s = v.x + v.y + v.z;
  if (!(s > 0)) return {kD65x, kD65y, 0};
  return {v.x / s, v.y / s, v.y};
}

Vec3 xyz_from_xyy(Vec3 v) {
  if (!(v.y > 0)) return {0, 0, 0};
  return {v.x * v.z / v.y, v.z, (1 - v.x - v.y) * v.z / v.y};
}

}  // namespace candela::color
