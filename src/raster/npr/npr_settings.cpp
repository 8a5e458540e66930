// The ranges of the non-photorealistic settings (npr_settings.h).
#include "raster/npr/npr_settings.h"

#include <cmath>
#include <string>

namespace candela::raster::npr {

Status check(const NprSettings& s) {
  const auto bad = [](const std::string& what) { return Error{"", 0, "npr: " + what}; };
  if (s.toon_bands != 0 && (s.toon_bands < kMinToonBands || s.toon_bands > kMaxToonBandsOption))
    return bad("toon bands must be 2 to 16, got " + std::to_string(s.toon_bands));
  if (s.line_width < 1 || s.line_width > kMaxLineWidth)
    return bad("line width must be 1 to 16 pixels, got " + std::to_string(s.line_width));
  if (!(s.crease_angle_deg > 0 && s.crease_angle_deg < 180))
    return bad("crease angle must lie strictly between 0 and 180 degrees, got " +
               std::to_string(s.crease_angle_deg));
  if (!(s.depth_threshold > 0 && std::isfinite(s.depth_threshold)))
    return bad("depth threshold must be positive and finite");
  if (!(s.hatch_scale >= 0.25f && s.hatch_scale <= 16))
    return bad("hatch scale must be 0.25 to 16 pixels per texel, got " +
               std::to_string(s.hatch_scale));
  for (float c : {s.line_color.x, s.line_color.y, s.line_color.z})
    if (!(c >= 0 && std::isfinite(c))) return bad("line colour must be finite and not negative");
  return {};
}

}  // namespace candela::raster::npr
