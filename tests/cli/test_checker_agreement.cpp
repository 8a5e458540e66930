// The procedural checker (shading/checker.h) draws the same squares in both renderers: a
// checkered plane with no occluders, rasterized (Phong) and ray traced (1 spp), agrees pixel by
// pixel except along the square edges (where the two sample the same boundary differently).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "golden.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "raster/pipeline.h"

namespace candela::test {
namespace {

TEST(CheckerAgreement, RasterAndRayTracerDrawTheSameSquares) {
  namespace fs = std::filesystem;
  const fs::path scene_path = fs::temp_directory_path() / "candela_checker.json";
  std::ofstream(scene_path) << R"({
    "image": {"width": 160, "height": 90, "background": [0.2, 0.3, 0.5]},
    "camera": {"eye": [0, 2, 6], "target": [0, 0, 0], "fov_y": 50},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [{"type": "directional", "direction": [0.3, -1, -0.4]}],
    "materials": {"floor": {"color": [0.9, 0.2, 0.1], "checker_size": 1, "checker_color": [0.95, 0.9, 0.3]}},
    "nodes": [{"shape": {"type": "plane", "size_x": 40, "size_z": 40}, "material": "floor"}]
  })";
  const fs::path traced = fs::temp_directory_path() / "candela_checker_traced.png";
  const std::string cmd = std::string(CANDELA_BINARY) + " render " + scene_path.string() +
                          " --renderer whitted -o " + traced.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto scene = io::load_scene_file(scene_path.string());
  ASSERT_TRUE(scene) << scene.error().to_string();
  auto fb = raster::make_framebuffer(160, 90);
  ASSERT_TRUE(raster::render(*scene, raster::RasterSettings{}, *fb));
  auto ray = io::read_png(traced.string());
  ASSERT_TRUE(ray) << ray.error().to_string();
  const ImageDiff d = compare(raster::to_srgb8(*fb), *ray);
  // Stated threshold: under 6% of pixels off by more than 8 (the square boundaries and the
  // aliased far field), where swapped squares would put about half the floor off.
  EXPECT_LT(d.large_fraction, 0.06) << "rmse " << d.rmse;
}

}  // namespace
}  // namespace candela::test
