// Texture loading (io/texture_file.h) and OBJ map_Kd: sRGB decoding, the row flip to bottom-to-top,
// mip chains, errors naming the file, a missing texture as a warning and magenta, and spot.obj
// coming out textured.
#include <gtest/gtest.h>
#include <stb/stb_image_write.h>  // libstb; linked through candela_io

#include <filesystem>
#include <fstream>

#include "core/srgb.h"
#include "io/exr_file.h"
#include "io/obj.h"
#include "io/scene_file.h"
#include "io/texture_file.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("candela_tex_" + name);
  fs::create_directories(d);
  return d;
}

// A 2x2 RGBA PNG: top row red, green; bottom row blue, grey 128 with alpha 64.
std::string write_test_png(const fs::path& dir) {
  const unsigned char px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 128, 128, 128, 64};
  const std::string p = (dir / "t.png").string();
  EXPECT_TRUE(stbi_write_png(p.c_str(), 2, 2, 4, px, 8));
  return p;
}

TEST(TextureFile, DecodesSrgbFlipsRowsAndBuildsMips) {
  const std::string p = write_test_png(temp_dir("decode"));
  auto t = load_texture(p, true);
  ASSERT_TRUE(t) << t.error().to_string();
  ASSERT_EQ(t->levels.size(), 2u);
  const auto& l = t->levels[0];
  ASSERT_EQ(l.width, 2);
  // 8-bit storage, decoded at lookup (scene/texture.h).
  EXPECT_EQ(l.format, scene::TexelFormat::Srgb8);
  // Row 0 is the bottom row of the image: blue, grey.
  EXPECT_EQ(scene::texel_at(l, 0).b, 1.0f);
  EXPECT_NEAR(scene::texel_at(l, 1).r, linear_from_srgb(128 / 255.0f), 1e-6f);
  EXPECT_NEAR(scene::texel_at(l, 1).a, 64 / 255.0f, 1e-6f);  // alpha stays linear
  EXPECT_EQ(scene::texel_at(l, 2).r, 1.0f);                  // top-left: red
  EXPECT_EQ(scene::texel_at(l, 3).g, 1.0f);
  auto linear = load_texture(p, false);
  ASSERT_TRUE(linear);
  EXPECT_EQ(linear->levels[0].format, scene::TexelFormat::Unorm8);
  EXPECT_NEAR(scene::texel_at(linear->levels[0], 1).r, 128 / 255.0f, 1e-6f);
  EXPECT_EQ(t->levels[1].width, 1);
}

// A 16-bit PNG is stored as linear half floats: each texel within half's rounding (2^-11
// relative) of its value, decoded from sRGB for a colour texture; grey fills r, g and b.
TEST(TextureFile, SixteenBitImagesAreStoredAsHalfFloats) {
  const fs::path d = temp_dir("png16");
  const std::string p = (d / "grey16.png").string();
  const std::vector<uint16_t> values = {0, 1000, 32768, 65535, 12345, 54321};
  ASSERT_TRUE(write_png16(p, 3, 2, values));
  for (const bool srgb : {true, false}) {
    auto t = load_texture(p, srgb);
    ASSERT_TRUE(t) << t.error().to_string();
    const scene::MipLevel& l = t->levels[0];
    EXPECT_EQ(l.format, scene::TexelFormat::Half);
    for (int row = 0; row < 2; ++row)
      for (int x = 0; x < 3; ++x) {
        const float v = values[size_t(row) * 3 + size_t(x)] / 65535.0f;
        const float want = srgb ? linear_from_srgb(v) : v;
        const scene::Texel got = scene::texel_at(l, size_t(1 - row) * 3 + size_t(x));  // flipped
        EXPECT_NEAR(got.r, want, want * 0x1p-11f + 1e-7f) << srgb << " " << x << "," << row;
        EXPECT_EQ(got.g, got.r);
        EXPECT_EQ(got.a, 1.0f);
      }
  }
}

TEST(TextureFile, ErrorsNameTheFile) {
  auto missing = load_texture("/nonexistent/tex.png", true);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().file, "/nonexistent/tex.png");
  const fs::path d = temp_dir("bad");
  { std::ofstream(d / "bad.png") << "not an image"; }
  auto bad = load_texture((d / "bad.png").string(), true);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().file, (d / "bad.png").string());
  const uint8_t junk[4] = {1, 2, 3, 4};
  EXPECT_FALSE(load_texture_from_memory(junk, 4, "mem", true));
  EXPECT_FALSE(load_texture_from_memory(junk, 0, "mem", true));
  // Declared size that does not match the data.
  std::ifstream in(write_test_png(d), std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  EXPECT_TRUE(load_texture_from_memory(bytes.data(), bytes.size(), "mem", true, 2, 2));
  auto wrong = load_texture_from_memory(bytes.data(), bytes.size(), "mem", true, 4, 2);
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().file, "mem");
}

TEST(TextureFile, ObjMapKdLoadsAndAMissingOneIsMagenta) {
  const fs::path d = temp_dir("obj");
  write_test_png(d);
  {
    std::ofstream(d / "m.mtl")
        << "newmtl a\nKd 1 1 1\nmap_Kd t.png\nnewmtl b\nKd 1 1 1\nmap_Kd gone.png\n";
  }
  {
    std::ofstream(d / "m.obj")
        << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
           "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 2/2\n";
  }
  scene::Scene scene;
  LoadStats stats;
  auto node = add_obj(scene, (d / "m.obj").string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(scene.materials.size(), 3u);
  ASSERT_TRUE(scene.materials[1].color_texture.valid());
  ASSERT_TRUE(scene.materials[2].color_texture.valid());
  EXPECT_EQ(scene.textures[scene.materials[1].color_texture.texture].levels[0].width, 2);
  const auto& magenta = scene.textures[scene.materials[2].color_texture.texture].levels[0];
  ASSERT_EQ(magenta.width, 1);
  EXPECT_EQ(magenta.texels[0].r, 1);
  EXPECT_EQ(magenta.texels[0].g, 0);
  bool warned = false;
  for (const auto& w : stats.warnings) warned |= w.find("gone.png") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(TextureFile, SpotObjComesOutTextured) {
  const fs::path spot = fs::path(CANDELA_SHARED_DATA) / "meshes" / "spot.obj";
  if (!fs::exists(spot)) GTEST_SKIP() << "missing " << spot;
  LoadStats stats;
  auto scene = load_scene_file(spot.string(), &stats);  // an .obj becomes a framed scene
  ASSERT_TRUE(scene) << scene.error().to_string();
  ASSERT_EQ(scene->textures.size(), 1u);
  EXPECT_GE(scene->textures[0].levels[0].width, 256);
  bool textured = false;
  for (const scene::Node& n : scene->nodes)
    if (n.mesh != scene::kNone && n.material != scene::kNone)
      textured |=
          scene->materials[n.material].color_texture.valid() && !scene->meshes[n.mesh].uvs.empty();
  EXPECT_TRUE(textured);
  EXPECT_FALSE(scene->lights.empty());
}

}  // namespace
}  // namespace candela::io
