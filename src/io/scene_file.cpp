// The JSON scene file (docs/scene-format.md): text in, a checked Scene out.
// - Syntax errors come from nlohmann::json's parser and carry the line of the offending byte.
// - Every value is type- and range-checked; a bad one is an Error whose message starts with its
//   JSON path ("nodes[2].transform.scale: expected a number or 3 numbers"). Unknown keys are
//   warnings in LoadStats. Non-finite numbers (1e999 parses as infinity) are errors.
// - The node tree is walked with an explicit stack, and node paths are rebuilt from parent
//   links only when an error is reported, so nesting depth costs neither call stack nor
//   quadratic time. nlohmann 3.11 parses and destroys values iteratively too; nothing here
//   copies, compares or dumps a whole subtree (those would recurse).
// - Materials keep file order (ordered_json); index 0 is always the default material, which a
//   material named "default" replaces. Identical built-in shapes share one Mesh.
// - A node's transform is `matrix` alone, else translate * rotate * scale.
// Nothing escapes as an exception: the whole parse runs inside one try block.
#include "io/scene_file.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "core/fixed.h"
#include "io/environment_file.h"
#include "io/gltf.h"
#include "io/obj.h"
#include "scene/camera.h"
#include "scene/shapes.h"

namespace candela::io {
namespace {

using Json = nlohmann::ordered_json;
using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

// Largest tessellation of one built-in shape along either parameter (4M vertices at most).
constexpr int kMaxSegments = 2048;

#define CANDELA_CAT2(a, b) a##b
#define CANDELA_CAT(a, b) CANDELA_CAT2(a, b)
// Evaluates a Result-returning expression; on error returns the error from the enclosing
// function, otherwise assigns the value to `lhs`.
#define CANDELA_TRY(lhs, expr)                                                  \
  auto CANDELA_CAT(try_, __LINE__) = (expr);                                    \
  if (!CANDELA_CAT(try_, __LINE__)) return CANDELA_CAT(try_, __LINE__).error(); \
  lhs = std::move(*CANDELA_CAT(try_, __LINE__))
// Returns the error of a Result-returning expression, if it has one.
#define CANDELA_CHECK(expr)                                                        \
  if (auto CANDELA_CAT(check_, __LINE__) = (expr); !CANDELA_CAT(check_, __LINE__)) \
  return CANDELA_CAT(check_, __LINE__).error()

Error fail(const std::string& path, const std::string& message) {
  return Error{"", 0, path + ": " + message};
}
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const char* type_name(const Json& v) {
  return v.type_name();
}

struct Context {
  std::string base_dir;
  LoadStats* stats;
  scene::Scene scene;
  std::map<std::string, MaterialId> material_ids;
  std::unordered_map<std::string, MeshId> shape_cache;

  // While a node is parsed, its JSON path (built only when a warning needs it); paths inside
  // the node are relative to it.
  std::function<std::string()> node_path;

  void warn(const std::string& message) {
    if (stats) stats->warnings.push_back(node_path ? node_path() + "." + message : message);
  }
  // Warns about every key of `obj` that is not in `known`.
  void check_keys(const Json& obj, const std::string& path,
                  std::initializer_list<const char*> known) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool found = false;
      for (const char* k : known) found |= it.key() == k;
      if (!found) warn(join(path, it.key()) + ": unknown key ignored");
    }
  }
};

Result<const Json*> object_at(const Json& v, const std::string& path) {
  if (!v.is_object()) return fail(path, std::string("expected an object, got ") + type_name(v));
  return &v;
}

Result<float> number(const Json& v, const std::string& path) {
  if (!v.is_number()) return fail(path, std::string("expected a number, got ") + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > FLT_MAX)
    return fail(path, "not a finite number (or too large for a float)");
  return static_cast<float>(d);
}

Result<float> number_in(const Json& v, const std::string& path, float lo, float hi,
                        const char* what) {
  CANDELA_TRY(const float x, number(v, path));
  if (!(x >= lo && x <= hi)) return fail(path, std::string("must be ") + what);
  return x;
}

Result<int> integer_in(const Json& v, const std::string& path, int lo, int hi) {
  CANDELA_TRY(const float x, number(v, path));
  if (x != std::floor(x)) return fail(path, "expected an integer");
  if (!(x >= static_cast<float>(lo) && x <= static_cast<float>(hi)))
    return fail(path, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return static_cast<int>(x);
}

Result<Vec3> vec3(const Json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 3) return fail(path, "expected 3 numbers");
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const Json& e = v[static_cast<size_t>(i)];
    if (!e.is_number()) return fail(path, "expected 3 numbers");
    CANDELA_TRY(out[i], number(e, path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

Result<Vec3> nonzero_vec3(const Json& v, const std::string& path) {
  CANDELA_TRY(const Vec3 d, vec3(v, path));
  if (length(d) == 0 || !std::isfinite(length(d)))
    return fail(path, "must be a non-zero direction");
  return d;
}

Result<Color> color(const Json& v, const std::string& path) {
  CANDELA_TRY(const Color c, vec3(v, path));
  if (c.x < 0 || c.y < 0 || c.z < 0) return fail(path, "colour components must not be negative");
  return c;
}

Result<bool> boolean(const Json& v, const std::string& path) {
  if (!v.is_boolean())
    return fail(path, std::string("expected true or false, got ") + type_name(v));
  return v.get<bool>();
}

Result<std::string> string_value(const Json& v, const std::string& path) {
  if (!v.is_string()) return fail(path, std::string("expected a string, got ") + type_name(v));
  return v.get<std::string>();
}

// Looks up an optional key; null when absent.
const Json* member(const Json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// Reads obj[key] with `read` into `out` when the key is present.
template <class T, class Read>
Result<bool> read_key(const Json& obj, const std::string& path, const char* key, T& out,
                      Read read) {
  if (const Json* v = member(obj, key)) {
    CANDELA_TRY(out, read(*v, join(path, key)));
  }
  return true;
}

auto nonneg(const Json& v, const std::string& p) {
  return number_in(v, p, 0, FLT_MAX, "zero or more");
}
auto positive(const Json& v, const std::string& p) {
  return number_in(v, p, FLT_MIN, FLT_MAX, "greater than zero");
}
auto unit(const Json& v, const std::string& p) {
  return number_in(v, p, 0, 1, "between 0 and 1");
}

Result<bool> parse_image(Context& c, const Json& j) {
  const std::string path = "image";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path, {"width", "height", "background"});
  const auto side = [](const Json& v, const std::string& p) {
    return integer_in(v, p, 1, kMaxImageSize);
  };
  scene::ImageSettings& im = c.scene.image;
  CANDELA_CHECK(read_key(*o, path, "width", im.width, side));
  CANDELA_CHECK(read_key(*o, path, "height", im.height, side));
  CANDELA_CHECK(read_key(*o, path, "background", im.background, color));
  return true;
}

// camera.opencv (docs/cameras.md): {"fx", "fy", "cx", "cy", "skew"?, "width", "height"} and
// either "world_to_camera" (4x4, row-major: 4 rows of 4 numbers) or "R" (3 rows of 3) and "t"
// (3 numbers: rows == 1 reads a flat list of cols numbers).
Result<std::vector<float>> numbers_at(const Json& v, const std::string& path, size_t rows,
                                      size_t cols) {
  std::vector<float> out;
  if (!v.is_array() || (rows > 1 && v.size() != rows))
    return fail(path, "expected " + std::to_string(rows) + " rows");
  for (size_t r = 0; r < rows; ++r) {
    const Json& row = rows == 1 ? v : v[r];
    if (rows == 1) {
      if (v.size() != cols) return fail(path, "expected " + std::to_string(cols) + " numbers");
    } else if (!row.is_array() || row.size() != cols) {
      return fail(path + "[" + std::to_string(r) + "]",
                  "expected " + std::to_string(cols) + " numbers");
    }
    for (size_t k = 0; k < cols; ++k) {
      const Json& x = rows == 1 ? v[k] : row[k];
      if (!x.is_number()) return fail(path, "expected numbers");
      out.push_back(x.get<float>());
    }
    if (rows == 1) break;
  }
  return out;
}

Result<bool> parse_opencv(Context& c, const Json& j, scene::Camera& cam) {
  const std::string path = "camera.opencv";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path,
               {"fx", "fy", "cx", "cy", "skew", "width", "height", "world_to_camera", "R", "t"});
  scene::OpenCvCamera cv;
  for (const char* key : {"fx", "fy", "cx", "cy", "width", "height"})
    if (!member(*o, key)) return fail(join(path, key), "missing");
  CANDELA_CHECK(read_key(*o, path, "fx", cv.fx, number));
  CANDELA_CHECK(read_key(*o, path, "fy", cv.fy, number));
  CANDELA_CHECK(read_key(*o, path, "cx", cv.cx, number));
  CANDELA_CHECK(read_key(*o, path, "cy", cv.cy, number));
  CANDELA_CHECK(read_key(*o, path, "skew", cv.skew, number));
  float w = 0, h = 0;
  CANDELA_CHECK(read_key(*o, path, "width", w, number));
  CANDELA_CHECK(read_key(*o, path, "height", h, number));
  if (!(w >= 1 && w <= kMaxImageSize && h >= 1 && h <= kMaxImageSize && w == std::floor(w) &&
        h == std::floor(h)))
    return fail(
        path, "width and height must be whole numbers from 1 to " + std::to_string(kMaxImageSize));
  cv.width = static_cast<int>(w);
  cv.height = static_cast<int>(h);
  const Json* m = member(*o, "world_to_camera");
  const Json* r = member(*o, "R");
  const Json* t = member(*o, "t");
  if (m && (r || t))
    return fail(path, "give either \"world_to_camera\" or \"R\" and \"t\", not both");
  if (m) {
    CANDELA_TRY(const std::vector<float> e, numbers_at(*m, join(path, "world_to_camera"), 4, 4));
    for (int i = 0; i < 16; ++i) cv.camera_from_world.m[i / 4][i % 4] = e[size_t(i)];
  } else if (r && t) {
    CANDELA_TRY(const std::vector<float> rot, numbers_at(*r, join(path, "R"), 3, 3));
    CANDELA_TRY(const std::vector<float> tr, numbers_at(*t, join(path, "t"), 1, 3));
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) cv.camera_from_world.m[i][k] = rot[size_t(i * 3 + k)];
      cv.camera_from_world.m[i][3] = tr[size_t(i)];
    }
  } else if (r || t) {
    return fail(path, "\"R\" and \"t\" go together");
  }
  auto ok = scene::set_opencv(cam, cv);
  if (!ok) return fail(path, ok.error().message);
  // The intrinsics belong to their image size: render at it unless the file says otherwise.
  c.scene.image.width = cv.width;
  c.scene.image.height = cv.height;
  return true;
}

Result<bool> parse_camera(Context& c, const Json& j) {
  const std::string path = "camera";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path,
               {"type", "eye", "target", "up", "fov_y", "ortho_height", "near", "far", "opencv"});
  scene::Camera& cam = c.scene.camera;
  if (const Json* t = member(*o, "type")) {
    CANDELA_TRY(const std::string type, string_value(*t, "camera.type"));
    if (type == "perspective")
      cam.projection = scene::Projection::Perspective;
    else if (type == "orthographic")
      cam.projection = scene::Projection::Orthographic;
    else
      return fail("camera.type",
                  "expected \"perspective\" or \"orthographic\", got \"" + type + "\"");
  }
  CANDELA_CHECK(read_key(*o, path, "eye", cam.eye, vec3));
  CANDELA_CHECK(read_key(*o, path, "target", cam.target, vec3));
  CANDELA_CHECK(read_key(*o, path, "up", cam.up, vec3));
  CANDELA_CHECK(read_key(*o, path, "fov_y", cam.fov_y_deg, number));
  CANDELA_CHECK(read_key(*o, path, "ortho_height", cam.ortho_height, number));
  CANDELA_CHECK(read_key(*o, path, "near", cam.near, number));
  CANDELA_CHECK(read_key(*o, path, "far", cam.far, number));
  if (const Json* cv = member(*o, "opencv")) CANDELA_CHECK(parse_opencv(c, *cv, cam));
  return true;
}

Result<scene::Attenuation> attenuation(const Json& v, const std::string& path) {
  CANDELA_TRY(const Vec3 a, vec3(v, path));
  if (a.x < 0 || a.y < 0 || a.z < 0 || (a.x == 0 && a.y == 0 && a.z == 0))
    return fail(path, "needs [constant, linear, quadratic] >= 0, not all zero");
  return scene::Attenuation{a.x, a.y, a.z};
}

Result<scene::Light> parse_light(Context& c, const Json& j, const std::string& path) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  const Json* t = member(*o, "type");
  if (!t) return fail(path, "missing \"type\" (directional, point or spot)");
  CANDELA_TRY(const std::string type, string_value(*t, join(path, "type")));
  if (type == "directional") {
    c.check_keys(*o, path, {"type", "direction", "color", "intensity"});
    scene::DirectionalLight l;
    CANDELA_CHECK(read_key(*o, path, "direction", l.direction, nonzero_vec3));
    CANDELA_CHECK(read_key(*o, path, "color", l.color, color));
    CANDELA_CHECK(read_key(*o, path, "intensity", l.intensity, nonneg));
    return scene::Light{l};
  }
  if (type == "point") {
    c.check_keys(*o, path, {"type", "position", "color", "intensity", "attenuation"});
    scene::PointLight l;
    CANDELA_CHECK(read_key(*o, path, "position", l.position, vec3));
    CANDELA_CHECK(read_key(*o, path, "color", l.color, color));
    CANDELA_CHECK(read_key(*o, path, "intensity", l.intensity, nonneg));
    CANDELA_CHECK(read_key(*o, path, "attenuation", l.attenuation, attenuation));
    return scene::Light{l};
  }
  if (type == "spot") {
    c.check_keys(*o, path,
                 {"type", "position", "direction", "color", "intensity", "attenuation",
                  "inner_angle", "outer_angle"});
    scene::SpotLight l;
    const auto angle = [](const Json& v, const std::string& p) {
      return number_in(v, p, 0, 179, "between 0 and 179 degrees");
    };
    CANDELA_CHECK(read_key(*o, path, "position", l.position, vec3));
    CANDELA_CHECK(read_key(*o, path, "direction", l.direction, nonzero_vec3));
    CANDELA_CHECK(read_key(*o, path, "color", l.color, color));
    CANDELA_CHECK(read_key(*o, path, "intensity", l.intensity, nonneg));
    CANDELA_CHECK(read_key(*o, path, "attenuation", l.attenuation, attenuation));
    CANDELA_CHECK(read_key(*o, path, "inner_angle", l.inner_angle_deg, angle));
    CANDELA_CHECK(read_key(*o, path, "outer_angle", l.outer_angle_deg, angle));
    if (l.inner_angle_deg > l.outer_angle_deg)
      return fail(join(path, "inner_angle"), "must not exceed outer_angle");
    return scene::Light{l};
  }
  return fail(join(path, "type"),
              "expected \"directional\", \"point\" or \"spot\", got \"" + type + "\"");
}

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
  CANDELA_CHECK(read_key(*o, path, "color", m.color, color));
  CANDELA_CHECK(read_key(*o, path, "specular", m.specular_color, color));
  CANDELA_CHECK(read_key(*o, path, "ka", m.ka, nonneg));
  CANDELA_CHECK(read_key(*o, path, "kd", m.kd, nonneg));
  CANDELA_CHECK(read_key(*o, path, "ks", m.ks, nonneg));
  CANDELA_CHECK(read_key(*o, path, "shininess", m.shininess, nonneg));
  CANDELA_CHECK(read_key(*o, path, "blinn", m.blinn, boolean));
  CANDELA_CHECK(read_key(*o, path, "shading", m.shading, shading_mode));
  CANDELA_CHECK(read_key(*o, path, "two_sided", m.two_sided, boolean));
  CANDELA_CHECK(read_key(*o, path, "reflectivity", m.reflectivity, unit));
  CANDELA_CHECK(read_key(*o, path, "transparency", m.transparency, unit));
  CANDELA_CHECK(read_key(*o, path, "ior", m.ior, positive));
  CANDELA_CHECK(read_key(*o, path, "absorption", m.absorption, color));
  CANDELA_CHECK(read_key(*o, path, "checker_size", m.checker_size, nonneg));
  CANDELA_CHECK(read_key(*o, path, "checker_color", m.checker_color, color));
  CANDELA_CHECK(read_key(*o, path, "emissive", m.emissive, color));
  CANDELA_CHECK(read_key(*o, path, "bsdf", m.bsdf, bsdf_kind));
  return m;
}

Result<bool> parse_materials(Context& c, const Json& j) {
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
  return true;
}

Result<Mat4> parse_transform(const Json& j, const std::string& path) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  const Json* matrix = member(*o, "matrix");
  const Json* rot = member(*o, "rotate");
  const Json* euler = member(*o, "rotate_euler");
  if (matrix) {
    if (o->size() != 1)
      return fail(path, "\"matrix\" cannot be combined with translate, rotate or scale");
    const std::string mp = join(path, "matrix");
    if (!matrix->is_array() || matrix->size() != 16)
      return fail(mp, "expected 16 numbers (row-major)");
    Mat4 m;
    for (size_t i = 0; i < 16; ++i) {
      if (!(*matrix)[i].is_number()) return fail(mp, "expected 16 numbers (row-major)");
      CANDELA_TRY(m.m[i / 4][i % 4], number((*matrix)[i], mp + "[" + std::to_string(i) + "]"));
    }
    return m;
  }
  if (rot && euler) return fail(path, "give either \"rotate\" or \"rotate_euler\", not both");
  Vec3 t;
  CANDELA_CHECK(read_key(*o, path, "translate", t, vec3));
  Mat4 r;
  if (rot) {
    const std::string rp = join(path, "rotate");
    CANDELA_TRY(const Json* ro, object_at(*rot, rp));
    const Json* axis = member(*ro, "axis");
    const Json* angle = member(*ro, "angle");
    if (!axis || !angle || ro->size() != 2)
      return fail(rp, "expected {\"axis\": [x, y, z], \"angle\": degrees}");
    CANDELA_TRY(const Vec3 a, nonzero_vec3(*axis, join(rp, "axis")));
    CANDELA_TRY(const float deg, number(*angle, join(rp, "angle")));
    r = rotate_axis_angle(a, deg);
  } else if (euler) {
    CANDELA_TRY(const Vec3 e, vec3(*euler, join(path, "rotate_euler")));
    r = rotate_euler_xyz(e);
  }
  Vec3 s{1, 1, 1};
  if (const Json* sc = member(*o, "scale")) {
    const std::string sp = join(path, "scale");
    if (sc->is_number()) {
      CANDELA_TRY(const float k, number(*sc, sp));
      s = {k, k, k};
    } else if (sc->is_array()) {
      CANDELA_TRY(s, vec3(*sc, sp));
    } else {
      return fail(sp, "expected a number or 3 numbers");
    }
  }
  for (auto it = o->begin(); it != o->end(); ++it)
    if (it.key() != "translate" && it.key() != "rotate" && it.key() != "rotate_euler" &&
        it.key() != "scale")
      return fail(join(path, it.key()),
                  "unknown transform key (translate, rotate, rotate_euler, scale, matrix)");
  return translate(t) * r * scale(s);
}

// Shape parameters are read into doubles-as-text for the cache key, so equal shapes share a mesh.
Result<MeshId> parse_shape(Context& c, const Json& j, const std::string& path) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  const Json* t = member(*o, "type");
  if (!t) return fail(path, "missing \"type\" (cube, sphere, plane, disk, cylinder, cone, torus)");
  CANDELA_TRY(const std::string type, string_value(*t, join(path, "type")));
  const auto segs = [](int lo) {
    return [lo](const Json& v, const std::string& p) { return integer_in(v, p, lo, kMaxSegments); };
  };
  std::ostringstream key;
  key.precision(9);
  key << type;
  scene::Mesh mesh;
  if (type == "cube") {
    c.check_keys(*o, path, {"type", "size"});
    float size = 1;
    CANDELA_CHECK(read_key(*o, path, "size", size, positive));
    key << ':' << size;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = scene::make_cube(size);
    mesh.analytic = {scene::AnalyticKind::Box, {size, size, size}};
  } else if (type == "sphere") {
    c.check_keys(*o, path, {"type", "radius", "segments", "rings"});
    float radius = 1;
    int segments = 32, rings = 16;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    CANDELA_CHECK(read_key(*o, path, "rings", rings, segs(2)));
    key << ':' << radius << ':' << segments << ':' << rings;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = scene::make_uv_sphere(radius, segments, rings);
    mesh.analytic = {scene::AnalyticKind::Sphere, {radius, radius, radius}};
  } else if (type == "plane") {
    c.check_keys(*o, path, {"type", "size_x", "size_z", "divisions"});
    float sx = 1, sz = 1;
    int divisions = 1;
    CANDELA_CHECK(read_key(*o, path, "size_x", sx, positive));
    CANDELA_CHECK(read_key(*o, path, "size_z", sz, positive));
    CANDELA_CHECK(read_key(*o, path, "divisions", divisions, segs(1)));
    key << ':' << sx << ':' << sz << ':' << divisions;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = scene::make_plane(sx, sz, divisions);
    mesh.analytic = {scene::AnalyticKind::Plane, {sx, 0, sz}};
  } else if (type == "disk") {
    c.check_keys(*o, path, {"type", "radius", "segments"});
    float radius = 0.5f;
    int segments = 64;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    key << ':' << radius << ':' << segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = scene::make_disk(radius, segments);
    mesh.analytic = {scene::AnalyticKind::Disk, {radius, 0, radius}};
  } else if (type == "cylinder" || type == "cone") {
    c.check_keys(*o, path, {"type", "radius", "height", "segments"});
    float radius = 0.5f, height = 1;
    int segments = 32;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "height", height, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    key << ':' << radius << ':' << height << ':' << segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = type == "cone" ? scene::make_cone(radius, height, segments)
                          : scene::make_cylinder(radius, height, segments);
  } else if (type == "torus") {
    c.check_keys(*o, path,
                 {"type", "major_radius", "minor_radius", "major_segments", "minor_segments"});
    float major = 1, minor = 0.25f;
    int major_segments = 48, minor_segments = 24;
    CANDELA_CHECK(read_key(*o, path, "major_radius", major, positive));
    CANDELA_CHECK(read_key(*o, path, "minor_radius", minor, positive));
    CANDELA_CHECK(read_key(*o, path, "major_segments", major_segments, segs(3)));
    CANDELA_CHECK(read_key(*o, path, "minor_segments", minor_segments, segs(3)));
    key << ':' << major << ':' << minor << ':' << major_segments << ':' << minor_segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    mesh = scene::make_torus(major, minor, major_segments, minor_segments);
  } else {
    return fail(join(path, "type"), "unknown shape \"" + type +
                                        "\" (cube, sphere, plane, disk, cylinder, cone, torus)");
  }
  const MeshId id = static_cast<MeshId>(c.scene.meshes.size());
  c.scene.meshes.push_back(std::move(mesh));
  c.shape_cache.emplace(key.str(), id);
  return id;
}

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

// environment: {"map": file, "intensity"?, "rotation_deg"?}; the file is resolved against the
// scene file's folder and decoded here, so a missing or undecodable map fails the load.
Result<scene::EnvironmentMap> parse_environment_map(Context& c, const Json& j,
                                                    const std::string& path) {
  c.check_keys(j, path, {"map", "intensity", "rotation_deg"});
  const Json* file = member(j, "map");
  if (!file) return fail(path, "missing \"map\" (an .hdr or .exr file), or give a colour");
  CANDELA_TRY(const std::string name, string_value(*file, join(path, "map")));
  float intensity = 1, rotation = 0;
  CANDELA_CHECK(read_key(j, path, "intensity", intensity, nonneg));
  CANDELA_CHECK(read_key(j, path, "rotation_deg", rotation, number));
  auto m = load_environment_map(resolve(c.base_dir, name));
  if (!m) return fail(join(path, "map"), m.error().to_string());
  m->intensity = intensity;
  m->rotation_deg = rotation;
  return std::move(*m);
}

// Fills node `id` from JSON object `j`. Messages are relative to the node ("transform.scale:
// ..."); the caller prefixes the node's path. Children are returned for the caller's stack.
// Messages about the node itself start with ": ".
Result<const Json*> parse_node(Context& c, const Json& j, NodeId id) {
  if (!j.is_object()) return fail("", std::string("expected an object, got ") + type_name(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k != "name" && k != "transform" && k != "shape" && k != "mesh" && k != "material" &&
        k != "children")
      c.warn(k + ": unknown key ignored");
  }
  scene::Node node;
  if (const Json* n = member(j, "name")) {
    CANDELA_TRY(node.name, string_value(*n, "name"));
  }
  if (const Json* t = member(j, "transform")) {
    CANDELA_TRY(node.local, parse_transform(*t, "transform"));
  }
  if (const Json* m = member(j, "material")) {
    CANDELA_TRY(const std::string name, string_value(*m, "material"));
    if (name == "default") {
      node.material = 0;
    } else {
      const auto it = c.material_ids.find(name);
      if (it == c.material_ids.end()) return fail("material", "unknown material \"" + name + "\"");
      node.material = it->second;
    }
  }
  const Json* shape = member(j, "shape");
  const Json* mesh = member(j, "mesh");
  if (shape && mesh) return fail("", "give either \"shape\" or \"mesh\", not both");
  if (shape) {
    CANDELA_TRY(node.mesh, parse_shape(c, *shape, "shape"));
  }
  if (mesh) {
    CANDELA_TRY(const std::string file, string_value(*mesh, "mesh"));
    // The OBJ's meshes hang under a child node, so this node's transform applies to them.
    const std::string ext = std::filesystem::path(file).extension().string();
    auto child = ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB"
                     ? add_gltf(c.scene, resolve(c.base_dir, file), node.material, {}, c.stats)
                     : add_obj(c.scene, resolve(c.base_dir, file), node.material, c.stats);
    if (!child) return fail("mesh", child.error().to_string());
    node.children.push_back(*child);
  }
  if (!shape && !mesh && node.material != scene::kNone)
    c.warn("material: has no effect on a node without a shape or mesh");
  const Json* children = member(j, "children");
  if (children && !children->is_array())
    return fail("children", std::string("expected an array, got ") + type_name(*children));
  c.scene.nodes[id] = std::move(node);
  return children;
}

Result<bool> parse_nodes(Context& c, const Json& j) {
  if (!j.is_array()) return fail("nodes", std::string("expected an array, got ") + type_name(j));
  // Every node's frame: where it sits under its parent, for rebuilding its path on demand.
  struct Frame {
    uint32_t parent_frame;  // kNone for a root
    uint32_t index;         // position in the parent's array
  };
  std::vector<Frame> frames;
  struct Pending {
    const Json* json;
    NodeId parent;  // kNone for a root
    uint32_t frame;
  };
  std::vector<Pending> stack;
  const auto path_of = [&](uint32_t f) {
    std::vector<uint32_t> chain;
    for (; f != scene::kNone; f = frames[f].parent_frame) chain.push_back(f);
    std::string p = "nodes[" + std::to_string(frames[chain.back()].index) + "]";
    constexpr size_t kShown = 4;  // deep paths keep their first and last levels
    for (size_t k = chain.size() - 1; k-- > 0;) {
      const size_t depth = chain.size() - 1 - k;
      if (chain.size() > 2 * kShown + 1 && depth == kShown + 1)
        p += ".(" + std::to_string(chain.size() - 2 * kShown - 1) + " more levels)";
      if (chain.size() > 2 * kShown + 1 && depth > kShown && k >= kShown) continue;
      p += ".children[" + std::to_string(frames[chain[k]].index) + "]";
    }
    return p;
  };
  const auto push_children = [&](const Json& arr, NodeId parent, uint32_t parent_frame) {
    for (size_t i = arr.size(); i-- > 0;) {
      frames.push_back({parent_frame, static_cast<uint32_t>(i)});
      stack.push_back({&arr[i], parent, static_cast<uint32_t>(frames.size() - 1)});
    }
  };
  push_children(j, scene::kNone, scene::kNone);
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const NodeId id = static_cast<NodeId>(c.scene.nodes.size());
    c.scene.nodes.emplace_back();
    if (p.parent == scene::kNone)
      c.scene.roots.push_back(id);
    else
      c.scene.nodes[p.parent].children.push_back(id);
    c.node_path = [&] { return path_of(p.frame); };
    auto children = parse_node(c, *p.json, id);
    c.node_path = nullptr;
    if (!children) {
      Error e = children.error();
      e.message = path_of(p.frame) + (e.message.starts_with(": ") ? "" : ".") + e.message;
      return e;
    }
    if (*children) push_children(**children, id, p.frame);
  }
  return true;
}

Result<scene::Scene> parse(const std::string& text, const std::string& source,
                           const std::string& base_dir, LoadStats* stats) {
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
  c.base_dir = base_dir;
  c.stats = stats;
  c.scene.materials.push_back(scene::Material{});  // index 0: the default
  c.check_keys(root, "",
               {"image", "camera", "ambient", "environment", "lights", "materials", "nodes"});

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
  if (const Json* v = member(root, "nodes"))
    if (auto r = parse_nodes(c, *v); !r) return with_file(r.error());

  const float aspect =
      static_cast<float>(c.scene.image.width) / static_cast<float>(c.scene.image.height);
  if (auto m = scene::camera_matrices(c.scene.camera, aspect); !m) return with_file(m.error());
  if (stats) {
    stats->meshes_loaded = c.scene.meshes.size();
    stats->triangles_loaded = 0;
    for (const scene::Mesh& m : c.scene.meshes) stats->triangles_loaded += m.triangle_count();
  }
  return std::move(c.scene);
}

}  // namespace

Result<scene::Scene> parse_scene_json(const std::string& text, const std::string& source,
                                      const std::string& base_dir, LoadStats* stats) {
  try {
    return parse(text, source, base_dir, stats);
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
  if (ext == ".gltf" || ext == ".glb") return load_gltf(path, options, stats);
  if (ext == ".obj") {
    // One model in a default scene: default material, camera framing it and a light.
    scene::Scene scene;
    scene.materials.push_back(scene::Material{});
    LoadStats local;
    LoadStats& s = stats ? *stats : local;
    auto node = add_obj(scene, path, scene::kNone, &s);
    if (!node) return node.error();
    scene.roots = {*node};
    scene::frame_scene_default(scene, float(scene.image.width) / float(scene.image.height));
    return scene;
  }
  try {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in || std::filesystem::is_directory(path, ec))
      return Error{path, 0, "cannot open scene file"};
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return Error{path, 0, "cannot read scene file"};
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return parse_scene_json(text.str(), path, dir.empty() ? "." : dir, stats);
  } catch (const std::exception& e) {
    return Error{path, 0, std::string("cannot load scene: ") + e.what()};
  }
}

}  // namespace candela::io
