// glTF assets through the path tracer and the photon mapper, at 128x96 (the DamagedHelmet's
// emissiveFactor is [1,1,1] with an emissive texture):
// - against the raster golden image (tests/golden/damaged_helmet.png, 256x192), both averaged
//   in linear light over blocks of 8x8 golden pixels: both shade by the glTF BRDF, but the
//   rasterizer has direct light and a uniform ambient term only, the GI renderers shadows and
//   interreflection, so the bounds are on what both share, where the emissive texture shows:
//   no block is near white (an emitter drawn uniformly paints the helmet white), and the block
//   luminances correlate (Pearson r >= 0.6; 0.69 path and photon when this was written, 0.64
//   while the rasterizer still approximated the BRDF by Phong lobes);
// - against their own goldens (damaged_helmet_path.png, damaged_helmet_photon.png: fixed seeds,
//   so the same picture for any thread count) within the golden tolerances of the raster one.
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

namespace candela {
namespace {

const std::string kGltf = std::string(CANDELA_SHARED_DATA) + "/gltf";
constexpr int kW = 128, kH = 96;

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

Image8 render_helmet(light::GiMethod method) {
  auto scene = io::load_scene_file(kGltf + "/DamagedHelmet/DamagedHelmet.glb");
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

void check_helmet(light::GiMethod method, const std::string& golden_name) {
  const std::string path = kGltf + "/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const Image8 image = render_helmet(method);
  ASSERT_EQ(image.pixels.size(), size_t(kW) * kH * 3);
  auto raster = io::read_png(std::string(CANDELA_GOLDEN) + "/damaged_helmet.png", 3);
  ASSERT_TRUE(raster) << raster.error().to_string();
  const std::vector<double> a = blocks(image), b = blocks(*raster);
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  int white = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    white += a[i] > 0.9;
    sa += a[i], sb += b[i], sab += a[i] * b[i], saa += a[i] * a[i], sbb += b[i] * b[i];
  }
  const double n = double(a.size());
  const double r = (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
  EXPECT_EQ(white, 0);
  EXPECT_GE(r, 0.6);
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

TEST(GiGltf, DamagedHelmetPathTracedShowsItsEmissiveTexture) {
  check_helmet(light::GiMethod::Path, "damaged_helmet_path.png");
}

TEST(GiGltf, DamagedHelmetPhotonMappedShowsItsEmissiveTexture) {
  check_helmet(light::GiMethod::Photon, "damaged_helmet_photon.png");
}

}  // namespace
}  // namespace candela
