// The public scene types (candela/*.h) to the internal scene model (scene/scene.h) and back:
// the one file that knows both (convert.cpp), so a change of scene::Material (or of any internal
// type) is adapted here and nowhere else. Conversions from public values validate them and
// throw candela::Exception naming the problem.
#pragma once
#include <candela/camera.h>
#include <candela/light.h>
#include <candela/material.h>
#include <candela/mesh.h>
#include <candela/texture.h>

#include "scene/scene.h"
#include "scene/texture.h"

namespace candela::api {

// texture_count: how many textures the scene has (a slot naming another is an error).
scene::Material to_internal(const Material& material, size_t texture_count);
scene::Light to_internal(const Light& light);
scene::Mesh to_internal(const MeshArrays& mesh);
scene::Texture to_internal(const ImageData& image);
scene::EnvironmentMap to_environment(const ImageData& image, float intensity, float rotation_deg);
// Validated by scene::camera_matrices.
scene::Camera to_internal(const Camera& camera);

// aspect (width / height) gives an orthographic camera without its own window its window.
Camera to_public(const scene::Camera& camera, float aspect);

Mat4 to_internal(const Matrix4& m);
Matrix4 to_public(const Mat4& m);
inline Vec3 to_internal(Float3 v) {
  return {v[0], v[1], v[2]};
}
inline Float3 to_public(Vec3 v) {
  return {v.x, v.y, v.z};
}

}  // namespace candela::api
