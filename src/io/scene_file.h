// The JSON scene file (docs/scene-format.md) in, a Scene out. Mesh paths are relative to the
// scene file. Every error names the file, the line where there is one (JSON syntax errors) or
// the JSON path of the bad value (e.g. "nodes[2].transform.scale"), and what is wrong.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

struct LoadStats {
  size_t meshes_loaded = 0;
  size_t triangles_loaded = 0;
  // Faces dropped, in total and by reason (OBJ faces, glTF triangles).
  size_t faces_dropped = 0;
  size_t faces_bad_index = 0;          // an index of 0, out of range or not a number
  size_t faces_too_few_corners = 0;    // fewer than 3 corners (a partial triangle)
  size_t faces_too_many_corners = 0;   // more than 255 corners (OBJ)
  size_t faces_self_intersecting = 0;  // OBJ polygons crossing themselves (io/obj_polygon.h)
  size_t points_lines_dropped = 0;     // point and line elements and primitives, not drawn
  size_t polygons_triangulated = 0;
  // The scene graph expanded (counted before it is, so that a graph which would explode is
  // refused instead): instances and the triangles they draw.
  uint64_t instances = 0;
  uint64_t instanced_triangles = 0;
  uint64_t memory_bytes = 0;          // the memory budget charged by the load
  std::vector<std::string> warnings;  // e.g. a missing MTL file, unknown keys
};

// How files are loaded; the defaults are what load_scene_file(path, stats) does.
struct LoadOptions {
  // glTF: the camera to view from, by name or by index into the file's cameras array ("": the
  // first camera a node uses; the file has none: a camera framing the scene).
  std::string camera;
  // Files a scene, model or document refers to (a JSON scene's meshes and maps, OBJ mtllib and
  // map_Kd, glTF buffers and images) must lie in the referring file's folder unless set
  // (io/file_access.h).
  bool allow_outside_paths = false;
  // A model file that draws nothing, or that drops faces, is an error instead of a warning.
  bool strict = false;
  // File size, memory, instance and triangle limits (core/limits.h, docs/limits.md).
  Limits limits;
  // Called now and then during a load (which file, what stage, done of total units of that
  // stage); returning false cancels the load, which then fails with "load cancelled".
  std::function<bool(const std::string& file, const char* stage, uint64_t done, uint64_t total)>
      progress;
};

// Calls options.progress, if any; the Error when it asks to cancel.
Status report_progress(const LoadOptions& options, const std::string& file, const char* stage,
                       uint64_t done, uint64_t total);

// Loads a scene by extension: .json (the scene format), .gltf / .glb (glTF 2.0, io/gltf.h) or
// .obj (one model in a default scene framed by frame_scene_default), within options.limits.
Result<scene::Scene> load_scene_file(const std::string& path, LoadStats* stats = nullptr);
Result<scene::Scene> load_scene_file(const std::string& path, const LoadOptions& options,
                                     LoadStats* stats = nullptr);
// `source` names the text in errors; relative mesh paths resolve against base_dir. budget: the
// load's (null: a fresh one from options.limits).
Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, LoadStats* stats = nullptr);
Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, const LoadOptions& options,
                                      LoadStats* stats = nullptr, Budget* budget = nullptr);

}  // namespace candela::io
