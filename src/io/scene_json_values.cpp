// Typed JSON values of the scene file: a JSON value and its path in, a checked float, int,
// vector, colour, boolean or string out (an Error naming the path otherwise). Every number must
// be finite and within float range (1e999 parses as infinity; 1e39 does not fit a float).
#include <cfloat>
#include <cmath>

#include "color/color_space.h"
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

Error fail(const std::string& path, const std::string& message) {
  return Error{"", 0, path + ": " + message};
}
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const char* type_name(const Json& v) {
  return v.type_name();
}

void Context::warn(const std::string& message) {
  if (stats) stats->warnings.push_back(node_path ? node_path() + "." + message : message);
}

void Context::check_keys(const Json& obj, const std::string& path,
                         std::initializer_list<const char*> known) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool found = false;
    for (const char* k : known) found |= it.key() == k;
    if (!found) warn(join(path, it.key()) + ": unknown key ignored");
  }
}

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

// [r, g, b] linear; or one of {"hsv": [h, s, v]}, {"hsl": [h, s, l]} (hue in degrees, the
// rest in [0, 1], on the linear values), {"xyY": [x, y, Y]} (CIE 1931 chromaticity and
// luminance) and {"XYZ": [X, Y, Z]}, converted to linear sRGB (color/color_space.h).
Result<Color> color(const Json& v, const std::string& path) {
  Color c;
  if (v.is_object()) {
    if (v.size() != 1)
      return fail(path, "expected [r, g, b] or one of {\"hsv\"|\"hsl\"|\"xyY\"|\"XYZ\": [...]}");
    const std::string key = v.begin().key(), at = join(path, key);
    CANDELA_TRY(const Vec3 t, vec3(v.begin().value(), at));
    const auto unit = [&](float x) { return x >= 0 && x <= 1; };
    if (key == "hsv" || key == "hsl") {
      if (!(t.x >= 0 && t.x < 360) || !unit(t.y) || !unit(t.z))
        return fail(at, "expected hue in [0, 360) and the others in [0, 1]");
      c = key == "hsv" ? color::rgb_from_hsv({t.x, t.y, t.z})
                       : color::rgb_from_hsl({t.x, t.y, t.z});
    } else if (key == "xyY") {
      if (!(t.y > 0) || t.x < 0 || t.z < 0 || t.x + t.y > 1)
        return fail(at, "expected a chromaticity x, y >= 0 with y > 0 and x + y <= 1, and Y >= 0");
      c = color::linear_srgb_from_xyz(color::xyz_from_xyy(t));
    } else if (key == "XYZ") {
      if (t.x < 0 || t.y < 0 || t.z < 0) return fail(at, "tristimulus values must not be negative");
      c = color::linear_srgb_from_xyz(t);
    } else {
      return fail(path, "unknown colour form \"" + key + "\" (expected hsv, hsl, xyY or XYZ)");
    }
    // Outside the sRGB gamut a component comes out negative: clip it, as a display would.
    c = {std::max(c.x, 0.0f), std::max(c.y, 0.0f), std::max(c.z, 0.0f)};
    return c;
  }
  CANDELA_TRY(c, vec3(v, path));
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

Result<float> nonneg(const Json& v, const std::string& p) {
  return number_in(v, p, 0, FLT_MAX, "zero or more");
}
Result<float> positive(const Json& v, const std::string& p) {
  return number_in(v, p, FLT_MIN, FLT_MAX, "greater than zero");
}
Result<float> unit(const Json& v, const std::string& p) {
  return number_in(v, p, 0, 1, "between 0 and 1");
}

}  // namespace candela::io::scene_json
