// Wavefront OBJ/MTL (tinyobjloader) into the scene model. Polygons are triangulated, faces with
// out-of-range indices are dropped and counted, missing normals are computed by area-weighted
// averaging, and each MTL material becomes a scene Material (Kd -> color, Ka -> ka, Ks -> ks,
// Ns -> shininess). One Mesh per material used, so a model becomes one node per material.
#pragma once
#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io {

// Appends the OBJ's meshes and materials to `scene` and returns a new node (not yet a root or
// a child of anything) whose children draw them. `material_override`, when not kNone, replaces
// the MTL materials. budget: the load's (null: a fresh one from options.limits).
Result<scene::NodeId> add_obj(scene::Scene& scene, const std::string& path,
                              scene::MaterialId material_override, const LoadOptions& options,
                              LoadStats* stats = nullptr, Budget* budget = nullptr);
// With the default options.
Result<scene::NodeId> add_obj(scene::Scene& scene, const std::string& path,
                              scene::MaterialId material_override, LoadStats* stats = nullptr);

}  // namespace candela::io
