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
  size_t faces_dropped = 0;  // faces with out-of-range or zero indices
  size_t polygons_triangulated = 0;
  std::vector<std::string> warnings;  // e.g. a missing MTL file, unknown keys
};

// How files are loaded; the defaults are what load_scene_file(path, stats) does.
struct LoadOptions {
  // glTF: the camera to view from, by name or by index into the file's cameras array ("": the
  // first camera a node uses; the file has none: a camera framing the scene).
  std::string camera;
  // Buffer and image URIs (glTF) that resolve outside the file's folder are refused unless set.
  bool allow_outside_paths = false;
};

// Loads a scene by extension: .json (the scene format), .gltf / .glb (glTF 2.0, io/gltf.h) or
// .obj (one model in a default scene framed by frame_scene_default).
Result<scene::Scene> load_scene_file(const std::string& path, LoadStats* stats = nullptr);
Result<scene::Scene> load_scene_file(const std::string& path, const LoadOptions& options,
                                     LoadStats* stats = nullptr);
// `source` names the text in errors; relative mesh paths resolve against base_dir.
Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, LoadStats* stats = nullptr);

}  // namespace candela::io
