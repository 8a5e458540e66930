// A glTF 2.0 file in (.gltf with external or base64 buffers, .glb), the parsed and checked
// tinygltf::Model out, for the glTF importer (io/gltf.cpp builds the scene from it); not a
// public interface of io/.
#pragma once
#include <tiny_gltf.h>

#include <string>

#include "core/result.h"
#include "io/scene_file.h"

namespace candela::io::gltf_detail {

// Errors name the file: unreadable, schema type errors (gltf_schema.h), a required extension we
// do not implement, tinygltf's parse errors, URIs refused as outside the file's folder.
// Unsupported extensions in extensionsUsed and refused URIs are warnings in stats.
Result<tinygltf::Model> load_gltf_model(const std::string& path, const LoadOptions& options,
                                        LoadStats& stats);

}  // namespace candela::io::gltf_detail
