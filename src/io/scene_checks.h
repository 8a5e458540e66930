// The checks every scene load ends with, in one place, for every format (JSON scenes, OBJ,
// glTF): a loaded Scene (or one model file's part of it) in, a clear Error naming the file, or
// warnings and counts in LoadStats:
// - The size of the expanded scene graph, counted before anything expands it
//   (scene::count_instances): instances and the triangles they draw against Limits.
// - What a model file dropped, by reason; a model that draws nothing is a warning that says why
//   (an error with LoadOptions::strict, as is any dropped face).
// - The camera: a file's own camera must give finite matrices (scene::camera_matrices); the
//   automatic camera of a file without one must be able to frame the model's bounds, or the
//   error says that it could not and gives the bounds.
#pragma once
#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io {

// Fills stats.instances and stats.instanced_triangles; an Error when a limit is passed.
Status check_scene_size(const scene::Scene& scene, const std::string& path, const Limits& limits,
                        LoadStats& stats);

// Compares stats with `before` (taken when the model file began loading) and reports what the
// file dropped; an Error under strict when it dropped any face, or drew nothing at all.
Status report_model_drops(const std::string& path, const LoadStats& before, LoadStats& stats,
                          bool strict);

// scene::frame_scene_default for a file without a camera, then the camera's check; the error
// names the file, says that the automatic camera could not frame the model, and why.
Status frame_automatically(scene::Scene& scene, const std::string& path);

// The scene's camera for its image (the aspect of scene.image); the error names the file.
Status check_camera(const scene::Scene& scene, const std::string& path);

}  // namespace candela::io
