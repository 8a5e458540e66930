// glTF 2.0 files in (glTF 2.0 spec; .gltf with external or base64 buffers, .glb), the checked
// tinygltf::Model out. Order of work:
// 1. The JSON's types are checked against the schema (gltf_schema.cpp: tinygltf would skip a
//    wrongly typed property and draw the default). extensionsRequired is read next: one we do
//    not implement (KHR_draco_mesh_compression, EXT_meshopt_compression, ...) refuses the file
//    naming it; each unsupported extension in extensionsUsed gives one warning.
// 2. libtinygltf parses (it is a shared library built against the system stb_image and
//    nlohmann json, so no TINYGLTF_IMPLEMENTATION here) with our file-system callbacks, which
//    refuse any URI resolving outside the file's folder unless allow_outside_paths and read
//    through the checked reader (io/file_access.h; a refusal or a special file fails the
//    load), and our image callback, which keeps the encoded bytes so that io/texture_file
//    decodes them as sRGB or linear by use. Buffer sizes must match byteLength (tinygltf
//    checks). The file, both JSON trees and the buffers are charged to the memory budget.
#include "io/gltf_model.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "io/file_access.h"
#include "io/gltf_schema.h"

namespace candela::io::gltf_detail {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kSupported = {
    "KHR_lights_punctual",  "KHR_texture_transform",           "KHR_materials_transmission",
    "KHR_materials_ior",    "KHR_materials_emissive_strength", "KHR_materials_unlit",
    "KHR_mesh_quantization"};

// ---- file access: the folder rule and checked reading of io/file_access.h ------------------

struct FsGuard {
  std::string folder;  // the glTF file's folder
  std::string file;    // the glTF file, for messages
  bool allow_outside = false;
  Budget* budget = nullptr;
  std::optional<Error> error;  // the first refusal or read error: the load fails with it
};

bool file_exists(const std::string& path, void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!g->allow_outside && !is_inside(g->folder, path)) {
    if (!g->error)
      g->error = Error{g->file, 0,
                       "URI " + path +
                           " points outside the file's folder: refused "
                           "(--allow-outside-paths allows it)"};
    return false;
  }
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string expand_path(const std::string& path, void*) {
  return path;
}  // no shell expansion

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!file_exists(path, user)) {
    if (err) *err += "refused or missing: " + path;
    return false;
  }
  auto bytes = read_file(path, "glTF buffer or image", *g->budget);
  if (bytes) {
    // tinygltf keeps its own copy.
    if (auto ok = g->budget->charge(bytes->size(), g->file, "buffer " + path); !ok)
      bytes = ok.error();
  }
  if (!bytes) {
    if (!g->error) g->error = bytes.error();
    if (err) *err += bytes.error().to_string();
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "writing is not supported";
  return false;
}

// Keeps the encoded image; texture_file decodes it (sRGB or linear depending on its use).
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  if (size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// The JSON text of a .gltf, or of a .glb's first chunk; empty when it cannot be found.
std::string_view json_text(const std::string& bytes, bool binary) {
  if (!binary) return bytes;
  if (bytes.size() < 20) return {};
  uint32_t len = 0, type = 0;
  std::memcpy(&len, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534Au || len > bytes.size() - 20) return {};
  return std::string_view(bytes).substr(20, len);
}

}  // namespace

Result<tinygltf::Model> load_gltf_model(const std::string& path, const LoadOptions& options,
                                        LoadStats& stats, Budget& budget) {
  auto read = read_file(path, "glTF file", budget);
  if (!read) return read.error();
  const std::string& bytes = *read;
  if (bytes.size() > UINT_MAX) return Error{path, 0, "glTF file over 4 GiB"};
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const std::string_view json = json_text(bytes, binary);
  // Our tree and tinygltf's, and for a .glb tinygltf's copy of its binary chunk.
  if (auto ok = budget.charge(saturating_add(saturating_mul(json.size(), 2 * kJsonTreePerTextByte),
                                             binary ? bytes.size() - json.size() : 0),
                              path, "the glTF JSON tree of " + format_bytes(json.size()));
      !ok)
    return ok.error();

  // 1. Extensions, from the JSON itself (a Draco file may not even parse without Draco).
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_object()) {
    if (auto bad = check_gltf_schema(j)) return Error{path, 0, *bad};
    std::vector<std::string> unsupported;
    if (auto it = j.find("extensionsRequired"); it != j.end() && it->is_array())
      for (const auto& e : *it)
        if (e.is_string() && !kSupported.count(e.get<std::string>()))
          unsupported.push_back(e.get<std::string>());
    if (!unsupported.empty()) {
      std::string names;
      for (const auto& u : unsupported) names += (names.empty() ? "" : ", ") + u;
      return Error{path, 0,
                   "requires unsupported glTF extension" +
                       std::string(unsupported.size() > 1 ? "s " : " ") + names};
    }
    if (auto it = j.find("extensionsUsed"); it != j.end() && it->is_array())
      for (const auto& e : *it)
        if (e.is_string() && !kSupported.count(e.get<std::string>()))
          stats.warnings.push_back(path + ": glTF extension " + e.get<std::string>() +
                                   " is not supported and is ignored");
  }

  // 2. tinygltf.
  FsGuard guard;
  const fs::path folder = fs::path(path).parent_path();
  guard.folder = folder_of(path);
  guard.file = path;
  guard.allow_outside = options.allow_outside_paths;
  guard.budget = &budget;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_whole_file, &guard});
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = folder.string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base);
  if (guard.error) return *guard.error;
  std::istringstream w(warn);
  for (std::string line; std::getline(w, line);)
    if (!line.empty()) stats.warnings.push_back(path + ": " + line);
  if (!ok) {
    std::string msg = err.empty() ? std::string("cannot parse glTF file") : err;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    std::replace(msg.begin(), msg.end(), '\n', ';');
    return Error{path, 0, msg};
  }
  return model;
}

}  // namespace candela::io::gltf_detail
