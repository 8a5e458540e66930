// Toon materials in the scene file: "model": "toon" and its keys parse to scene::ToonModel,
// and every bad value or a key of the other model is refused with the JSON path and the rule.
#include <gtest/gtest.h>

#include "io/scene_file.h"

namespace candela::io {
namespace {

Result<scene::Scene> parse_material(const std::string& material) {
  return parse_scene_json(R"({"materials": {"m": )" + material + "}}", "toon.json", ".");
}

std::string error_of(const std::string& material) {
  auto r = parse_material(material);
  return r ? std::string() : r.error().message;
}

TEST(SceneToon, ToonMaterialsParseWithTheirBandsAndTerms) {
  auto sc = parse_material(
      R"({"model": "toon", "color": [1, 0.5, 0], "bands": 4, "thresholds": [0.1, 0.4, 0.8],
          "ka": 0.5, "ks": 0.7, "shininess": 20, "specular_threshold": 0.3, "rim": 0.2,
          "rim_threshold": 0.6})");
  ASSERT_TRUE(sc) << sc.error().message;
  const scene::ToonModel* t = sc->materials[1].toon();
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->bands, 4);
  EXPECT_TRUE(t->explicit_thresholds);
  EXPECT_EQ(t->thresholds[0], 0.1f);
  EXPECT_EQ(t->thresholds[2], 0.8f);
  EXPECT_EQ(t->ka, 0.5f);
  EXPECT_EQ(t->ks, 0.7f);
  EXPECT_EQ(t->shininess, 20);
  EXPECT_EQ(t->specular_threshold, 0.3f);
  EXPECT_EQ(t->rim, 0.2f);
  EXPECT_EQ(t->rim_threshold, 0.6f);
  EXPECT_EQ(sc->materials[1].color, (Color{1, 0.5f, 0}));
  // Without thresholds the bands are even.
  auto even = parse_material(R"({"model": "toon", "bands": 5})");
  ASSERT_TRUE(even);
  EXPECT_FALSE(even->materials[1].toon()->explicit_thresholds);
  // Phong stays the default model.
  auto phong = parse_material(R"({"ks": 0.5})");
  ASSERT_TRUE(phong);
  EXPECT_NE(phong->materials[1].phong(), nullptr);
}

TEST(SceneToon, BadToonMaterialsAreRefusedWithThePath) {
  const auto refused = [](const std::string& m, const std::string& part) {
    const std::string e = error_of(m);
    EXPECT_NE(e.find(part), std::string::npos) << m << " -> \"" << e << "\"";
  };
  refused(R"({"model": "cartoon"})", R"(materials.m.model: expected "phong" or "toon")");
  refused(R"({"model": "toon", "bands": 1})", "materials.m.bands: must be between 2 and 16");
  refused(R"({"model": "toon", "bands": 17})", "materials.m.bands: must be between 2 and 16");
  refused(R"({"model": "toon", "bands": 2.5})", "materials.m.bands: expected an integer");
  refused(R"({"model": "toon", "bands": 3, "thresholds": [0.5]})",
          "materials.m.thresholds: expected 2 thresholds (one fewer than the bands)");
  refused(R"({"model": "toon", "bands": 3, "thresholds": [0.6, 0.3]})",
          "materials.m.thresholds[1]: thresholds must be strictly ascending");
  refused(R"({"model": "toon", "bands": 3, "thresholds": [0, 0.3]})",
          "materials.m.thresholds[0]: a threshold must lie strictly between 0 and 1");
  refused(R"({"model": "toon", "specular_threshold": 2})", "materials.m.specular_threshold");
  refused(R"({"model": "toon", "rim": -1})", "materials.m.rim");
  refused(R"({"model": "toon", "reflectivity": 0.5})",
          "materials.m.reflectivity: applies to Phong materials only");
  refused(R"({"bands": 4})", "materials.m.bands: applies to toon materials only");
}

}  // namespace
}  // namespace candela::io
