// glTF 2.0 files in (glTF 2.0 spec; .gltf with external or base64 buffers, .glb), the checked
// tinygltf::Model out. Order of work:
// 1. The JSON's types are checked against the schema (gltf_schema.cpp: tinygltf would skip a
//    wrongly typed property and draw the default). extensionsRequired is read next: one we do
//    not implement (KHR_draco_mesh_compression, EXT_meshopt_compression, ...) refuses the file
//    naming it; each unsupported extension in extensionsUsed gives one warning.
// 2. libtinygltf parses (it is a shared library built against the system stb_image and
//    nlohmann json, so no TINYGLTF_IMPLEMENTATION here) with our file-system callbacks, which
//    refuse any URI resolving outside the file's folder unless allow_outside_paths, and our
//    image callback, which keeps the encoded bytes so that io/texture_file decodes them as sRGB
//    or linear by use. Buffer sizes must match byteLength (tinygltf checks).
#include "io/gltf_model.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/gltf_schema.h"

namespace candela::io::gltf_detail {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kMaxFileSize = uint64_t{2} << 30;
const std::set<std::string> kSupported = {
    "KHR_lights_punctual",  "KHR_texture_transform",           "KHR_materials_transmission",
    "KHR_materials_ior",    "KHR_materials_emissive_strength", "KHR_materials_unlit",
    "KHR_mesh_quantization"};

// ---- file access ---------------------------------------------------------------------------

struct FsGuard {
  fs::path root;  // the glTF file's folder, canonical
  bool allow_outside = false;
  std::vector<std::string> refused;
};

bool inside(const FsGuard& g, const std::string& p) {
  if (g.allow_outside) return true;
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return false;
  auto r = g.root.begin(), i = c.begin();
  for (; r != g.root.end(); ++r, ++i)
    if (i == c.end() || *i != *r) return false;
  return true;
}

bool file_exists(const std::string& path, void* user) {
  auto* g = static_cast<FsGuard*>(user);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  if (!inside(*g, path)) {
    g->refused.push_back(path);
    return false;
  }
  return true;
}

std::string expand_path(const std::string& path, void*) {
  return path;
}  // no shell expansion

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!inside(*g, path)) {
    g->refused.push_back(path);
    if (err) *err += "refused: outside the glTF file's folder";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err += "cannot open";
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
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
std::string json_text(const std::vector<unsigned char>& bytes, bool binary) {
  if (!binary) return std::string(bytes.begin(), bytes.end());
  if (bytes.size() < 20) return {};
  uint32_t len = 0, type = 0;
  std::memcpy(&len, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534Au || len > bytes.size() - 20) return {};
  return std::string(bytes.begin() + 20, bytes.begin() + 20 + len);
}

}  // namespace

Result<tinygltf::Model> load_gltf_model(const std::string& path, const LoadOptions& options,
                                        LoadStats& stats) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return Error{path, 0, "cannot open glTF file (missing or not a file)"};
  const auto size = fs::file_size(path, ec);
  if (ec || size > kMaxFileSize)
    return Error{path, 0, "cannot read glTF file (unreadable or over 2 GiB)"};
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return Error{path, 0, "cannot read glTF file"};
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;

  // 1. Extensions, from the JSON itself (a Draco file may not even parse without Draco).
  const nlohmann::json j = nlohmann::json::parse(json_text(bytes, binary), nullptr, false);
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
  guard.root = fs::weakly_canonical(fs::absolute(folder.empty() ? fs::path(".") : folder, ec), ec);
  guard.allow_outside = options.allow_outside_paths;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_whole_file, &guard});
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = folder.string();
  const bool ok = binary
                      ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                    static_cast<unsigned int>(bytes.size()), base)
                      : loader.LoadASCIIFromString(&model, &err, &warn,
                                                   reinterpret_cast<const char*>(bytes.data()),
                                                   static_cast<unsigned int>(bytes.size()), base);
  for (const std::string& r : guard.refused)
    stats.warnings.push_back(path + ": refused " + r +
                             ": outside the file's folder (allow_outside_paths)");
  std::istringstream w(warn);
  for (std::string line; std::getline(w, line);)
    if (!line.empty()) stats.warnings.push_back(path + ": " + line);
  if (!ok) {
    std::string msg = err.empty() ? std::string("cannot parse glTF file") : err;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    std::replace(msg.begin(), msg.end(), '\n', ';');
    if (!guard.refused.empty())
      msg = "URI " + guard.refused.front() + " points outside the file's folder (refused; " + msg +
            ")";
    return Error{path, 0, msg};
  }
  return model;
}

}  // namespace candela::io::gltf_detail
