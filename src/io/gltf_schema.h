// The JSON of a glTF 2.0 file in, the first type error against the core schema out (and that
// of the extensions we read: KHR_texture_transform, KHR_lights_punctual,
// KHR_materials_transmission, KHR_materials_ior). libtinygltf reads leniently: a property of the
// wrong type is skipped and its default used, so a file whose `primitives` is an object or whose
// texture index is -1 would draw something other than what it says. This check runs first and
// refuses such a file, naming the JSON path ("meshes[0].primitives: expected an array, got an
// object"). Types, required properties and fixed array lengths are checked, and that every
// buffer view lies inside its buffer (tinygltf copies an image's view unchecked); other ranges
// of indices are the loader's (tinygltf and gltf_accessor) business.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace candela::io {

// nullopt when the document passes; otherwise the first error, path first.
std::optional<std::string> check_gltf_schema(const nlohmann::json& document);

}  // namespace candela::io
