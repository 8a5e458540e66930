// A views file (docs/scene-format.md, "Views"): a list of cameras rendered from one loaded
// scene, {"views": [camera, camera, ...]} where each camera is written as the scene file's
// "camera" object (look-at or OpenCV). Errors name the file and the view's index.
#pragma once
#include <string>
#include <vector>

#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

Result<std::vector<scene::Camera>> load_views_file(const std::string& path);

}  // namespace candela::io
