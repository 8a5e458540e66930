// The "path" shape of a node: an SVG path's fill as a flat mesh (docs/tessellation.md).
// JSON in: {"type": "path", "d": SVG path data, "fill_rule": nonzero | evenodd | positive |
// negative | abs_geq_two, "curve_segments": pieces per curve}. The path data is read by the SVG
// reader's parser (svg_path.cpp: arcs and quadratics become cubics), each cubic is split into
// curve_segments chords at equal parameter steps, and the contours are tessellated under the
// rule (scene/tessellate.h). Out: a Mesh in the plane y = 0 with the path's (x, y) at (x, 0, y)
// (so a drawing seen from above with -z up on screen reads as it does in SVG), facing +y,
// normals +y, uvs = (x, y). Contours with non-finite points are dropped with a warning; data
// the parser refuses, or a polygon the tessellator refuses, is an error naming the key.
#include <sstream>

#include "io/scene_json.h"
#include "io/svg_detail.h"
#include "scene/tessellate.h"

namespace candela::io::scene_json {

using scene::Vec2d;
namespace {

// Chords per cubic: 1 (the control polygon's ends only) to 256 (far below a pixel for any
// curve a scene file draws at a sensible scale).
constexpr int kMaxCurveSegments = 256;

struct RuleName {
  const char* name;
  scene::FillRule rule;
};
constexpr RuleName kRuleNames[] = {{"nonzero", scene::FillRule::NonZero},
                                   {"evenodd", scene::FillRule::EvenOdd},
                                   {"positive", scene::FillRule::Positive},
                                   {"negative", scene::FillRule::Negative},
                                   {"abs_geq_two", scene::FillRule::AbsGeqTwo}};

Vec2d bezier(Vec2d p0, Vec2d p1, Vec2d p2, Vec2d p3, double t) {
  const double s = 1 - t;
  return p0 * (s * s * s) + p1 * (3 * s * s * t) + p2 * (3 * s * t * t) + p3 * (t * t * t);
}

}  // namespace

Result<scene::Mesh> parse_path_shape(Context& c, const Json& o, const std::string& path,
                                     std::string& key) {
  c.check_keys(o, path, {"type", "d", "fill_rule", "curve_segments"});
  const Json* d = member(o, "d");
  if (!d) return fail(path, "missing \"d\" (SVG path data)");
  CANDELA_TRY(const std::string data, string_value(*d, join(path, "d")));
  std::string rule_name = "nonzero";
  CANDELA_CHECK(read_key(o, path, "fill_rule", rule_name, string_value));
  const RuleName* rule = nullptr;
  for (const RuleName& r : kRuleNames)
    if (rule_name == r.name) rule = &r;
  if (!rule)
    return fail(join(path, "fill_rule"),
                "unknown fill rule \"" + rule_name +
                    "\" (nonzero, evenodd, positive, negative, abs_geq_two)");
  int pieces = 16;
  CANDELA_CHECK(read_key(
      o, path, "curve_segments", pieces,
      [](const Json& v, const std::string& p) { return integer_in(v, p, 1, kMaxCurveSegments); }));
  std::ostringstream k;
  k << "path:" << rule_name << ':' << pieces << ':' << data;
  key = k.str();

  svg_detail::PathBuilder b;
  b.budget = c.budget;
  b.file = c.source;
  if (const std::string err = svg_detail::parse_path_data(data.c_str(), b); !err.empty())
    return fail(join(path, "d"), "path data: " + err);
  if (!b.finish()) return *b.over_budget;
  std::vector<std::vector<Vec2d>> rings;
  for (const scene::Contour& contour : b.contours) {
    std::vector<Vec2d>& ring = rings.emplace_back(1, contour.start);
    for (const scene::PathSegment& s : contour.segments) {
      if (s.kind == scene::PathSegment::Kind::Line) {
        ring.push_back(s.to);
        continue;
      }
      const Vec2d p0 = ring.back();
      for (int i = 1; i <= pieces; ++i)
        ring.push_back(i == pieces ? s.to : bezier(p0, s.c1, s.c2, s.to, double(i) / pieces));
    }
  }
  auto t = scene::tessellate(rings, rule->rule);
  if (!t) return fail(join(path, "d"), t.error().message);
  if (t->contours_dropped)
    c.warn(join(path, "d") + ": " + std::to_string(t->contours_dropped) +
           " contours with non-finite or huge coordinates dropped");
  const uint64_t bytes = t->vertices.size() * (2 * sizeof(Vec3) + sizeof(Vec2)) +
                         t->triangles.size() * 3 * sizeof(uint32_t);
  if (auto ok = c.budget->charge(
          bytes, c.source,
          path + ": path of " + std::to_string(t->triangles.size()) + " triangles");
      !ok) {
    Error e = ok.error();
    e.file.clear();  // the top level adds the file; the message starts with the path
    return e;
  }
  scene::Mesh mesh;
  for (const Vec2d p : t->vertices) {
    mesh.positions.push_back({float(p.x), 0, float(p.y)});
    mesh.normals.push_back({0, 1, 0});
    mesh.uvs.push_back({float(p.x), float(p.y)});
  }
  // Counter-clockwise in (x, y) is clockwise seen from +y once y becomes z: swap two corners.
  for (const auto& tri : t->triangles)
    mesh.indices.insert(mesh.indices.end(), {tri[0], tri[2], tri[1]});
  return mesh;
}

}  // namespace candela::io::scene_json
