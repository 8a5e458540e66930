// The scene file's "materials": an object of named materials in, scene.materials appended in
// file order (index 0 stays the default material, which one named "default" replaces).
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

Result<scene::ShadingMode> shading_mode(const Json& v, const std::string& path) {
  CANDELA_TRY(const std::string s, string_value(v, path));
  if (s == "flat") return scene::ShadingMode::Flat;
  if (s == "gouraud") return scene::ShadingMode::Gouraud;
  if (s == "phong") return scene::ShadingMode::Phong;
  if (s == "unlit") return scene::ShadingMode::Unlit;
  return fail(path, "expected \"flat\", \"gouraud\", \"phong\" or \"unlit\", got \"" + s + "\"");
}

Result<scene::BsdfKind> bsdf_kind(const Json& v, const std::string& path) {
  CANDELA_TRY(const std::string s, string_value(v, path));
  if (s == "auto") return scene::BsdfKind::Auto;
  if (s == "diffuse") return scene::BsdfKind::Diffuse;
  if (s == "glossy") return scene::BsdfKind::Glossy;
  if (s == "mirror") return scene::BsdfKind::Mirror;
  if (s == "dielectric") return scene::BsdfKind::Dielectric;
  return fail(
      path, "expected \"auto\", \"diffuse\", \"glossy\", \"mirror\" or \"dielectric\", got \"" + s +
                "\"");
}

Result<scene::Material> parse_material(Context& c, const Json& j, const std::string& path,
                                       const std::string& name) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path,
               {"color", "specular", "ka", "kd", "ks", "shininess", "blinn", "shading", "two_sided",
                "reflectivity", "transparency", "ior", "absorption", "checker_size",
                "checker_color", "emissive", "bsdf"});
  scene::Material m;
  m.name = name;
  scene::PhongModel& p = m.model.emplace<scene::PhongModel>();
  CANDELA_CHECK(read_key(*o, path, "color", m.color, color));
  CANDELA_CHECK(read_key(*o, path, "specular", p.specular_color, color));
  CANDELA_CHECK(read_key(*o, path, "ka", p.ka, nonneg));
  CANDELA_CHECK(read_key(*o, path, "kd", p.kd, nonneg));
  CANDELA_CHECK(read_key(*o, path, "ks", p.ks, nonneg));
  CANDELA_CHECK(read_key(*o, path, "shininess", p.shininess, nonneg));
  CANDELA_CHECK(read_key(*o, path, "blinn", p.blinn, boolean));
  CANDELA_CHECK(read_key(*o, path, "shading", m.shading, shading_mode));
  CANDELA_CHECK(read_key(*o, path, "two_sided", m.two_sided, boolean));
  CANDELA_CHECK(read_key(*o, path, "reflectivity", p.reflectivity, unit));
  CANDELA_CHECK(read_key(*o, path, "transparency", p.transparency, unit));
  CANDELA_CHECK(read_key(*o, path, "ior", p.ior, positive));
  CANDELA_CHECK(read_key(*o, path, "absorption", p.absorption, color));
  CANDELA_CHECK(read_key(*o, path, "checker_size", m.checker_size, nonneg));
  CANDELA_CHECK(read_key(*o, path, "checker_color", m.checker_color, color));
  CANDELA_CHECK(read_key(*o, path, "emissive", m.emissive, color));
  CANDELA_CHECK(read_key(*o, path, "bsdf", p.bsdf, bsdf_kind));
  return m;
}

Status parse_materials(Context& c, const Json& j) {
  CANDELA_TRY(const Json* o, object_at(j, "materials"));
  for (auto it = o->begin(); it != o->end(); ++it) {
    const std::string path = "materials." + it.key();
    CANDELA_TRY(scene::Material m, parse_material(c, it.value(), path, it.key()));
    if (it.key() == "default") {
      c.scene.materials[0] = std::move(m);
      continue;
    }
    c.material_ids[it.key()] = static_cast<MaterialId>(c.scene.materials.size());
    c.scene.materials.push_back(std::move(m));
  }
  return {};
}

}  // namespace candela::io::scene_json
