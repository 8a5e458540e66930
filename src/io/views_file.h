// A views file (docs/scene-format.md, "Views"): a list of cameras rendered from one loaded
// scene, {"views": [camera, camera, ...]} where each camera is written as the scene file's
// "camera" object (look-at or OpenCV). Read by the checked reader (io/file_access.h); a NUL
// byte refuses it. Errors name the file and the view's index; unknown (misspelt) keys are
// warnings naming the view and the key ("views[1].eey: unknown key ignored").
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

Result<std::vector<scene::Camera>> load_views_file(const std::string& path,
                                                   const Limits& limits = {},
                                                   std::vector<std::string>* warnings = nullptr);

}  // namespace candela::io
