// glTF mesh primitives into scene Meshes, for the glTF importer (io/gltf.cpp); not a public
// interface of io/.
#pragma once
#include <tiny_gltf.h>

#include <optional>
#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io::gltf_detail {

// Counts of what was skipped, reported once per file as warnings.
struct PrimitiveCounts {
  size_t lines_points = 0;  // primitives of mode POINTS, LINES, LINE_LOOP, LINE_STRIP
  size_t no_position = 0;
  size_t morph_targets = 0;
  size_t non_finite = 0;  // primitives with non-finite positions (kept; the pipeline drops them)
};

// One primitive as an indexed triangle mesh, or nothing when it is skipped (counted). A
// primitive whose data is wrong (accessor out of bounds, wrong type, index out of range,
// attribute counts that differ from POSITION's) is an error; `what` names it. The accessors and
// the mesh are charged to the budget before they are allocated.
Result<std::optional<scene::Mesh>> convert_primitive(const tinygltf::Model& model,
                                                     const tinygltf::Primitive& prim,
                                                     const std::string& what, LoadStats& stats,
                                                     PrimitiveCounts& counts, Budget& budget);

}  // namespace candela::io::gltf_detail
