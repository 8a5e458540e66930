// The JSON scene file: a full scene parses to the right values, every example loads, the demo
// file equals the built-in demo, and bad input (syntax, types, ranges, non-finite numbers,
// missing meshes, deep nesting) gives a clean error that names the line or the JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/scene_file.h"
#include "scene/demo.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

Result<scene::Scene> parse(const std::string& text, LoadStats* stats = nullptr) {
  return parse_scene_json(text, "test.json", ".", stats);
}

// The error message of parsing `text`, or "" when it parsed.
std::string error_of(const std::string& text) {
  auto r = parse(text);
  return r ? std::string() : r.error().message;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(SceneFile, FullScene) {
  const std::string text = R"({
    "image": {"width": 320, "height": 200, "background": [0.1, 0.2, 0.3]},
    "camera": {"type": "orthographic", "eye": [1, 2, 3], "target": [0, 0, 0], "up": [0, 1, 0],
               "ortho_height": 4, "near": 0.5, "far": 50},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [
      {"type": "directional", "direction": [0, -1, 0], "color": [1, 1, 1], "intensity": 2},
      {"type": "point", "position": [1, 5, 1], "attenuation": [1, 0.1, 0.01]},
      {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "inner_angle": 10, "outer_angle": 20}
    ],
    "materials": {
      "red": {"color": [1, 0, 0], "ks": 0.5, "shininess": 10, "shading": "flat", "blinn": false,
              "two_sided": true, "reflectivity": 0.3, "transparency": 0.1, "ior": 1.3},
      "unlit": {"shading": "unlit"}
    },
    "nodes": [
      {"name": "a", "shape": {"type": "cube", "size": 2}, "material": "red",
       "transform": {"translate": [1, 0, 0], "rotate": {"axis": [0, 1, 0], "angle": 90}, "scale": 2},
       "children": [
         {"name": "b", "shape": {"type": "sphere", "radius": 0.5, "segments": 8, "rings": 4},
          "transform": {"matrix": [1,0,0,0, 0,1,0,3, 0,0,1,0, 0,0,0,1]}},
         {"name": "c", "shape": {"type": "cube", "size": 2}, "material": "unlit",
          "transform": {"rotate_euler": [0, 0, 90], "scale": [1, 2, 3]}}
       ]},
      {"name": "d", "shape": {"type": "torus"}},
      {"name": "e", "shape": {"type": "plane", "size_x": 3, "size_z": 4, "divisions": 2}},
      {"name": "f", "shape": {"type": "cylinder"}},
      {"name": "g", "shape": {"type": "cone", "radius": 1, "height": 2, "segments": 5}}
    ]
  })";
  LoadStats stats;
  auto r = parse(text, &stats);
  ASSERT_TRUE(r) << r.error().to_string();
  const scene::Scene& s = *r;
  EXPECT_EQ(s.image.width, 320);
  EXPECT_EQ(s.image.height, 200);
  EXPECT_FLOAT_EQ(s.image.background.y, 0.2f);
  EXPECT_EQ(s.camera.projection, scene::Projection::Orthographic);
  EXPECT_FLOAT_EQ(s.camera.eye.z, 3);
  EXPECT_FLOAT_EQ(s.camera.ortho_height, 4);
  EXPECT_FLOAT_EQ(s.camera.near, 0.5f);
  EXPECT_FLOAT_EQ(s.ambient_light.x, 0.2f);
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_FLOAT_EQ(std::get<scene::DirectionalLight>(s.lights[0]).intensity, 2);
  EXPECT_FLOAT_EQ(std::get<scene::PointLight>(s.lights[1]).attenuation.quadratic, 0.01f);
  EXPECT_FLOAT_EQ(std::get<scene::SpotLight>(s.lights[2]).outer_angle_deg, 20);
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "default");
  const scene::Material& red = s.materials[1];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.shading, scene::ShadingMode::Flat);
  EXPECT_FALSE(red.phong()->blinn);
  EXPECT_TRUE(red.two_sided);
  EXPECT_FLOAT_EQ(red.phong()->ks, 0.5f);
  EXPECT_FLOAT_EQ(red.phong()->ior, 1.3f);
  EXPECT_EQ(s.materials[2].shading, scene::ShadingMode::Unlit);
  // The two identical cubes share a mesh: cube, sphere, torus, plane, cylinder, cone.
  EXPECT_EQ(s.meshes.size(), 6u);
  ASSERT_EQ(s.roots.size(), 5u);
  const scene::Node& a = s.nodes[s.roots[0]];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.material, 1u);
  ASSERT_EQ(a.children.size(), 2u);
  EXPECT_EQ(s.nodes[a.children[0]].name, "b");
  EXPECT_EQ(s.nodes[a.children[1]].mesh, a.mesh);
  EXPECT_EQ(a.local, translate({1, 0, 0}) * rotate_axis_angle({0, 1, 0}, 90) * scale({2, 2, 2}));
  EXPECT_FLOAT_EQ(s.nodes[a.children[0]].local.m[1][3], 3);
  EXPECT_EQ(s.nodes[a.children[1]].local, rotate_euler_xyz({0, 0, 90}) * scale({1, 2, 3}));
  EXPECT_EQ(scene::flatten(s).instances.size(), 7u);
  EXPECT_TRUE(stats.warnings.empty());
  EXPECT_EQ(stats.meshes_loaded, 6u);
}

TEST(SceneFile, EveryExampleLoads) {
  size_t count = 0;
  for (const auto& entry : fs::directory_iterator(CANDELA_EXAMPLES)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    LoadStats stats;
    auto r = load_scene_file(entry.path().string(), &stats);
    ASSERT_TRUE(r) << r.error().to_string();
    EXPECT_TRUE(stats.warnings.empty()) << stats.warnings.front();
    EXPECT_FALSE(scene::flatten(*r).instances.empty());
    // Lit by light sources, or by emissive surfaces (the Cornell boxes' area light).
    const bool emitters =
        std::any_of(r->materials.begin(), r->materials.end(), [](const scene::Material& m) {
          return m.emissive.x > 0 || m.emissive.y > 0 || m.emissive.z > 0;
        });
    EXPECT_TRUE(!r->lights.empty() || emitters);
    ++count;
  }
  EXPECT_GE(count, 4u);
}

TEST(SceneFile, DemoFileIsTheBuiltInDemo) {
  auto r = load_scene_file(std::string(CANDELA_EXAMPLES) + "/demo.json");
  ASSERT_TRUE(r) << r.error().to_string();
  const scene::Scene& f = *r;
  const scene::Scene d = scene::make_demo_scene();
  EXPECT_EQ(f.image.width, d.image.width);
  EXPECT_EQ(f.image.height, d.image.height);
  EXPECT_EQ(f.image.background, d.image.background);
  EXPECT_EQ(f.camera.eye, d.camera.eye);
  EXPECT_EQ(f.camera.target, d.camera.target);
  EXPECT_EQ(f.camera.up, d.camera.up);
  EXPECT_EQ(f.camera.fov_y_deg, d.camera.fov_y_deg);
  EXPECT_EQ(f.camera.near, d.camera.near);
  EXPECT_EQ(f.camera.far, d.camera.far);
  EXPECT_EQ(f.ambient_light, d.ambient_light);
  ASSERT_EQ(f.lights.size(), d.lights.size());
  for (size_t i = 0; i < f.lights.size(); ++i) EXPECT_EQ(f.lights[i].index(), d.lights[i].index());
  const auto& fs_ = std::get<scene::SpotLight>(f.lights[2]);
  const auto& ds = std::get<scene::SpotLight>(d.lights[2]);
  EXPECT_EQ(fs_.direction, ds.direction);
  EXPECT_EQ(fs_.outer_angle_deg, ds.outer_angle_deg);
  EXPECT_EQ(std::get<scene::PointLight>(f.lights[1]).attenuation.linear,
            std::get<scene::PointLight>(d.lights[1]).attenuation.linear);
  ASSERT_EQ(f.materials.size(), d.materials.size());
  for (size_t i = 0; i < f.materials.size(); ++i) {
    SCOPED_TRACE(d.materials[i].name);
    const scene::Material &a = f.materials[i], &b = d.materials[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.color, b.color);
    EXPECT_EQ(a.phong()->specular_color, b.phong()->specular_color);
    EXPECT_EQ(a.phong()->ka, b.phong()->ka);
    EXPECT_EQ(a.phong()->kd, b.phong()->kd);
    EXPECT_EQ(a.phong()->ks, b.phong()->ks);
    EXPECT_EQ(a.phong()->shininess, b.phong()->shininess);
    EXPECT_EQ(a.shading, b.shading);
  }
  const auto fi = scene::flatten(f).instances, di = scene::flatten(d).instances;
  ASSERT_EQ(fi.size(), di.size());
  for (size_t i = 0; i < fi.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(fi[i].material, di[i].material);
    EXPECT_EQ(f.meshes[fi[i].mesh].triangle_count(), d.meshes[di[i].mesh].triangle_count());
    EXPECT_EQ(f.meshes[fi[i].mesh].positions, d.meshes[di[i].mesh].positions);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(fi[i].world_from_object.m[r][c], di[i].world_from_object.m[r][c], 1e-6f);
  }
  // The demo shows every mode the brief asks for.
  bool flat = false, gouraud = false, phong_specular = false;
  for (const scene::Material& m : d.materials) {
    flat |= m.shading == scene::ShadingMode::Flat;
    gouraud |= m.shading == scene::ShadingMode::Gouraud;
    phong_specular |= m.shading == scene::ShadingMode::Phong && m.phong()->ks > 0.5f;
  }
  EXPECT_TRUE(flat && gouraud && phong_specular);
}

TEST(SceneFile, SyntaxErrorsCarryTheLine) {
  auto r = parse("{\n  \"image\": {\n    \"width\": 10,\n  }\n}\n");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, "test.json");
  EXPECT_EQ(r.error().line, 4);
  EXPECT_TRUE(contains(r.error().message, "syntax error")) << r.error().message;

  auto truncated = parse("{\n  \"nodes\": [\n    {\"name\": \"a\"");
  ASSERT_FALSE(truncated);
  EXPECT_EQ(truncated.error().line, 3);

  auto garbage = parse("\n\n\n  nope");
  ASSERT_FALSE(garbage);
  EXPECT_EQ(garbage.error().line, 4);

  EXPECT_FALSE(parse(""));
  EXPECT_TRUE(contains(error_of("[1, 2]"), "top level"));
}

TEST(SceneFile, WrongTypesNameTheJsonPath) {
  const std::string e1 = error_of(R"({"nodes": [{}, {"transform": {"scale": "big"}}]})");
  EXPECT_TRUE(contains(e1, "nodes[1].transform.scale:")) << e1;
  const std::string e2 = error_of(R"({"camera": {"eye": [1, 2]}})");
  EXPECT_TRUE(contains(e2, "camera.eye: expected 3 numbers")) << e2;
  const std::string e3 = error_of(R"({"nodes": [{"shape": {"type": "teapot"}}]})");
  EXPECT_TRUE(contains(e3, "nodes[0].shape.type:")) << e3;
  const std::string e4 =
      error_of(R"({"nodes": [{"shape": {"type": "cube"}, "material": "gold"}]})");
  EXPECT_TRUE(contains(e4, "nodes[0].material: unknown material \"gold\"")) << e4;
  const std::string e5 =
      error_of(R"({"nodes": [{"children": [{}, {"transform": {"translate": [0, "1", 0]}}]}]})");
  EXPECT_TRUE(contains(e5, "nodes[0].children[1].transform.translate: expected 3 numbers")) << e5;
  const std::string e6 = error_of(R"({"lights": [{"type": "area"}]})");
  EXPECT_TRUE(contains(e6, "lights[0].type:")) << e6;
  const std::string e7 = error_of(R"({"materials": {"m": {"shading": "toon"}}})");
  EXPECT_TRUE(contains(e7, "materials.m.shading:")) << e7;
  const std::string e8 = error_of(R"({"nodes": [{"transform": {"matrix": [1, 2, 3]}}]})");
  EXPECT_TRUE(contains(e8, "nodes[0].transform.matrix: expected 16 numbers")) << e8;
  const std::string e9 =
      error_of(R"({"nodes": [{"transform": {"matrix": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1],
                                                             "translate": [1, 0, 0]}}]})");
  EXPECT_TRUE(contains(e9, "cannot be combined")) << e9;
  const std::string e10 = error_of(R"({"nodes": [7]})");
  EXPECT_TRUE(contains(e10, "nodes[0]: expected an object")) << e10;
  const std::string e11 =
      error_of(R"({"nodes": [{"shape": {"type": "sphere", "segments": 2.5}}]})");
  EXPECT_TRUE(contains(e11, "nodes[0].shape.segments: expected an integer")) << e11;
  const std::string e12 = error_of(R"({"materials": {"m": {"ks": -1}}})");
  EXPECT_TRUE(contains(e12, "materials.m.ks:")) << e12;
  const std::string e13 = error_of(R"({"nodes": [{"shape": {"type": "cube"}, "mesh": "a.obj"}]})");
  EXPECT_TRUE(contains(e13, "nodes[0]: give either")) << e13;
}

TEST(SceneFile, ImageSizeIsChecked) {
  for (const char* w : {"0", "-5", "100000", "1e10", "12.5", "\"wide\""}) {
    const std::string e = error_of(std::string(R"({"image": {"width": )") + w + "}}");
    EXPECT_TRUE(contains(e, "image.width")) << w << ": " << e;
  }
  EXPECT_TRUE(contains(error_of(R"({"image": {"height": 0}})"), "image.height"));
  EXPECT_TRUE(parse(R"({"image": {"width": 16384, "height": 1}})"));
}

TEST(SceneFile, NonFiniteNumbersAreErrors) {
  // nlohmann 3.11 refuses numbers beyond double range while parsing; the line is found.
  auto r1 = parse("{\"camera\":\n {\"eye\": [0, 0, 1e999]}}");
  ASSERT_FALSE(r1);
  EXPECT_EQ(r1.error().line, 2);
  EXPECT_TRUE(contains(r1.error().message, "not a finite number: 1e999")) << r1.error().message;
  const std::string e2 = error_of(R"({"nodes": [{"transform": {"scale": -1e999}}]})");
  EXPECT_TRUE(contains(e2, "not a finite number")) << e2;
  const std::string e3 = error_of(R"({"ambient": [1e39, 0, 0]})");  // finite double, not a float
  EXPECT_TRUE(contains(e3, "ambient[0]")) << e3;
}

TEST(SceneFile, BadCameraIsAnError) {
  const std::string e1 =
      error_of(R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]}})");
  EXPECT_TRUE(contains(e1, "parallel")) << e1;
  EXPECT_TRUE(contains(error_of(R"({"camera": {"near": 5, "far": 1}})"), "near"));
  EXPECT_TRUE(contains(error_of(R"({"camera": {"fov_y": 180}})"), "fov"));
  EXPECT_TRUE(contains(error_of(R"({"camera": {"type": "fisheye"}})"), "camera.type"));
}

TEST(SceneFile, UnknownKeysAreWarnings) {
  LoadStats stats;
  auto r = parse(
      R"({"colour": 1, "image": {"depth": 3}, "nodes": [{"shape": {"type": "cube", "sides": 6},
                   "visible": false}]})",
      &stats);
  ASSERT_TRUE(r) << r.error().to_string();
  ASSERT_EQ(stats.warnings.size(), 4u);
  EXPECT_TRUE(contains(stats.warnings[0], "colour"));
  EXPECT_TRUE(contains(stats.warnings[1], "image.depth"));
  EXPECT_TRUE(contains(stats.warnings[2], "nodes[0].visible"));
  EXPECT_TRUE(contains(stats.warnings[3], "nodes[0].shape.sides"));
}

TEST(SceneFile, MeshFilesLoadRelativeToTheSceneFile) {
  const fs::path dir = fs::temp_directory_path() / "candela_test_scene_mesh";
  fs::remove_all(dir);
  fs::create_directories(dir / "models");
  std::ofstream(dir / "models" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "scene.json") << R"({"materials": {"m": {}}, "nodes": [
      {"mesh": "models/tri.obj", "material": "m", "transform": {"translate": [0, 0, -2]}}]})";
  LoadStats stats;
  auto r = load_scene_file((dir / "scene.json").string(), &stats);
  ASSERT_TRUE(r) << r.error().to_string();
  const auto inst = scene::flatten(*r).instances;
  ASSERT_EQ(inst.size(), 1u);
  EXPECT_EQ(inst[0].material, 1u);
  EXPECT_FLOAT_EQ(inst[0].world_from_object.m[2][3], -2);
  EXPECT_EQ(stats.triangles_loaded, 1u);

  std::ofstream(dir / "missing.json")
      << R"({"nodes": [{"name": "x"}, {"mesh": "models/nope.obj"}]})";
  auto m = load_scene_file((dir / "missing.json").string());
  ASSERT_FALSE(m);
  EXPECT_TRUE(contains(m.error().message, "nodes[1].mesh:")) << m.error().message;
  EXPECT_TRUE(contains(m.error().message, "nope.obj")) << m.error().message;
  EXPECT_EQ(m.error().file, (dir / "missing.json").string());
}

TEST(SceneFile, MissingSceneFileIsAnError) {
  auto r = load_scene_file("/nonexistent/scene.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, "/nonexistent/scene.json");
}

// 10,000 levels of children: both the JSON parser and our walk must cope (nlohmann 3.11 and
// parse_nodes are iterative), and an error at the bottom still names a readable path.
TEST(SceneFile, DeepNestingWorks) {
  constexpr int kDepth = 10000;
  std::string text = R"({"nodes": [)";
  for (int i = 0; i < kDepth; ++i)
    text +=
        R"({"shape": {"type": "cube"}, "transform": {"translate": [0.001, 0, 0]}, "children": [)";
  text += "]}";
  for (int i = 1; i < kDepth; ++i) text += "]}";
  text += "]}";
  auto r = parse(text);
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->nodes.size(), static_cast<size_t>(kDepth));
  EXPECT_EQ(r->meshes.size(), 1u);
  const auto flat = scene::flatten(*r);
  EXPECT_EQ(flat.instances.size(), static_cast<size_t>(kDepth));

  std::string bad = R"({"nodes": [)";
  for (int i = 0; i < kDepth; ++i) bad += R"({"children": [)";
  bad += R"({"shape": 5})";
  for (int i = 0; i < kDepth; ++i) bad += "]}";
  bad += "]}";
  const std::string e = error_of(bad);
  EXPECT_TRUE(contains(e, "more levels")) << e.substr(0, 300);
  EXPECT_TRUE(contains(e, ".shape: expected an object")) << e.substr(0, 300);
  EXPECT_LT(e.size(), 400u);

  // Deeper than anything sensible, as raw brackets: still no crash.
  std::string brackets(200000, '[');
  EXPECT_FALSE(parse(brackets));
}

}  // namespace
TEST(SceneFile, ColoursAsHsvHslAndCieChromaticity) {
  auto s = parse(R"({"materials": {
      "red": {"color": {"hsv": [0, 1, 1]}},
      "green": {"color": {"hsl": [120, 1, 0.25]}},
      "white": {"color": {"xyY": [0.3127, 0.3290, 1]}},
      "xyz": {"color": {"XYZ": [0.4124, 0.2126, 0.0193]}}}})");
  ASSERT_TRUE(s) << s.error().to_string();
  const auto find = [&](const std::string& name) {
    for (const scene::Material& m : s->materials)
      if (m.name == name) return m.color;
    ADD_FAILURE() << name;
    return Color{};
  };
  EXPECT_EQ(find("red"), (Color{1, 0, 0}));
  const Color g = find("green");
  EXPECT_NEAR(g.x, 0, 1e-6f);
  EXPECT_NEAR(g.y, 0.5f, 1e-6f);
  const Color w = find("white");  // D65 at Y = 1 is sRGB white
  EXPECT_NEAR(w.x, 1, 2e-3f);
  EXPECT_NEAR(w.y, 1, 2e-3f);
  EXPECT_NEAR(w.z, 1, 2e-3f);
  const Color r = find("xyz");  // the sRGB red primary's tristimulus values
  EXPECT_NEAR(r.x, 1, 1e-3f);
  EXPECT_NEAR(r.y, 0, 1e-3f);
  EXPECT_NEAR(r.z, 0, 1e-3f);
  EXPECT_TRUE(contains(error_of(R"({"materials": {"m": {"color": {"hsv": [400, 1, 1]}}}})"),
                       "materials.m.color.hsv"));
  EXPECT_TRUE(contains(error_of(R"({"materials": {"m": {"color": {"xyY": [0.5, 0, 1]}}}})"),
                       "chromaticity"));
  EXPECT_TRUE(contains(error_of(R"({"materials": {"m": {"color": {"lab": [1, 2, 3]}}}})"),
                       "unknown colour form"));
  EXPECT_TRUE(
      contains(error_of(R"({"materials": {"m": {"color": {"hsv": [0, 1, 1], "hsl": [0, 1, 1]}}}})"),
               "expected [r, g, b]"));
}

}  // namespace candela::io
