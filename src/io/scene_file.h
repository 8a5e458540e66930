// The JSON scene file (docs/scene-format.md) in, a Scene out. Mesh paths are relative to the
// scene file. Every error names the file, the line where there is one (JSON syntax errors) or
// the JSON path of the bad value (e.g. "nodes[2].transform.scale"), and what is wrong.
#pragma once
#include <string>

#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

struct LoadStats {
  size_t meshes_loaded = 0;
  size_t triangles_loaded = 0;
  size_t faces_dropped = 0;      // faces with out-of-range or zero indices
  size_t polygons_triangulated = 0;
  std::vector<std::string> warnings;  // e.g. a missing MTL file, unknown keys
};

Result<scene::Scene> load_scene_file(const std::string& path, LoadStats* stats = nullptr);
// `source` names the text in errors; relative mesh paths resolve against base_dir.
Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, LoadStats* stats = nullptr);

}  // namespace candela::io
