// Helpers shared by the trace tests.
#include <string>

#include "io/obj.h"
#include "scene/scene.h"

bool load_obj_for_test(candela::scene::Scene& sc, const std::string& path) {
  auto r = candela::io::add_obj(sc, path, candela::scene::kNone, nullptr);
  return r.ok() && !sc.meshes.empty();
}
