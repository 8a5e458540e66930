// The scene file's "path" shape (io/scene_json_path.cpp): an SVG path's fill as a flat mesh
// facing +y, with the area each winding rule gives (exact for straight edges, within the chord
// error for curves), and bad input refused with the JSON path named.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/scene_file.h"

namespace candela::io {
namespace {

Result<scene::Scene> parse_shape(const std::string& shape) {
  return parse_scene_json(R"({"nodes": [{"name": "p", "shape": )" + shape + "}]}", "test.json", ".",
                          nullptr);
}

// The mesh's area seen from +y; every triangle must face +y and lie in y = 0.
double area_facing_up(const scene::Mesh& m) {
  double area = 0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
               c = m.positions[m.indices[3 * t + 2]];
    EXPECT_EQ(a.y, 0);
    const double up = double(cross(b - a, c - a).y);
    EXPECT_GT(up, 0) << "triangle " << t;
    area += 0.5 * up;
  }
  return area;
}

double path_area(const std::string& d, const std::string& rule) {
  auto s = parse_shape(R"({"type": "path", "d": ")" + d + R"(", "fill_rule": ")" + rule + "\"}");
  EXPECT_TRUE(s) << (s ? "" : s.error().to_string());
  if (!s || s->meshes.size() != 1) return -1;
  return area_facing_up(s->meshes[0]);
}

TEST(ScenePathShape, WindingRulesGiveTheirAreas) {
  const std::string framed = "M 0 0 H 10 V 10 H 0 Z M 2 2 H 8 V 8 H 2 Z";  // both one sense
  EXPECT_EQ(path_area(framed, "nonzero"), 100);
  EXPECT_EQ(path_area(framed, "evenodd"), 64);
  EXPECT_EQ(path_area(framed, "abs_geq_two"), 36);
  // In SVG's y-down axes "H 10 V 10" turns clockwise on screen: the positive sense here.
  EXPECT_EQ(path_area(framed, "positive"), 100);
  EXPECT_EQ(path_area(framed, "negative"), 0);
  // Arcs become cubics and cubics chords: a circle of radius 5 within 0.5% of its area.
  const double circle = path_area("M 0 5 A 5 5 0 1 0 10 5 A 5 5 0 1 0 0 5 Z", "nonzero");
  EXPECT_NEAR(circle, 25 * std::numbers::pi, 0.005 * 25 * std::numbers::pi);
}

TEST(ScenePathShape, BadInputNamesTheKey) {
  auto error = [](const std::string& shape) {
    auto s = parse_shape(shape);
    return s ? std::string() : s.error().message;
  };
  EXPECT_NE(error(R"({"type": "path"})").find("missing \"d\""), std::string::npos);
  EXPECT_NE(error(R"({"type": "path", "d": "M 0 0 L 1 1 X"})").find("shape.d: path data"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "path", "d": "M 0 0 H 1 V 1 Z", "fill_rule": "odd"})")
                .find("unknown fill rule"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "path", "d": "M 0 0 H 1 V 1 Z", "curve_segments": 0})"),
            std::string());
  EXPECT_NE(error(R"({"type": "path", "d": 5})"), std::string());
}

}  // namespace
}  // namespace candela::io
