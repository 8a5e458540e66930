// What a candela::Scene holds (candela/scene.h): the internal scene model and what loading it
// reported. Shared between copies of a Scene until one of them changes (copy-on-write).
#pragma once
#include <candela/scene.h>

#include <string>
#include <vector>

#include "scene/scene.h"

namespace candela {

struct Scene::Impl {
  scene::Scene scene;
  std::vector<std::string> warnings;  // from loading
  size_t faces_dropped = 0;
};

}  // namespace candela
