// Axis-aligned boxes and bounding spheres, in whatever space their owner names.
#pragma once
#include <limits>

#include "core/vec.h"

namespace candela {

struct Bounds3 {
  Vec3 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
          std::numeric_limits<float>::infinity()};
  Vec3 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(Vec3 p) {
    lo = min(lo, p);
    hi = max(hi, p);
  }
  Vec3 center() const { return (lo + hi) * 0.5f; }
  Vec3 diagonal() const { return hi - lo; }
};

struct Sphere {
  Vec3 center;
  float radius = 0;
};

// The sphere around the box's centre through its corners (empty box: radius 0 at the origin).
inline Sphere bounding_sphere(const Bounds3& b) {
  if (b.empty()) return {};
  return {b.center(), 0.5f * length(b.diagonal())};
}

}  // namespace candela
