// Toon shading (see toon.h): quantised diffuse, a flat specular band and a rim.
#include "shading/toon.h"

#include <algorithm>
#include <cmath>

namespace candela::shading {

Color toon(const scene::ToonModel& m, Color base, Vec3 p, Vec3 n, Vec3 v,
           std::span<const ShadingLight> lights, Color ambient) {
  Color result = ambient * base * m.ka;
  for (const ShadingLight& light : lights) {
    Vec3 l;
    float scale;
    if (!light_incidence(light, p, l, scale)) continue;
    const float n_dot_l = dot(n, l);
    if (n_dot_l <= 0) continue;
    Color c = base * (m.kd * toon_level(m, toon_band(m, n_dot_l * scale)));
    if (m.ks > 0) {
      const float s = std::max(0.0f, dot(n, normalize(l + v)));
      if (std::pow(s, m.shininess) >= m.specular_threshold) c += m.specular_color * m.ks;
    }
    result += c * light.radiance;
  }
  if (m.rim > 0 && 1 - dot(n, v) >= m.rim_threshold) result += m.specular_color * m.rim;
  return result;
}

}  // namespace candela::shading
