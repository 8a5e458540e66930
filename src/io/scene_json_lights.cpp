// The scene file's "lights": one JSON object in, a scene::Light out (directional, point or spot;
// spot angles in degrees, inner <= outer; attenuation [constant, linear, quadratic] >= 0).
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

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

}  // namespace candela::io::scene_json
