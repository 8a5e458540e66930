// The metal-roughness to Phong mapping (see metal_roughness.h).
#include "shading/metal_roughness.h"

#include <algorithm>

namespace candela::shading {

SpecularTerms metal_roughness_specular(Color base, float metallic, float roughness) {
  SpecularTerms t;
  const Color f0 = lerp(Color{0.04f, 0.04f, 0.04f}, base, metallic);
  const float f0_max = std::max({f0.x, f0.y, f0.z});
  t.specular_color = f0_max > 0 ? f0 / f0_max : Color{1, 1, 1};
  // roughness 0 would give an infinite exponent: alpha floors at 1e-3 (shininess then clamps).
  const float alpha = std::max(roughness * roughness, 1e-3f);
  t.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 4096.0f);
  // Our Phong lobe peaks at ks; the energy-normalised Blinn-Phong lobe peaks at
  // (n + 8) / (8 pi), far below 1 for rough surfaces: scale by it (at most 1), or a rough metal
  // gets a full-strength lobe as wide as its diffuse term and washes out.
  t.ks = f0_max * std::min(1.0f, (t.shininess + 8) / (8 * kPi));
  t.reflectivity = metallic * (1 - roughness);
  return t;
}

scene::PhongModel phong_model(const scene::Material& m) {
  if (const scene::PhongModel* p = m.phong()) return *p;
  if (const scene::ToonModel* t = m.toon()) {  // its smooth twin, for the GI renderers
    scene::PhongModel p;
    p.ka = t->ka, p.kd = t->kd, p.ks = t->ks, p.shininess = t->shininess, p.blinn = true;
    p.specular_color = t->specular_color;
    return p;
  }
  const scene::MetalRoughnessModel& mr = *m.metal_roughness();
  const SpecularTerms spec = metal_roughness_specular(m.color, mr.metallic, mr.roughness);
  scene::PhongModel p;
  p.ka = 1, p.kd = 1, p.blinn = true;
  p.specular_color = spec.specular_color;
  p.ks = spec.ks;
  p.shininess = spec.shininess;
  p.reflectivity = spec.reflectivity;
  p.transparency = mr.transmission;
  p.ior = mr.ior;
  return p;
}

}  // namespace candela::shading
