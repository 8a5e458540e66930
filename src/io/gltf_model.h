// A glTF 2.0 file in (.gltf with external or base64 buffers, .glb), the parsed and checked
// tinygltf::Model out, for the glTF importer (io/gltf.cpp builds the scene from it); not a
// public interface of io/.
#pragma once
#include <tiny_gltf.h>

#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "io/scene_file.h"

namespace candela::io::gltf_detail {

// Errors name the file: unreadable, schema type errors (gltf_schema.h), a required extension we
// do not implement, tinygltf's parse errors, URIs refused as outside the file's folder, buffers
// and images that are special files or over a limit. Unsupported extensions in extensionsUsed
// are warnings in stats.
// The file's bytes, its two JSON trees and its buffers are charged to the budget.
Result<tinygltf::Model> load_gltf_model(const std::string& path, const LoadOptions& options,
                                        LoadStats& stats, Budget& budget);

}  // namespace candela::io::gltf_detail
