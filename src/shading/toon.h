// Toon (cel) shading, shared by the rasterizer and Whitted: scene::ToonModel's quantised
// lighting (the formula is in scene/scene.h). Each light's diffuse intensity N.L times its
// attenuation is looked up in the band thresholds, so a surface under one directional light
// takes exactly `bands` values, and the boundaries lie exactly where N.L crosses a threshold.
// Vectors in one space of the caller's choosing, unit length, as for shading::phong.
#pragma once
#include <span>

#include "scene/scene.h"
#include "shading/phong.h"

namespace candela::shading {

// Where band k (1 .. bands - 1) begins on N.L: the explicit threshold or k / bands.
inline float toon_threshold(const scene::ToonModel& m, int k) {
  return m.explicit_thresholds ? m.thresholds[static_cast<size_t>(k - 1)]
                               : static_cast<float>(k) / static_cast<float>(m.bands);
}

// The band N.L falls in (0 .. bands - 1): the number of thresholds it reaches.
inline int toon_band(const scene::ToonModel& m, float n_dot_l) {
  int band = 0;
  while (band + 1 < m.bands && n_dot_l >= toon_threshold(m, band + 1)) ++band;
  return band;
}

// Band k's diffuse level, k / (bands - 1): black to full light.
inline float toon_level(const scene::ToonModel& m, int band) {
  return static_cast<float>(band) / static_cast<float>(m.bands - 1);
}

// Radiance leaving p (normal n, unit direction v toward the eye) of a surface of colour base.
Color toon(const scene::ToonModel& m, Color base, Vec3 p, Vec3 n, Vec3 v,
           std::span<const ShadingLight> lights, Color ambient);

}  // namespace candela::shading
