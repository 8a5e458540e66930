// OBJ materials and their files (see obj_material.h).
#include "io/obj_material.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/file_access.h"
#include "io/obj_prepass.h"
#include "io/texture_file.h"

namespace candela::io::obj_detail {
namespace {

float finite_or(double v, float fallback) {
  return std::isfinite(v) && std::fabs(v) < 1e30 ? static_cast<float>(v) : fallback;
}

}  // namespace

MtlReader::MtlReader(std::string obj_path, const LoadOptions& options, Budget& budget)
    : obj_path_(std::move(obj_path)),
      folder_(folder_of(obj_path_)),
      options_(options),
      budget_(budget) {}

bool MtlReader::operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                           std::map<std::string, int>* material_map, std::string* warn,
                           std::string*) {
  auto path = resolve_reference(folder_, name, options_.allow_outside_paths, obj_path_, "mtllib");
  if (!path) {
    if (!refused_) refused_ = path.error();
    return false;
  }
  std::error_code ec;
  if (!std::filesystem::exists(*path, ec)) {
    if (warn) *warn += "mtllib " + name + ": material file " + *path + " not found\n";
    return false;
  }
  auto text = read_file(*path, "material file", budget_);
  if (!text) {
    if (!refused_) refused_ = text.error();
    return false;
  }
  std::istringstream in{std::string(strip_bom(*text))};
  tinyobj::LoadMtl(material_map, materials, &in, warn, nullptr);
  return true;
}

scene::Material to_material(const tinyobj::material_t& t) {
  scene::Material m;
  scene::PhongModel& p = m.model.emplace<scene::PhongModel>();
  m.name = t.name.empty() ? "obj_material" : t.name;
  m.color = {std::max(0.0f, finite_or(t.diffuse[0], 0.8f)),
             std::max(0.0f, finite_or(t.diffuse[1], 0.8f)),
             std::max(0.0f, finite_or(t.diffuse[2], 0.8f))};
  const Vec3 ks{std::max(0.0f, finite_or(t.specular[0], 0)),
                std::max(0.0f, finite_or(t.specular[1], 0)),
                std::max(0.0f, finite_or(t.specular[2], 0))};
  p.ks = std::max({ks.x, ks.y, ks.z});
  p.specular_color = p.ks > 0 ? ks / p.ks : Color{1, 1, 1};
  const float ka = std::max(
      {finite_or(t.ambient[0], 0), finite_or(t.ambient[1], 0), finite_or(t.ambient[2], 0)});
  p.ka = ka > 0 ? ka : 1.0f;
  p.kd = 1;
  p.shininess = std::clamp(finite_or(t.shininess, 32), 0.0f, 1e4f);
  p.transparency = std::clamp(1.0f - finite_or(t.dissolve, 1), 0.0f, 1.0f);
  const float ior = finite_or(t.ior, 1.5f);
  p.ior = ior > 0 ? ior : 1.5f;
  if (t.illum == 0) m.shading = scene::ShadingMode::Unlit;
  if (t.illum == 1) p.ks = 0;
  if (t.illum >= 3 && t.illum <= 7) p.reflectivity = std::min(p.ks, 1.0f);
  return m;
}

Result<scene::TextureRef> color_texture(scene::Scene& scene,
                                        std::map<std::string, scene::TextureId>& cache,
                                        const std::string& obj_path, const std::string& name,
                                        const std::string& key, const LoadOptions& options,
                                        LoadStats& stats, Budget& budget) {
  auto path =
      resolve_reference(folder_of(obj_path), name, options.allow_outside_paths, obj_path, key);
  if (!path) return path.error();
  scene::TextureRef ref;
  if (auto it = cache.find(*path); it != cache.end()) {
    ref.texture = it->second;
    return ref;
  }
  Result<scene::Texture> tex = load_texture(*path, /*srgb=*/true, &budget);
  if (!tex && tex.error().limit) return tex.error();
  if (!tex) stats.warnings.push_back(tex.error().to_string() + " (using a magenta texture)");
  scene.textures.push_back(tex ? std::move(*tex) : missing_texture(*path));
  ref.texture = static_cast<scene::TextureId>(scene.textures.size() - 1);
  cache.emplace(*path, ref.texture);
  return ref;
}

}  // namespace candela::io::obj_detail
