// glTF assets through the rasterizer: the DamagedHelmet matches its golden image (textures,
// emissive, MSAA), and the textured box renders identically from .glb and embedded base64
// (the .gltf variant has another sampler). Skipped with a message when ../shared/data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "golden.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "raster/pipeline.h"

namespace candela::test {
namespace {

const std::string kGltf = std::string(CANDELA_SHARED_DATA) + "/gltf";

Image8 render_file(const std::string& path, int w, int h, int samples) {
  auto scene = io::load_scene_file(path);
  EXPECT_TRUE(scene) << scene.error().to_string();
  if (!scene) return {};
  auto fb = raster::make_framebuffer(w, h, false, 0, samples);
  auto st = raster::render(*scene, raster::RasterSettings{}, *fb);
  EXPECT_TRUE(st) << st.error().to_string();
  return raster::to_srgb8(*fb);
}

TEST(GltfRender, DamagedHelmetMatchesItsGoldenImage) {
  const std::string path = kGltf + "/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const Image8 image = render_file(path, 256, 192, 4);
  const std::string golden = std::string(CANDELA_GOLDEN) + "/damaged_helmet.png";
  if (updating_golden()) {
    ASSERT_TRUE(io::write_png(golden, image));
    GTEST_SKIP() << "wrote " << golden;
  }
  auto ref = io::read_png(golden);
  ASSERT_TRUE(ref) << ref.error().to_string();
  const ImageDiff d = compare(image, *ref);
  EXPECT_LE(d.rmse, 1.0);
  EXPECT_LE(d.large_fraction, 0.002);
}

TEST(GltfRender, TexturedBoxIsTheSameFromGlbAndEmbedded) {
  const std::string base = kGltf + "/assimp-glTF2/BoxTextured-glTF";
  if (!std::filesystem::exists(base)) GTEST_SKIP() << base << " is absent";
  const Image8 gltf = render_file(base + "/BoxTextured.gltf", 128, 96, 1);
  const Image8 glb =
      render_file(kGltf + "/assimp-glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", 128, 96, 1);
  const Image8 embedded =
      render_file(kGltf + "/assimp-glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", 128, 96, 1);
  // .glb and embedded share every byte of glTF content: identical pictures. The corpus's .gltf
  // variant has another sampler (MIRRORED_REPEAT / CLAMP_TO_EDGE instead of REPEAT), which the
  // filtered, mipmapped lookups near the texture's borders show, so it is only checked to be
  // textured.
  EXPECT_EQ(glb.pixels, embedded.pixels);
  // And it is textured: more than a handful of distinct colours.
  for (const Image8* image : {&gltf, &glb}) {
    std::set<uint32_t> colours;
    for (size_t i = 0; i + 2 < image->pixels.size(); i += 3)
      colours.insert(uint32_t(image->pixels[i]) << 16 | uint32_t(image->pixels[i + 1]) << 8 |
                     image->pixels[i + 2]);
    EXPECT_GT(colours.size(), 50u);
  }
}

}  // namespace
}  // namespace candela::test
