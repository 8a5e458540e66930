// glTF import against the real corpus in ../shared/data/gltf (skipped when absent): every file
// loads or is refused with a message naming it; DamagedHelmet loads with its textures (colour,
// normal, emissive, metal-roughness, occlusion); the textured box gives identical meshes and
// textures from .gltf, .glb and embedded base64.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "io/gltf.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(CANDELA_SHARED_DATA) / "gltf";

TEST(GltfCorpus, EveryFileLoadsOrIsRefusedNamingIt) {
  if (!fs::is_directory(kCorpus)) GTEST_SKIP() << "no glTF corpus at " << kCorpus;
  size_t loaded = 0, refused = 0;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".gltf" && ext != ".glb")) continue;
    if (e.path().filename() == "DamagedHelmet.glb") continue;  // its own test below (slow)
    LoadStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    auto scene = load_gltf(e.path().string(), {}, &stats);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (scene) {
      ++loaded;
      EXPECT_FALSE(scene->materials.empty());
      EXPECT_EQ(scene->roots.size(), 1u);
    } else {
      ++refused;
      EXPECT_NE(scene.error().to_string().find(e.path().string()), std::string::npos)
          << scene.error().to_string();
      EXPECT_FALSE(scene.error().message.empty());
    }
    std::cout << (scene ? "  loaded  " : "  refused ") << fs::relative(e.path(), kCorpus).string()
              << " (" << int(ms) << " ms)" << (scene ? "" : ": " + scene.error().message) << "\n";
  }
  std::cout << loaded << " loaded, " << refused << " refused\n";
  EXPECT_GT(loaded, 20u);
}

TEST(GltfCorpus, DamagedHelmetLoadsWithItsTextures) {
  const fs::path p = kCorpus / "DamagedHelmet" / "DamagedHelmet.glb";
  if (!fs::exists(p)) GTEST_SKIP() << "missing " << p;
  LoadStats stats;
  auto scene = load_gltf(p.string(), {}, &stats);
  ASSERT_TRUE(scene) << scene.error().to_string();
  EXPECT_GE(stats.triangles_loaded, 10000u);
  ASSERT_GE(scene->materials.size(), 2u);
  const scene::Material& m = scene->materials[1];
  ASSERT_TRUE(m.metal_roughness());
  const scene::MetalRoughnessModel& mr = *m.metal_roughness();
  ASSERT_TRUE(m.color_texture.valid());
  ASSERT_TRUE(m.normal_texture.valid());
  ASSERT_TRUE(m.emissive_texture.valid());
  ASSERT_TRUE(mr.metallic_roughness_texture.valid());
  ASSERT_TRUE(mr.occlusion_texture.valid());
  EXPECT_NE(mr.metallic_roughness_texture.texture, m.color_texture.texture);
  EXPECT_NE(mr.occlusion_texture.texture, mr.metallic_roughness_texture.texture);
  EXPECT_EQ(mr.occlusion_strength, 1.0f);
  const scene::Texture& t = scene->textures[m.color_texture.texture];
  ASSERT_FALSE(t.levels.empty());
  EXPECT_GE(t.levels[0].width, 512);
  EXPECT_EQ(t.levels.back().width, 1);
  for (const std::string& w : stats.warnings) EXPECT_EQ(w.find("magenta"), std::string::npos) << w;
  ASSERT_FALSE(scene->meshes.empty());
  EXPECT_FALSE(scene->meshes[0].uvs.empty());
}

bool same_mesh(const scene::Mesh& a, const scene::Mesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.uvs == b.uvs &&
         a.indices == b.indices;
}

TEST(GltfCorpus, BoxTexturedVariantsAreIdentical) {
  const fs::path dir = kCorpus / "assimp-glTF2";
  const fs::path files[] = {dir / "BoxTextured-glTF" / "BoxTextured.gltf",
                            dir / "BoxTextured-glTF-Binary" / "BoxTextured.glb",
                            dir / "BoxTextured-glTF-Embedded" / "BoxTextured.gltf"};
  for (const auto& f : files)
    if (!fs::exists(f)) GTEST_SKIP() << "missing " << f;
  std::vector<scene::Scene> scenes;
  for (const auto& f : files) {
    auto s = load_gltf(f.string());
    ASSERT_TRUE(s) << s.error().to_string();
    scenes.push_back(std::move(*s));
  }
  ASSERT_FALSE(scenes[0].meshes.empty());
  ASSERT_FALSE(scenes[0].textures.empty());
  EXPECT_FALSE(scenes[0].meshes[0].uvs.empty());
  for (size_t k = 1; k < scenes.size(); ++k) {
    ASSERT_EQ(scenes[k].meshes.size(), scenes[0].meshes.size());
    for (size_t i = 0; i < scenes[0].meshes.size(); ++i)
      EXPECT_TRUE(same_mesh(scenes[k].meshes[i], scenes[0].meshes[i])) << files[k];
    ASSERT_EQ(scenes[k].textures.size(), scenes[0].textures.size());
    for (size_t i = 0; i < scenes[0].textures.size(); ++i) {
      const auto& a = scenes[0].textures[i].levels;
      const auto& b = scenes[k].textures[i].levels;
      ASSERT_EQ(a.size(), b.size());
      ASSERT_GT(a[0].width, 1);
      for (size_t l = 0; l < a.size(); ++l) {
        ASSERT_EQ(a[l].format, b[l].format);
        ASSERT_TRUE(scene::level_ok(a[l]) && scene::level_ok(b[l]));
        ASSERT_EQ(a[l].width * a[l].height, b[l].width * b[l].height);
        for (size_t t = 0; t < size_t(a[l].width) * size_t(a[l].height); ++t) {
          ASSERT_EQ(scene::texel_at(a[l], t).r, scene::texel_at(b[l], t).r);
          ASSERT_EQ(scene::texel_at(a[l], t).a, scene::texel_at(b[l], t).a);
        }
      }
    }
    EXPECT_EQ(scenes[k].materials.size(), scenes[0].materials.size());
    EXPECT_EQ(scenes[k].nodes.size(), scenes[0].nodes.size());
  }
}

TEST(GltfCorpus, WrongTypesAreRefusedByTheSchemaCheck) {
  const fs::path dir = kCorpus / "assimp-glTF2" / "wrongTypes";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "missing " << dir;
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".gltf") continue;
    ++n;
    auto s = load_gltf(e.path().string());
    ASSERT_FALSE(s) << e.path();
    EXPECT_EQ(s.error().message.rfind("schema: ", 0), 0u) << s.error().to_string();
  }
  EXPECT_EQ(n, 6u);
}

TEST(GltfCorpus, DracoIsRefusedNamingTheExtension) {
  const fs::path dir = kCorpus / "assimp-glTF2" / "draco";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "missing " << dir;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".gltf" && e.path().extension() != ".glb") continue;
    auto s = load_gltf(e.path().string());
    ASSERT_FALSE(s) << e.path();
    EXPECT_NE(s.error().message.find("KHR_draco_mesh_compression"), std::string::npos)
        << s.error().to_string();
  }
}

}  // namespace
}  // namespace candela::io
