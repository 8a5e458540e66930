// Display transform for HDR radiance: in linear scene-referred colour, out display-referred
// linear colour in [0, 1]: exposure (times 2^EV), then a tone curve: clamp; Reinhard's global
// operator on luminance (Reinhard et al. 2002, "Photographic tone reproduction for digital
// images": L / (1 + L), hue kept); or a filmic curve (Narkowicz 2015, "ACES filmic tone mapping
// curve", a fit of the ACES RRT+ODT). sRGB encoding follows (core/srgb.h).
#pragma once
#include <string>

#include "core/vec.h"

namespace candela::color {

enum class ToneCurve : uint8_t { Clamp, Reinhard, Filmic };

Color tone_map(Color c, ToneCurve curve, float exposure_ev);

// "clamp"/"none", "reinhard", "filmic"; false for anything else.
bool parse_tone_curve(const std::string& name, ToneCurve& out);

}  // namespace candela::color
