// glTF 2.0 (.gltf + .bin, .glb, embedded base64; through libtinygltf) into the scene model.
// The mapping (docs/scene-format.md, "glTF"): the node hierarchy becomes scene nodes (matrix or
// TRS), each mesh primitive a scene Mesh on its own node, triangles / strips / fans as indexed
// triangles (lines and points are skipped and counted in a warning), the metal-roughness
// material mapped onto the Phong material, cameras and KHR_lights_punctual into the scene's
// camera and lights. uv: glTF's v runs down from the top of the image; it is flipped on import
// (v' = 1 - v) to the v-up convention of shading/texture.h, and KHR_texture_transform is
// converted to match. Errors name the file.
#pragma once
#include <string>

#include "core/result.h"
#include "io/scene_file.h"
#include "scene/frame_scene.h"
#include "scene/scene.h"

namespace candela::io {

// Loads a whole glTF file as a scene: its default scene's nodes under one root node named
// after the file, the camera chosen by options.camera, its lights. A file without a camera
// gets frame_scene_default's camera (and its light when the file has no lights either).
// budget: the load's (null: a fresh one from options.limits).
Result<scene::Scene> load_gltf(const std::string& path, const LoadOptions& options = {},
                               LoadStats* stats = nullptr, Budget* budget = nullptr);

// Appends the glTF's meshes, materials, textures and nodes to `scene` (for a scene file that
// references a .gltf / .glb as a mesh) and returns a new node (not yet a root or a child) whose
// children are the file's scene roots. Its cameras and lights are ignored.
// `material_override`, when not kNone, replaces the file's materials.
Result<scene::NodeId> add_gltf(scene::Scene& scene, const std::string& path,
                               scene::MaterialId material_override, const LoadOptions& options = {},
                               LoadStats* stats = nullptr, Budget* budget = nullptr);

}  // namespace candela::io
