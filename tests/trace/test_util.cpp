// Helpers shared by the trace tests.
#include <random>
#include <string>

#include "io/obj.h"
#include "scene/scene.h"

bool load_obj_for_test(candela::scene::Scene& sc, const std::string& path) {
  auto r = candela::io::add_obj(sc, path, candela::scene::kNone, nullptr);
  return r.ok() && !sc.meshes.empty();
}

// A uniformly distributed unit vector (normalised Gaussian, rejecting near-zero draws).
candela::Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  for (;;) {
    const candela::Vec3 v{g(rng), g(rng), g(rng)};
    if (dot(v, v) > 1e-6f) return normalize(v);
  }
}
