// The environment: the radiance arriving along rays that leave the scene. In: the scene's uniform
// colour or its equirectangular map (scene::EnvironmentMap). Out: radiance by direction (bilinear
// between texel centres, wrapping in u, clamped in v), and importance sampling of directions by a
// piecewise-constant 2D distribution over luminance x sin(theta) (pbrt-v3 sections 13.6.7 and
// 14.2.4), with the solid-angle density p(w) = p(u, v) / (2 pi^2 sin theta). A uniform colour is
// sampled uniformly over the sphere (1 / 4 pi). The distribution's cell value is the largest
// luminance of the texel's 3x3 neighbourhood, so it is > 0 wherever the bilinear lookup can be.
#pragma once
#include <optional>

#include "light/distribution2d.h"
#include "scene/scene.h"

namespace candela::light {

struct Environment {
  Color uniform;  // used when there is no map
  bool has_map = false;
  int width = 0, height = 0;
  std::vector<Color> texels;  // already scaled by intensity, top row first
  float cos_rot = 1, sin_rot = 0;
  Distribution2D distribution;
  Color mean;  // radiance averaged over the sphere (solid-angle weighted)
};

Environment make_environment(Color uniform);
Environment make_environment(const scene::EnvironmentMap& map);

// Radiance arriving from direction w (unit, pointing away from the scene).
Color environment_radiance(const Environment& e, Vec3 w);

// A direction toward the environment with its solid-angle density; false where the density is 0.
struct EnvironmentSample {
  Vec3 wi;
  Color radiance;
  float pdf = 0;
};
bool sample_environment(const Environment& e, float u1, float u2, EnvironmentSample& out);
float environment_pdf(const Environment& e, Vec3 w);

// The map's (u, v) of a world direction and back (the rotation applied).
Vec2 environment_uv(const Environment& e, Vec3 w);
Vec3 environment_direction(const Environment& e, Vec2 uv);

}  // namespace candela::light
