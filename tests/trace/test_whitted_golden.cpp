// Golden images of the Whitted examples (whitted.json; bunny_glass.json where ../shared/data
// holds the bunny) at 320x180, 4 samples per pixel, seed 0, box filter, 2 threads (the picture is
// the same for any thread count). Metric (tests/cli/golden.h): RMSE over the 8-bit sRGB channels
// at most 1.0, and at most 0.2% of pixels with some channel off by more than 8.
// CANDELA_UPDATE_GOLDEN=1 rewrites tests/golden/whitted*.png instead of comparing.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/golden.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "trace/render.h"

using namespace candela;
using namespace candela::trace;

namespace {

constexpr double kMaxRmse = 1.0;
constexpr double kMaxLargeFraction = 0.002;

// bunny_glass.json names the bunny in ../shared/data, outside the examples folder.
void check_whitted_golden(const std::string& example, const std::string& golden_name,
                          bool allow_outside_paths = false) {
  const std::string scene_path = std::string(CANDELA_EXAMPLES) + "/" + example;
  io::LoadOptions options;
  options.allow_outside_paths = allow_outside_paths;
  auto sc = io::load_scene_file(scene_path, options);
  if (!sc) GTEST_SKIP() << scene_path << ": " << sc.error().to_string();
  TraceSettings s;
  s.spp = 4;
  s.threads = 2;
  TraceImage img;
  auto r = render_trace(*sc, s, 320, 180, img);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const Image8 image = to_srgb8(img);
  const std::string path = std::string(CANDELA_GOLDEN) + "/" + golden_name + ".png";
  if (test::updating_golden()) {
    ASSERT_TRUE(io::write_png(path, image));
    GTEST_SKIP() << "wrote " << path;
  }
  auto golden = io::read_png(path);
  ASSERT_TRUE(golden) << golden.error().to_string();
  const test::ImageDiff d = test::compare(image, *golden);
  EXPECT_LE(d.rmse, kMaxRmse) << golden_name;
  EXPECT_LE(d.large_fraction, kMaxLargeFraction) << golden_name;
  if (d.rmse > kMaxRmse || d.large_fraction > kMaxLargeFraction) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / (golden_name + "_actual.png")).string();
    (void)io::write_png(actual, image);
    ADD_FAILURE() << "rendered picture written to " << actual;
  }
}

}  // namespace

TEST(WhittedGolden, ClassicScene) {
  check_whitted_golden("whitted.json", "whitted");
}

TEST(WhittedGolden, GlassBunny) {
  if (!std::filesystem::exists(std::string(CANDELA_SHARED_DATA) + "/meshes/stanford-bunny.obj"))
    GTEST_SKIP() << "needs ../shared/data/meshes/stanford-bunny.obj";
  check_whitted_golden("bunny_glass.json", "whitted_bunny_glass", /*allow_outside_paths=*/true);
}
