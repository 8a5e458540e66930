// The built-in demo scene (what `candela render` draws with no scene file), made only of
// built-in shapes. examples/demo.json describes the same scene as a file.
#pragma once
#include "scene/scene.h"

namespace candela::scene {

Scene make_demo_scene();

}  // namespace candela::scene
