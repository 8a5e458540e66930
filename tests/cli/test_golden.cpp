// Golden images of every example scene (and the built-in demo) at 320x180, rendered with the
// rasterizer. Threshold: RMSE <= 1.0 over 8-bit sRGB channels and at most 0.2% of pixels off
// by more than 8 in some channel (room for libm differences in pow/sin, not for a changed
// picture). Regenerate with CANDELA_UPDATE_GOLDEN=1 after an intended change, and look at them.
#include <gtest/gtest.h>

#include <filesystem>

#include "golden.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "raster/pipeline.h"
#include "scene/demo.h"

namespace candela::test {
namespace {

constexpr double kMaxRmse = 1.0;
constexpr double kMaxLargeFraction = 0.002;

void check_golden(const scene::Scene& scene, const std::string& name) {
  auto fb = raster::make_framebuffer(320, 180);
  ASSERT_TRUE(fb);
  auto stats = raster::render(scene, raster::RasterSettings{}, *fb);
  ASSERT_TRUE(stats) << stats.error().to_string();
  const Image8 image = raster::to_srgb8(*fb);
  const std::string path = std::string(CANDELA_GOLDEN) + "/" + name + ".png";
  if (updating_golden()) {
    ASSERT_TRUE(io::write_png(path, image));
    GTEST_SKIP() << "wrote " << path;
  }
  auto golden = io::read_png(path);
  ASSERT_TRUE(golden) << golden.error().to_string();
  const ImageDiff d = compare(image, *golden);
  EXPECT_LE(d.rmse, kMaxRmse) << name;
  EXPECT_LE(d.large_fraction, kMaxLargeFraction) << name;
  if (d.rmse > kMaxRmse || d.large_fraction > kMaxLargeFraction) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / (name + "_actual.png")).string();
    (void)io::write_png(actual, image);
    ADD_FAILURE() << "rendered picture written to " << actual;
  }
}

TEST(Golden, BuiltInDemo) {
  check_golden(scene::make_demo_scene(), "demo_builtin");
}

TEST(Golden, Examples) {
  for (const char* name : {"demo", "tables", "shading", "ground"}) {
    auto scene = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/" + name + ".json");
    ASSERT_TRUE(scene) << scene.error().to_string();
    check_golden(*scene, name);
  }
}

}  // namespace
}  // namespace candela::test
