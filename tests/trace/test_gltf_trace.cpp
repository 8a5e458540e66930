// glTF assets through the Whitted ray tracer: the DamagedHelmet (base colour, normal,
// emissive, metal-roughness and occlusion textures) matches its golden image at 256x192, 1
// sample per pixel (the raster golden's size) and, without mirror rays (which the rasterizer
// does not have), looks like the rasterizer's golden image of it. Metric (tests/cli/golden.h):
// RMSE at most 1.0 and at most 0.2% of pixels off by more than 8. Skipped with a message when
// ../shared/data is absent; CANDELA_UPDATE_GOLDEN=1 rewrites the reference.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/golden.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "trace/render.h"

using namespace candela;
using namespace candela::trace;

namespace {

TEST(GltfTrace, DamagedHelmetMatchesItsWhittedGoldenImage) {
  const std::string path =
      std::string(CANDELA_SHARED_DATA) + "/gltf/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  auto sc = io::load_scene_file(path);
  ASSERT_TRUE(sc) << sc.error().to_string();
  TraceSettings s;
  s.threads = 2;
  TraceImage img;
  auto r = render_trace(*sc, s, 256, 192, img);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const Image8 image = to_srgb8(img);
  const std::string golden = std::string(CANDELA_GOLDEN) + "/damaged_helmet_whitted.png";
  if (test::updating_golden()) {
    ASSERT_TRUE(io::write_png(golden, image));
    GTEST_SKIP() << "wrote " << golden;
  }
  auto ref = io::read_png(golden);
  ASSERT_TRUE(ref) << ref.error().to_string();
  const test::ImageDiff d = test::compare(image, *ref);
  EXPECT_LE(d.rmse, 1.0);
  EXPECT_LE(d.large_fraction, 0.002);
  auto raster = io::read_png(std::string(CANDELA_GOLDEN) + "/damaged_helmet.png");
  ASSERT_TRUE(raster) << raster.error().to_string();
  // The metal parts mirror the helmet and the background (14% of pixels off by more than 8
  // against the rasterizer with them): compare the picture without secondary rays.
  TraceSettings direct = s;
  direct.max_depth = 0;
  TraceImage direct_img;
  ASSERT_TRUE(render_trace(*sc, direct, 256, 192, direct_img).ok());
  const test::ImageDiff look = test::compare(to_srgb8(direct_img), *raster);
  // The same look as the rasterizer's golden (4x MSAA, no shadows): measured 2.2% of pixels off
  // by more than 8, on silhouettes (1 sample against 4) and in the ray tracer's shadows; a
  // missing, flipped or mis-filtered texture puts most of the helmet off.
  EXPECT_LE(look.large_fraction, 0.08);
  if (d.rmse > 1.0 || d.large_fraction > 0.002) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / "damaged_helmet_whitted_actual.png").string();
    (void)io::write_png(actual, image);
    ADD_FAILURE() << "rendered picture written to " << actual;
  }
}

}  // namespace
