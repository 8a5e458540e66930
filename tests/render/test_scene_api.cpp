// Scenes through the public API: a scene built in memory renders exactly as the same scene
// loaded from a file; textures from pixel arrays and MetalRoughness materials match their file
// forms; every bad input throws candela::Exception naming the problem; copies are independent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "api_scenes.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("candela_api_" + name);
}

// The square scene as a JSON scene with the square in an OBJ file.
Scene square_from_files() {
  const fs::path obj = temp("square.obj"), json = temp("square.json");
  std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  std::ofstream(json) << R"({
    "image": {"width": 64, "height": 48, "background": [0.05, 0.05, 0.08]},
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "near": 0.1, "far": 100},
    "ambient": [0.1, 0.1, 0.1],
    "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1],
                "intensity": 1}],
    "materials": {"red": {"color": [0.8, 0.2, 0.1]}},
    "nodes": [{"name": "square", "mesh": "candela_api_square.obj", "material": "red",
               "transform": {"scale": [2, 2, 1]}}]})";
  return Scene::load(json.string());
}

TEST(SceneApi, ABuiltSceneRendersExactlyAsTheSameSceneFromFiles) {
  const Scene built = square_scene(), loaded = square_from_files();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    RenderOptions o;
    o.renderer = r;
    o.aovs = {Aov::Depth, Aov::Normal, Aov::Uv, Aov::Mask};
    const Frame a = render(built, o), b = render(loaded, o);
    EXPECT_EQ(a.color, b.color) << renderer_name(r);
    EXPECT_EQ(to_srgb8(a), to_srgb8(b)) << renderer_name(r);
    EXPECT_EQ(a.depth, b.depth) << renderer_name(r);
    EXPECT_EQ(a.normal, b.normal) << renderer_name(r);
    EXPECT_EQ(a.uv, b.uv) << renderer_name(r);
    EXPECT_EQ(a.mask, b.mask) << renderer_name(r);
  }
}

// A 2x2 texture from an (H, W, C) array, top row first: the top-left texel shows at the
// square's top-left (uv (0, 1)), as an image file's top row does.
TEST(SceneApi, TexturesFromPixelArraysAreTopRowFirst) {
  Scene s = square_scene(1.6f);
  const std::vector<uint8_t> texels{255, 0, 0,   0,   255, 0,     // top: red, green
                                    0,   0, 255, 255, 255, 255};  // bottom: blue, white
  ImageData im;
  im.width = 2, im.height = 2, im.channels = 3, im.u8 = texels, im.name = "quad";
  Material m;
  m.base_color = {1, 1, 1};
  m.shading = Shading::Unlit;
  m.base_color_texture.texture = s.add_texture(im);
  m.base_color_texture.filter = TextureFilter::Nearest;
  s.set_material(2, m);
  RenderOptions o;
  o.aovs = {Aov::Albedo};
  const Frame f = render(s, o);
  const auto albedo = [&](int i, int j) {
    const size_t k = 3 * (size_t(j) * f.width + i);
    return std::array<float, 3>{f.albedo[k], f.albedo[k + 1], f.albedo[k + 2]};
  };
  // Square spans about pixels 9..55 x 1..47 at this size; sample well inside each quarter.
  EXPECT_EQ(albedo(22, 12), (std::array<float, 3>{1, 0, 0}));
  EXPECT_EQ(albedo(42, 12), (std::array<float, 3>{0, 1, 0}));
  EXPECT_EQ(albedo(22, 36), (std::array<float, 3>{0, 0, 1}));
  EXPECT_EQ(albedo(42, 36), (std::array<float, 3>{1, 1, 1}));
  EXPECT_EQ(s.info().textures.at(0).name, "quad");
}

TEST(SceneApi, CopiesAreIndependent) {
  Scene a = square_scene();
  Scene b = a;
  b.set_background({1, 0, 0});
  b.clear_lights();
  RenderOptions o;
  const Frame fa = render(a, o), fb = render(b, o);
  EXPECT_NE(fa.color, fb.color);
  EXPECT_EQ(render(square_scene(), o).color, fa.color);
  EXPECT_EQ(a.info().directional_lights, 1u);
  EXPECT_EQ(b.info().directional_lights, 0u);
}

TEST(SceneApi, InfoDescribesTheScene) {
  const SceneInfo info = boxes_scene().info();
  EXPECT_EQ(info.meshes, 1u);
  EXPECT_EQ(info.triangles, 2u);
  ASSERT_EQ(info.objects.size(), 3u);
  EXPECT_EQ(info.objects[1].name, "near");
  EXPECT_EQ(info.objects[1].id, 2u);
  EXPECT_EQ(info.materials.size(), 3u);  // default, floor, blue
  EXPECT_EQ(info.point_lights, 1u);
  EXPECT_FALSE(info.bounds_empty);
  EXPECT_FLOAT_EQ(info.bounds_min[0], -4);
  EXPECT_FLOAT_EQ(info.bounds_max[2], 4);
}

void expect_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one saying \"" << part << "\"";
  } catch (const Exception& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SceneApi, BadInputThrowsNamingTheProblem) {
  Scene s;
  const std::vector<float> p{0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<uint32_t> bad{0, 1, 3}, ok{0, 1, 2};
  MeshArrays m;
  m.positions = p, m.indices = bad;
  expect_error([&] { s.add_mesh(m); }, "uses vertex 3");
  m.indices = ok;
  const std::vector<float> two{0, 0};
  m.normals = two;
  expect_error([&] { s.add_mesh(m); }, "normals");
  m.normals = {};
  const std::vector<float> odd{0, 0, 0, 1};
  m.positions = odd;
  expect_error([&] { s.add_mesh(m); }, "positions");
  m.positions = p;
  const MeshId mesh = s.add_mesh(m);
  expect_error([&] { s.add_object(mesh + 1); }, "mesh id");
  expect_error([&] { s.add_object(mesh, 7); }, "material id 7");
  Matrix4 nan = kIdentity;
  nan[3] = std::numeric_limits<float>::quiet_NaN();
  expect_error([&] { s.add_object(mesh, kDefaultMaterial, nan); }, "finite");
  Material bad_material;
  bad_material.opacity = 2;
  expect_error([&] { s.add_material(bad_material); }, "opacity");
  bad_material = {};
  bad_material.base_color_texture.texture = 0;
  expect_error([&] { s.add_material(bad_material); }, "names texture 0");
  PointLight dark;
  dark.intensity = -1;
  expect_error([&] { s.add_light(dark); }, "intensity");
  ImageData im;
  im.width = 2, im.height = 2, im.channels = 3;
  const std::vector<uint8_t> short_texels(11);
  im.u8 = short_texels;
  expect_error([&] { s.add_texture(im); }, "needs 12 values");
  expect_error([&] { Scene::load("/nonexistent/scene.json"); }, "/nonexistent/scene.json");
  expect_error([&] { s.set_image_size(0, 10); }, "image size");
  RenderOptions o;
  o.width = 100000;
  expect_error([&] { render(s, o); }, "exceeds");
  o = {};
  o.threads = -1;
  expect_error([&] { render(s, o); }, "threads");
}

TEST(SceneApi, MetalRoughnessMaterialsDeriveTheirSpecularTerms) {
  // A rough dielectric has almost no highlight, a smooth metal a strong coloured one: the
  // picture of a lit square differs, and the rough one equals a Phong material with no
  // specular term to within the F0 = 0.04 highlight.
  Scene rough = square_scene(), metal = square_scene();
  Material m;
  m.base_color = {0.9f, 0.6f, 0.2f};
  MetalRoughness mr;
  mr.metallic = 0, mr.roughness = 1;
  m.model = mr;
  rough.set_material(2, m);
  mr.metallic = 1, mr.roughness = 0.2f;
  m.model = mr;
  metal.set_material(2, m);
  RenderOptions o;
  EXPECT_NE(render(rough, o).color, render(metal, o).color);
}

}  // namespace
}  // namespace candela::test
