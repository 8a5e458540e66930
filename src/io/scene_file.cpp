// The JSON scene file (docs/scene-format.md), top level: text in, a checked Scene out.
// - Syntax errors come from nlohmann::json's parser and carry the line of the offending byte.
// - The sections are read in a fixed order (image, camera, ambient, environment, lights,
//   materials, clip_planes, nodes; scene_json.h lists the file of each), so that nodes can name
//   materials and their clip planes be counted with the scene's.
//   Unknown top-level keys are warnings in LoadStats.
// - The file is read by the checked reader (io/file_access.h); a NUL byte anywhere refuses it
//   (nlohmann would take it for the end of the text), and the JSON tree is charged to the
//   memory budget before it is built.
// - Once every section is read, the camera's matrices are checked for the image's aspect, and
//   the expanded graph's size against the limits (io/scene_checks.h). OBJ and glTF files given
//   as the scene get the same checks, and the OBJ an automatic camera.
// Nothing escapes as an exception: the whole parse runs inside one try block.
#include "io/scene_file.h"

#include <algorithm>
#include <filesystem>

#include "io/file_access.h"
#include "io/gltf.h"
#include "io/obj.h"
#include "io/scene_checks.h"
#include "io/scene_json.h"

namespace candela::io {
namespace {

using namespace scene_json;

Result<scene::Scene> parse(const std::string& text, const std::string& source,
                           const std::string& base_dir, const LoadOptions& options,
                           LoadStats* stats, Budget& budget) {
  if (auto ok = check_text_has_no_nul(text, source); !ok) return ok.error();
  if (auto ok = budget.charge(saturating_mul(text.size(), kJsonTreePerTextByte), source,
                              "the JSON tree of " + format_bytes(text.size()) + " of text");
      !ok)
    return ok.error();
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const size_t end = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
    std::string msg = e.what();
    const size_t colon =
        msg.find(": ");  // drop nlohmann's "[json.exception...] parse error at ...: "
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    return Error{source, line, "JSON syntax error: " + msg};
  } catch (const Json::out_of_range& e) {
    // nlohmann refuses numbers beyond double range ("number overflow parsing '1e999'") without
    // a position; the first occurrence of the literal gives the line.
    const std::string msg = e.what();
    const size_t q0 = msg.find('\''), q1 = q0 == std::string::npos ? q0 : msg.find('\'', q0 + 1);
    const std::string literal =
        q1 == std::string::npos ? std::string() : msg.substr(q0 + 1, q1 - q0 - 1);
    const size_t at = literal.empty() ? std::string::npos : text.find(literal);
    const int line = at == std::string::npos
                         ? 0
                         : 1 + static_cast<int>(std::count(
                                   text.begin(), text.begin() + static_cast<long>(at), '\n'));
    return Error{source, line, "not a finite number: " + (literal.empty() ? msg : literal)};
  }
  if (!root.is_object()) return Error{source, 0, "the top level must be a JSON object"};

  Context c;
  c.source = source;
  c.base_dir = base_dir;
  c.options = &options;
  c.budget = &budget;
  c.stats = stats;
  c.scene.materials.push_back(scene::Material{});  // index 0: the default
  c.check_keys(
      root, "",
      {"image", "camera", "ambient", "environment", "lights", "materials", "clip_planes", "nodes"});

  const auto with_file = [&](Error e) {
    e.file = source;
    return e;
  };
  if (const Json* v = member(root, "image"))
    if (auto r = parse_image(c, *v); !r) return with_file(r.error());
  if (const Json* v = member(root, "camera"))
    if (auto r = parse_camera(c, *v); !r) return with_file(r.error());
  if (const Json* v = member(root, "ambient")) {
    auto r = color(*v, "ambient");
    if (!r) return with_file(r.error());
    c.scene.ambient_light = *r;
  }
  if (const Json* v = member(root, "environment")) {
    if (v->is_object()) {
      auto r = parse_environment_map(c, *v, "environment");
      if (!r) return with_file(r.error());
      c.scene.environment_map = std::move(*r);
    } else {
      auto r = color(*v, "environment");
      if (!r) return with_file(r.error());
      c.scene.environment = *r;
    }
  }
  if (const Json* v = member(root, "lights")) {
    if (!v->is_array()) return with_file(fail("lights", "expected an array"));
    for (size_t i = 0; i < v->size(); ++i) {
      auto l = parse_light(c, (*v)[i], "lights[" + std::to_string(i) + "]");
      if (!l) return with_file(l.error());
      c.scene.lights.push_back(*l);
    }
  }
  if (const Json* v = member(root, "materials"))
    if (auto r = parse_materials(c, *v); !r) return with_file(r.error());
  if (const Json* v = member(root, "clip_planes")) {
    auto r = parse_clip_planes(c, *v, "clip_planes");
    if (!r) return with_file(r.error());
    c.scene.clip_planes = std::move(*r);
  }
  if (const Json* v = member(root, "nodes"))
    if (auto r = parse_nodes(c, *v); !r) return with_file(r.error());
  if (auto r = spread_node_clip_planes(c); !r) return with_file(r.error());

  if (auto ok = check_camera(c.scene, source); !ok) return ok.error();
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  s.meshes_loaded = c.scene.meshes.size();
  s.triangles_loaded = 0;
  for (const scene::Mesh& m : c.scene.meshes) s.triangles_loaded += m.triangle_count();
  if (auto ok = check_scene_size(c.scene, source, options.limits, s); !ok) return ok.error();
  s.memory_bytes = budget.used();
  return std::move(c.scene);
}

// One model (OBJ or glTF) in a scene of its own, with the checks of a whole load.
Result<scene::Scene> load_model(const std::string& path, bool gltf, const LoadOptions& options,
                                LoadStats& stats, Budget& budget) {
  if (gltf) {
    auto s = load_gltf(path, options, &stats, &budget);
    if (!s) return s.error();
    if (auto ok = check_scene_size(*s, path, options.limits, stats); !ok) return ok.error();
    stats.memory_bytes = budget.used();
    return s;
  }
  // One model in a default scene: default material, camera framing it and a light.
  scene::Scene scene;
  scene.materials.push_back(scene::Material{});
  auto node = add_obj(scene, path, scene::kNone, options, &stats, &budget);
  if (!node) return node.error();
  scene.roots = {*node};
  if (auto ok = check_scene_size(scene, path, options.limits, stats); !ok) return ok.error();
  if (auto ok = frame_automatically(scene, path); !ok) return ok.error();
  stats.memory_bytes = budget.used();
  return scene;
}

}  // namespace

Status report_progress(const LoadOptions& options, const std::string& file, const char* stage,
                       uint64_t done, uint64_t total) {
  if (!options.progress || options.progress(file, stage, done, total)) return {};
  return Error{file, 0, std::string("load cancelled (") + stage + ")"};
}

Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, LoadStats* stats) {
  return parse_scene_json(text, source, base_dir, LoadOptions{}, stats);
}

Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, const LoadOptions& options,
                                      LoadStats* stats, Budget* budget) {
  Budget local(options.limits);
  try {
    return parse(text, source, base_dir, options, stats, budget ? *budget : local);
  } catch (const std::exception& e) {
    return Error{source, 0, std::string("cannot load scene: ") + e.what()};
  }
}

Result<scene::Scene> load_scene_file(const std::string& path, LoadStats* stats) {
  return load_scene_file(path, LoadOptions{}, stats);
}

Result<scene::Scene> load_scene_file(const std::string& path, const LoadOptions& options,
                                     LoadStats* stats) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  Budget budget(options.limits);
  try {
    if (ext == ".gltf" || ext == ".glb" || ext == ".obj")
      return load_model(path, ext != ".obj", options, s, budget);
    auto text = read_file(path, "scene file", budget);
    if (!text) return text.error();
    return parse(*text, path, folder_of(path), options, &s, budget);
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load scene: ") + e.what()};
  }
}

}  // namespace candela::io
