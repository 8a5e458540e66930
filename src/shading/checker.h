// The procedural 3D checker of a material (Material::checker_size > 0), shared by the ray
// tracer and the rasterizer so that both draw the same squares: cells of checker_size in the
// shape's object space alternate between color and checker_color by the parity of
// floor(x) + floor(y) + floor(z), taken as the exclusive or of each floor's parity so that no
// value (a huge coordinate, a tiny checker_size, infinity) overflows an integer: floats from 2^24
// up are even, and infinity and NaN count as even.
#pragma once
#include <cmath>

#include "scene/scene.h"

namespace candela::shading {

inline Color checker_color(const scene::Material& m, Vec3 p_object) {
  if (!(m.checker_size > 0)) return m.color;
  const Vec3 q = p_object / m.checker_size;
  const auto odd = [](float v) { return std::fabs(std::fmod(std::floor(v), 2.0f)) == 1.0f; };
  return (odd(q.x) != odd(q.y)) != odd(q.z) ? m.checker_color : m.color;
}

}  // namespace candela::shading
