// The command line as a new user meets it: --version, unknown commands, enum options that list
// their choices, ranges that read as ranges, the picture format by extension, options that do
// not apply to the renderer named, AOVs and --debug-pixel from every renderer, `candela info`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"
#include "io/image_file.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("candela_cli_user_" + name);
}

bool has(const CliRun& r, const std::string& s) {
  return r.output.find(s) != std::string::npos;
}

TEST(CliUser, VersionIsPrinted) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, "candela 0.")) << r.output;
}

TEST(CliUser, UnknownCommandsAreNamedWithASuggestion) {
  const CliRun r = run("rendr -o x.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "unknown command 'rendr'")) << r.output;
  EXPECT_TRUE(has(r, "did you mean 'render'")) << r.output;
  EXPECT_FALSE(has(r, "A subcommand is required")) << r.output;
  EXPECT_EQ(run("frobnicate").status, 2);
}

TEST(CliUser, EnumOptionsListTheirChoices) {
  const CliRun help = run("render --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(has(help, "flat|gouraud|phong|unlit")) << help.output;
  EXPECT_TRUE(has(help, "raster|whitted|path|photon|radiosity")) << help.output;
  EXPECT_FALSE(has(help, "->")) << help.output;
  const CliRun bad = run("render --shading smooth -o " + temp("x.png").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(has(bad, "--shading: expected one of flat, gouraud, phong, unlit, got \"smooth\""))
      << bad.output;
}

TEST(CliUser, RangesReadAsRanges) {
  const CliRun r = run("render --width 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "--width: expected 1 to 16384, got 0")) << r.output;
  EXPECT_LT(r.output.size(), 300u) << r.output;
  EXPECT_EQ(run("render --threads -1").status, 2);
}

TEST(CliUser, TheOutputExtensionPicksTheFormatOrIsRefused) {
  const fs::path jpg = temp("out.jpg");
  fs::remove(jpg);
  CliRun r = run("render -o " + jpg.string() + " --width 32 --height 24");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(jpg, std::ios::binary);
  unsigned char magic[2] = {};
  in.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0xFF);  // JPEG, not PNG bytes
  EXPECT_EQ(magic[1], 0xD8);
  r = run("render -o " + temp("out.bmp").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, ".png, .jpg")) << r.output;
  const fs::path exr = temp("out.exr");
  EXPECT_EQ(run("render -o " + exr.string() + " --width 8 --height 8").status, 0);
  EXPECT_GT(fs::file_size(exr), 100u);
}

TEST(CliUser, OptionsThatDoNotApplyAreWarnedAbout) {
  CliRun r =
      run("render --spp 4 --filter tent -o " + temp("w.png").string() + " --width 16 --height 16");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, "warning: --spp does not apply to --renderer raster")) << r.output;
  EXPECT_TRUE(has(r, "warning: --filter does not apply")) << r.output;
  r = run("render --renderer whitted --cull none --aa msaa4 -o " + temp("w.png").string() +
          " --width 16 --height 16");
  EXPECT_TRUE(has(r, "warning: --cull does not apply to --renderer whitted")) << r.output;
  EXPECT_TRUE(has(r, "warning: --aa does not apply")) << r.output;
  // The display options apply to every renderer now: exposure changes the
  // Whitted picture.
  const std::string scene = std::string(CANDELA_EXAMPLES) + "/whitted.json";
  const fs::path a = temp("e0.png"), b = temp("e1.png");
  ASSERT_EQ(
      run("render " + scene + " --renderer whitted --width 32 --height 18 -o " + a.string()).status,
      0);
  r = run("render " + scene + " --renderer whitted --width 32 --height 18 --exposure 1 -o " +
          b.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(has(r, "warning")) << r.output;
  auto ia = io::read_png(a.string()), ib = io::read_png(b.string());
  ASSERT_TRUE(ia && ib);
  EXPECT_NE(ia->pixels, ib->pixels);
}

TEST(CliUser, EveryRendererWritesAovsAndTheDepthImage) {
  const std::string scene = std::string(CANDELA_EXAMPLES) + "/cornell.json";
  for (const char* r : {"raster", "whitted", "path", "photon", "radiosity"}) {
    const fs::path prefix = temp(std::string("aov_") + r);
    const CliRun c = run("render " + scene + " --renderer " + r +
                         " --width 24 --height 24 --spp 1 --photons 2000 --caustic-photons 2000 "
                         "--patch-area 0.05 --aov depth,object_id,triangle_id --aov-out " +
                         prefix.string() + " --depth " + temp("depth.png").string() + " -o " +
                         temp("aov.png").string());
    EXPECT_EQ(c.status, 0) << r << "\n" << c.output;
    for (const char* f : {"_depth.npy", "_object_id.npy", "_object_id.png", "_triangle_id.npy"})
      EXPECT_TRUE(fs::exists(prefix.string() + f)) << r << " " << f;
    EXPECT_TRUE(has(c, "depth: view depth")) << r << "\n" << c.output;
  }
}

TEST(CliUser, InfoDescribesAScene) {
  CliRun r = run("info " + std::string(CANDELA_EXAMPLES) + "/tables.json");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* s : {"meshes:", "triangles", "objects:", "materials:", "textures:", "lights:",
                        "camera:", "bounds:", "table_left_top", "wood_dark"})
    EXPECT_TRUE(has(r, s)) << s << "\n" << r.output;
  r = run("info /nonexistent/scene.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r, "/nonexistent/scene.json")) << r.output;
  EXPECT_EQ(run("info").status, 2);
}

TEST(CliUser, DebugPixelTellsEachRenderersStory) {
  const std::string scene = std::string(CANDELA_EXAMPLES) + "/whitted.json";
  const std::string common = " --width 64 --height 36 --spp 1 -o " + temp("dbg.png").string();
  // Pixel 33,20: the glass ball in front of the checker floor.
  CliRun r = run("render " + scene + common + " --debug-pixel 33,20");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, "cover the pixel centre")) << r.output;
  EXPECT_TRUE(has(r, "passed the depth test")) << r.output;
  EXPECT_TRUE(has(r, "surface:   object")) << r.output;
  r = run("render " + scene + common + " --renderer whitted --debug-pixel 33,20");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, "camera ray, weight 1: hit object")) << r.output;
  EXPECT_TRUE(has(r, "refraction")) << r.output;
  r = run("render " + scene + common + " --renderer path --debug-pixel 33,20");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r, "sample 1: radiance")) << r.output;
  EXPECT_TRUE(has(r, "[0] hit object")) << r.output;
  EXPECT_EQ(run("render " + scene + common + " --debug-pixel 64,0").status, 1);
  EXPECT_EQ(run("render " + scene + common + " --debug-pixel 3").status, 2);
}

TEST(CliUser, TheDocsOpenCvViewLoadsInAViewsFile) {
  const fs::path views = temp("opencv_views.json");
  std::ofstream(views) << R"({"views": [{"near": 0.05, "far": 100,
           "opencv": {"fx": 800, "fy": 800, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480,
                      "R": [[1, 0, 0], [0, -1, 0], [0, 0, -1]], "t": [0, 0, 5]}}]})";
  const fs::path out = temp("cv_view.png");
  const CliRun r = run("render --views " + views.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  auto img = io::read_png(out.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 640);  // the OpenCV camera's own size
}

}  // namespace
}  // namespace candela::test
