// The JSON scene file's parser (docs/scene-format.md), shared by its section files; not a public
// interface of io/ (io/scene_file.h is). Each section has one file:
//   scene_json_values.cpp       typed values: numbers, vectors, colours, strings, keys
//   scene_json_camera.cpp       "image" and "camera" (look-at and OpenCV)
//   scene_json_lights.cpp       "lights"
//   scene_json_materials.cpp    "materials"
//   scene_json_shapes.cpp       built-in shapes of a node's "shape"
//   scene_json_nodes.cpp        "nodes": transforms, referenced mesh files, the node tree
//   scene_json_environment.cpp  "environment" as a map file
//   scene_json_clip_planes.cpp  "clip_planes" of the scene and of nodes
//   scene_file.cpp              the top level: syntax errors, sections in order, the checks
// Conventions of every section: a value's Error message starts with its JSON path
// ("nodes[2].transform.scale: expected a number or 3 numbers"); the top level adds the file.
// Unknown keys are warnings in LoadStats. Nothing throws: the whole parse runs inside one try.
#pragma once
#include <functional>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/result.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io::scene_json {

// Materials keep file order.
using Json = nlohmann::ordered_json;

#define CANDELA_CAT2(a, b) a##b
#define CANDELA_CAT(a, b) CANDELA_CAT2(a, b)
// Evaluates a Result-returning expression; on error returns the error from the enclosing
// function, otherwise assigns the value to `lhs`.
#define CANDELA_TRY(lhs, expr)                                                  \
  auto CANDELA_CAT(try_, __LINE__) = (expr);                                    \
  if (!CANDELA_CAT(try_, __LINE__)) return CANDELA_CAT(try_, __LINE__).error(); \
  lhs = std::move(*CANDELA_CAT(try_, __LINE__))
// Returns the error of a Result- or Status-returning expression, if it has one.
#define CANDELA_CHECK(expr)                                                        \
  if (auto CANDELA_CAT(check_, __LINE__) = (expr); !CANDELA_CAT(check_, __LINE__)) \
  return CANDELA_CAT(check_, __LINE__).error()

// "path: message", without a file (the top level adds it).
Error fail(const std::string& path, const std::string& message);
// "a.b" (or "b" at the top).
std::string join(const std::string& path, const std::string& key);
const char* type_name(const Json& v);

// What the sections share while one file is parsed.
struct Context {
  std::string source;    // the scene file (or "<views>" etc.), for messages and references
  std::string base_dir;  // its folder: references resolve against it
  const LoadOptions* options;
  Budget* budget;
  LoadStats* stats;
  scene::Scene scene;
  // Model files by resolved path and material override, so that a file many nodes name is
  // loaded once and instanced.
  std::map<std::pair<std::string, scene::MaterialId>, scene::NodeId> model_files;
  std::map<std::string, scene::MaterialId> material_ids;
  std::unordered_map<std::string, scene::MeshId> shape_cache;

  // While a node is parsed, its JSON path (built only when a warning needs it); paths inside
  // the node are relative to it.
  std::function<std::string()> node_path;

  void warn(const std::string& message);
  // Warns about every key of `obj` that is not in `known`.
  void check_keys(const Json& obj, const std::string& path,
                  std::initializer_list<const char*> known);
};

// Typed values (scene_json_values.cpp). Numbers must be finite and fit a float.
Result<const Json*> object_at(const Json& v, const std::string& path);
Result<float> number(const Json& v, const std::string& path);
Result<float> number_in(const Json& v, const std::string& path, float lo, float hi,
                        const char* what);
Result<int> integer_in(const Json& v, const std::string& path, int lo, int hi);
Result<Vec3> vec3(const Json& v, const std::string& path);
Result<Vec3> nonzero_vec3(const Json& v, const std::string& path);
Result<Color> color(const Json& v, const std::string& path);
Result<bool> boolean(const Json& v, const std::string& path);
Result<std::string> string_value(const Json& v, const std::string& path);
Result<float> nonneg(const Json& v, const std::string& path);
Result<float> positive(const Json& v, const std::string& path);
Result<float> unit(const Json& v, const std::string& path);
// Looks up an optional key; null when absent.
const Json* member(const Json& obj, const char* key);

// Reads obj[key] with `read` into `out` when the key is present.
template <class T, class Read>
Status read_key(const Json& obj, const std::string& path, const char* key, T& out, Read read) {
  if (const Json* v = member(obj, key)) {
    CANDELA_TRY(out, read(*v, join(path, key)));
  }
  return {};
}

// The sections, in the order the top level reads them.
Status parse_image(Context& c, const Json& j);
Status parse_camera(Context& c, const Json& j);
Result<scene::EnvironmentMap> parse_environment_map(Context& c, const Json& j,
                                                    const std::string& path);
Result<scene::Light> parse_light(Context& c, const Json& j, const std::string& path);
Status parse_materials(Context& c, const Json& j);
Status parse_nodes(Context& c, const Json& j);
// Pieces of a node (scene_json_nodes.cpp, scene_json_shapes.cpp).
Result<Mat4> parse_transform(const Json& j, const std::string& path);
Result<scene::MeshId> parse_shape(Context& c, const Json& j, const std::string& path);
// The "path" shape (scene_json_path.cpp): the mesh, and its cache key in `key`.
Result<scene::Mesh> parse_path_shape(Context& c, const Json& o, const std::string& path,
                                     std::string& key);
// "clip_planes" (scene_json_clip_planes.cpp): an array of planes at `path`; and, once every node
// is read, each node's planes handed to its whole subtree (error past kMaxClipPlanes on a mesh).
Result<std::vector<scene::ClipPlane>> parse_clip_planes(Context& c, const Json& j,
                                                        const std::string& path);
Status spread_node_clip_planes(Context& c);
// A file named in the scene under `key`, relative to the scene file's folder, by the folder rule
// (io/file_access.h); the Error's message starts with the key.
Result<std::string> resolve(const Context& c, const std::string& file, const std::string& key);

}  // namespace candela::io::scene_json
