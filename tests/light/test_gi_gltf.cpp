// glTF assets through the path tracer and the photon mapper, at 128x96 (the DamagedHelmet's
// emissiveFactor is [1,1,1] with an emissive texture; BoxTextured has a base colour texture):
// - against the raster golden image (tests/golden/damaged_helmet.png, 256x192), both averaged
//   in linear light over blocks of 8x8 golden pixels: both shade by the glTF BRDF, but the
//   rasterizer has direct light and a uniform ambient term only, the GI renderers shadows and
//   interreflection, so the bounds are on what both share, where the emissive texture shows:
//   no block is near white (an emitter drawn uniformly paints the helmet white), and the block
//   luminances correlate (Pearson r >= 0.6; 0.69 path and photon when this was written, 0.64
//   while the rasterizer still approximated the BRDF by Phong lobes);
// - against their own goldens (damaged_helmet_path.png, damaged_helmet_photon.png: fixed seeds,
//   so the same picture for any thread count) within the golden tolerances of the raster one.
// - BoxTextured (its base colour the Cesium logo texture, lit by the light the loader adds):
//   block luminances against the rasterizer's picture, rendered here, r >= 0.9, and its own
//   goldens. On this convex box, alone, nothing is interreflected and the photon mapper's direct
//   light draws the path tracer's sample pairs, so the two pictures are the same.
// Skipped with a message when ../shared/data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli/golden.h"
#include "color/color_space.h"
#include "core/srgb.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "light/render_gi.h"
#include "raster/pipeline.h"

namespace candela {
namespace {

const std::string kGltf = std::string(CANDELA_SHARED_DATA) + "/gltf";
constexpr int kW = 128, kH = 96;
// BoxTextured against the rasterizer rendered here (0.974 for both when this was written).
constexpr double kBoxCorrelation = 0.9;

// Mean linear luminance of each of the 32x24 blocks of an sRGB image (any multiple of that).
std::vector<double> blocks(const Image8& im) {
  const int bw = im.width / 32, bh = im.height / 24;
  std::vector<double> b(32 * 24);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p =
          &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
      const Color c{linear_from_srgb(p[0] / 255.0f), linear_from_srgb(p[1] / 255.0f),
                    linear_from_srgb(p[2] / 255.0f)};
      b[size_t(y / bh) * 32 + size_t(x / bw)] += color::luminance(c) / (bw * bh);
    }
  return b;
}

Image8 render_gi(const std::string& file, light::GiMethod method) {
  auto scene = io::load_scene_file(file);
  EXPECT_TRUE(scene) << scene.error().to_string();
  if (!scene) return {};
  light::GiSettings g;
  g.method = method;
  g.spp = 64;
  g.photon.gather_rays = 1;
  trace::TraceImage image;
  auto st = light::render_gi(*scene, g, kW, kH, image);
  EXPECT_TRUE(st) << st.error().to_string();
  Image8 out{kW, kH, 3, {}};
  for (const Color& c : image.pixels)
    for (float v : {c.x, c.y, c.z}) out.pixels.push_back(srgb8_from_linear(v));
  return out;
}

// The rasterizer's picture of the same file at 4x the GI size (the blocks average it).
Image8 render_raster(const std::string& file) {
  auto scene = io::load_scene_file(file);
  EXPECT_TRUE(scene) << scene.error().to_string();
  if (!scene) return {};
  auto fb = raster::make_framebuffer(4 * kW, 4 * kH);
  auto st = raster::render(*scene, raster::RasterSettings{}, *fb);
  EXPECT_TRUE(st) << st.error().message;
  return raster::to_srgb8(*fb);
}

// Pearson correlation of the block luminances, and the number of near-white blocks.
double block_correlation(const Image8& image, const Image8& raster, int* white) {
  const std::vector<double> a = blocks(image), b = blocks(raster);
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  *white = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    *white += a[i] > 0.9;
    sa += a[i], sb += b[i], sab += a[i] * b[i], saa += a[i] * a[i], sbb += b[i] * b[i];
  }
  const double n = double(a.size());
  return (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
}

void check_golden(const Image8& image, const std::string& golden_name) {
  const std::string golden = std::string(CANDELA_GOLDEN) + "/" + golden_name;
  if (test::updating_golden()) {
    ASSERT_TRUE(io::write_png(golden, image));
    GTEST_SKIP() << "wrote " << golden;
  }
  auto ref = io::read_png(golden, 3);
  ASSERT_TRUE(ref) << ref.error().to_string();
  const test::ImageDiff d = test::compare(image, *ref);
  EXPECT_LE(d.rmse, 1.0);
  EXPECT_LE(d.large_fraction, 0.002);
}

void check_helmet(light::GiMethod method, const std::string& golden_name) {
  const std::string path = kGltf + "/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const Image8 image = render_gi(path, method);
  ASSERT_EQ(image.pixels.size(), size_t(kW) * kH * 3);
  auto raster = io::read_png(std::string(CANDELA_GOLDEN) + "/damaged_helmet.png", 3);
  ASSERT_TRUE(raster) << raster.error().to_string();
  int white = 0;
  const double r = block_correlation(image, *raster, &white);
  EXPECT_EQ(white, 0);
  EXPECT_GE(r, 0.6);
  check_golden(image, golden_name);
}

// BoxTextured (a cube whose base colour is the Cesium logo texture, no lights: the loader adds
// one): the GI renderers show the texture where the rasterizer does.
void check_box(light::GiMethod method, const std::string& golden_name) {
  const std::string path = kGltf + "/assimp-glTF2/BoxTextured-glTF/BoxTextured.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const Image8 image = render_gi(path, method);
  ASSERT_EQ(image.pixels.size(), size_t(kW) * kH * 3);
  int white = 0;
  const double r = block_correlation(image, render_raster(path), &white);
  EXPECT_GE(r, kBoxCorrelation) << "white blocks " << white;
  check_golden(image, golden_name);
}

TEST(GiGltf, DamagedHelmetPathTracedShowsItsEmissiveTexture) {
  check_helmet(light::GiMethod::Path, "damaged_helmet_path.png");
}

TEST(GiGltf, DamagedHelmetPhotonMappedShowsItsEmissiveTexture) {
  check_helmet(light::GiMethod::Photon, "damaged_helmet_photon.png");
}

TEST(GiGltf, BoxTexturedPathTracedShowsItsBaseColourTexture) {
  check_box(light::GiMethod::Path, "box_textured_path.png");
}

TEST(GiGltf, BoxTexturedPhotonMappedShowsItsBaseColourTexture) {
  check_box(light::GiMethod::Photon, "box_textured_photon.png");
}

}  // namespace
}  // namespace candela
