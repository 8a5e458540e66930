// The scene file's "materials": an object of named materials in, scene.materials appended in
// file order (index 0 stays the default material, which one named "default" replaces).
// "model": "phong" (the default) or "toon" (scene::ToonModel: ka, kd, ks, shininess and
// specular as Phong's, plus bands, thresholds, specular_threshold, rim, rim_threshold); a key
// of the other model is refused, as it would silently do nothing.
#include <span>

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

namespace {

constexpr const char* kPhongOnly[] = {"blinn", "reflectivity", "transparency",
                                      "ior",   "absorption",   "bsdf"};
constexpr const char* kToonOnly[] = {"bands", "thresholds", "specular_threshold", "rim",
                                     "rim_threshold"};

Status refuse_keys(const Json& o, const std::string& path, std::span<const char* const> keys,
                   const char* model) {
  for (const char* k : keys)
    if (member(o, k))
      return fail(join(path, k), std::string("applies to ") + model +
                                     " materials only (set \"model\" or remove it)");
  return {};
}

// Ascending thresholds strictly inside (0, 1), one fewer than the bands.
Status parse_thresholds(const Json& v, const std::string& path, scene::ToonModel& t) {
  if (!v.is_array() || v.size() != size_t(t.bands - 1))
    return fail(
        path, "expected " + std::to_string(t.bands - 1) + " thresholds (one fewer than the bands)");
  for (size_t k = 0; k < v.size(); ++k) {
    const std::string at = path + "[" + std::to_string(k) + "]";
    CANDELA_TRY(const float x, number(v[k], at));
    if (!(x > 0 && x < 1)) return fail(at, "a threshold must lie strictly between 0 and 1");
    if (k > 0 && !(x > t.thresholds[k - 1]))
      return fail(at, "thresholds must be strictly ascending");
    t.thresholds[k] = x;
  }
  t.explicit_thresholds = true;
  return {};
}

Status parse_toon(const Json& o, const std::string& path, scene::ToonModel& t) {
  CANDELA_CHECK(refuse_keys(o, path, kPhongOnly, "Phong"));
  CANDELA_CHECK(read_key(o, path, "specular", t.specular_color, color));
  CANDELA_CHECK(read_key(o, path, "ka", t.ka, nonneg));
  CANDELA_CHECK(read_key(o, path, "kd", t.kd, nonneg));
  CANDELA_CHECK(read_key(o, path, "ks", t.ks, nonneg));
  CANDELA_CHECK(read_key(o, path, "shininess", t.shininess, nonneg));
  const auto bands = [](const Json& v, const std::string& at) {
    return integer_in(v, at, 2, scene::kMaxToonBands);
  };
  CANDELA_CHECK(read_key(o, path, "bands", t.bands, bands));
  if (const Json* v = member(o, "thresholds"))
    CANDELA_CHECK(parse_thresholds(*v, join(path, "thresholds"), t));
  CANDELA_CHECK(read_key(o, path, "specular_threshold", t.specular_threshold, unit));
  CANDELA_CHECK(read_key(o, path, "rim", t.rim, nonneg));
  CANDELA_CHECK(read_key(o, path, "rim_threshold", t.rim_threshold, unit));
  return {};
}

}  // namespace

Result<scene::Material> parse_material(Context& c, const Json& j, const std::string& path,
                                       const std::string& name) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path, {"color",        "specular",     "ka",
                          "kd",           "ks",           "shininess",
                          "blinn",        "shading",      "two_sided",
                          "reflectivity", "transparency", "ior",
                          "absorption",   "checker_size", "checker_color",
                          "emissive",     "bsdf",         "model",
                          "bands",        "thresholds",   "specular_threshold",
                          "rim",          "rim_threshold"});
  scene::Material m;
  m.name = name;
  std::string model = "phong";
  CANDELA_CHECK(read_key(*o, path, "model", model, string_value));
  if (model != "phong" && model != "toon")
    return fail(join(path, "model"), "expected \"phong\" or \"toon\", got \"" + model + "\"");
  CANDELA_CHECK(read_key(*o, path, "color", m.color, color));
  CANDELA_CHECK(read_key(*o, path, "shading", m.shading, shading_mode));
  CANDELA_CHECK(read_key(*o, path, "two_sided", m.two_sided, boolean));
  CANDELA_CHECK(read_key(*o, path, "checker_size", m.checker_size, nonneg));
  CANDELA_CHECK(read_key(*o, path, "checker_color", m.checker_color, color));
  CANDELA_CHECK(read_key(*o, path, "emissive", m.emissive, color));
  if (model == "toon") {
    CANDELA_CHECK(parse_toon(*o, path, m.model.emplace<scene::ToonModel>()));
    return m;
  }
  CANDELA_CHECK(refuse_keys(*o, path, kToonOnly, "toon"));
  scene::PhongModel& p = m.model.emplace<scene::PhongModel>();
  CANDELA_CHECK(read_key(*o, path, "specular", p.specular_color, color));
  CANDELA_CHECK(read_key(*o, path, "ka", p.ka, nonneg));
  CANDELA_CHECK(read_key(*o, path, "kd", p.kd, nonneg));
  CANDELA_CHECK(read_key(*o, path, "ks", p.ks, nonneg));
  CANDELA_CHECK(read_key(*o, path, "shininess", p.shininess, nonneg));
  CANDELA_CHECK(read_key(*o, path, "blinn", p.blinn, boolean));
  CANDELA_CHECK(read_key(*o, path, "reflectivity", p.reflectivity, unit));
  CANDELA_CHECK(read_key(*o, path, "transparency", p.transparency, unit));
  CANDELA_CHECK(read_key(*o, path, "ior", p.ior, positive));
  CANDELA_CHECK(read_key(*o, path, "absorption", p.absorption, color));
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
