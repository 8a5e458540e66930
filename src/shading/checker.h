// The procedural 3D checker of a material (Material::checker_size > 0), shared by the ray
// tracer and the rasterizer so that both draw the same squares: cells of checker_size in the
// shape's object space alternate between color and checker_color by the parity of
// floor(x) + floor(y) + floor(z).
#pragma once
#include <cmath>

#include "scene/scene.h"

namespace candela::shading {

inline Color checker_color(const scene::Material& m, Vec3 p_object) {
  if (!(m.checker_size > 0)) return m.color;
  const Vec3 q = p_object / m.checker_size;
  const long parity = static_cast<long>(std::floor(q.x)) + static_cast<long>(std::floor(q.y)) +
                      static_cast<long>(std::floor(q.z));
  return (parity & 1) ? m.checker_color : m.color;
}

}  // namespace candela::shading
