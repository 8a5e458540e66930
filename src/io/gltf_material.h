// glTF materials and textures into scene Materials and Textures, for the glTF importer
// (io/gltf.cpp); not a public interface of io/.
#pragma once
#include <tiny_gltf.h>

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "core/limits.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io::gltf_detail {

// What converting one file's materials shares: decoded textures by (glTF texture, sRGB).
struct MaterialContext {
  const tinygltf::Model& model;
  scene::Scene& scene;
  LoadStats& stats;
  std::string path;  // the glTF file, for messages
  Budget& budget;
  std::map<std::pair<int, bool>, scene::TextureId> textures;
  // A texture refused by a limit (core/limits.h): unlike an undecodable one, which becomes a
  // magenta texture, it fails the load.
  std::optional<Error> limit_error;
};

// The metal-roughness material mapped onto the Phong material (the mapping is in
// gltf_material.cpp's header comment and docs/scene-format.md).
scene::Material convert_material(MaterialContext& ctx, const tinygltf::Material& m);

}  // namespace candela::io::gltf_detail
