// Exposure and tone curves (see tone_map.h).
#include "color/tone_map.h"

#include <algorithm>
#include <cmath>

#include "color/color_space.h"

namespace candela::color {
namespace {

float clamp01(float v) {
  return std::clamp(v, 0.0f, 1.0f);
}
float aces(float x) {
  return clamp01((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f));
}

}  // namespace

Color tone_map(Color c, ToneCurve curve, float exposure_ev) {
  c = c * std::exp2(exposure_ev);
  c = {std::max(0.0f, c.x), std::max(0.0f, c.y), std::max(0.0f, c.z)};
  switch (curve) {
    case ToneCurve::Clamp:
      return {clamp01(c.x), clamp01(c.y), clamp01(c.z)};
    case ToneCurve::Reinhard: {
      const float l = luminance(c);
      if (!(l > 0)) return {};
      const Color d = c * (1 / (1 + l));
      return {clamp01(d.x), clamp01(d.y), clamp01(d.z)};
    }
    case ToneCurve::Filmic:
      return {aces(c.x), aces(c.y), aces(c.z)};
  }
  return c;
}

bool parse_tone_curve(const std::string& name, ToneCurve& out) {
  if (name == "clamp" || name == "none")
    out = ToneCurve::Clamp;
  else if (name == "reinhard")
    out = ToneCurve::Reinhard;
  else if (name == "filmic")
    out = ToneCurve::Filmic;
  else
    return false;
  return true;
}

}  // namespace candela::color
