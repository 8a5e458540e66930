// The command line as a user meets it: exit status 0 / 1 (bad input, message naming the file
// and the problem) / 2 (usage), and the files it writes.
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
  return fs::temp_directory_path() / ("candela_cli_" + name);
}

TEST(Cli, RendersTheBuiltInDemoWithStats) {
  const fs::path out = temp("demo.png");
  fs::remove(out);
  const CliRun r = run("render -o " + out.string() + " --width 160 --height 90 --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("triangles submitted"), std::string::npos) << r.output;
  auto img = io::read_png(out.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 160);
  EXPECT_EQ(img->height, 90);
}

TEST(Cli, WritesTheDepthImageAndPrintsItsRange) {
  const fs::path out = temp("ex.png"), depth = temp("depth.png");
  const CliRun r = run("render " + std::string(CANDELA_EXAMPLES) + "/tables.json -o " +
                       out.string() + " --width 64 --height 48 --depth " + depth.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("depth:"), std::string::npos);
  auto img = io::read_png(depth.string(), 1);
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 64);
}

TEST(Cli, MissingSceneFileIsExitOneNamingTheFile) {
  const CliRun r = run("render /nonexistent/scene.json -o " + temp("x.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/scene.json"), std::string::npos) << r.output;
}

TEST(Cli, TruncatedSceneFileIsExitOneWithTheLine) {
  const fs::path scene = temp("truncated.json");
  std::ofstream(scene) << "{\n  \"image\": {\"width\": 10,\n";
  const CliRun r = run("render " + scene.string() + " -o " + temp("x.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(scene.string() + ":"), std::string::npos) << r.output;
}

TEST(Cli, ZeroSizedImageInTheSceneIsExitOne) {
  const fs::path scene = temp("zero.json");
  std::ofstream(scene) << R"({"image": {"width": 0, "height": 0}})";
  const CliRun r = run("render " + scene.string() + " -o " + temp("x.png").string());
  EXPECT_EQ(r.status, 1) << r.output;
}

// --width and --height take 1 to 16384 (kMaxImageSize): a larger one is a usage error that
// names the range, before anything is loaded or allocated. (A scene file's own huge size is
// refused by the loader, exit 1; the API's render() says "exceeds", tests/render.)
TEST(Cli, HugeImageIsRefusedNotAllocated) {
  const CliRun r = run("render -o " + temp("x.png").string() + " --width 1000000 --height 1000000");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("expected 1 to 16384, got 1000000"), std::string::npos) << r.output;
}

// --accel kd (the SAH kd-tree) draws the built-in demo's meshes exactly as the default BVH does;
// a structure the program does not know is a usage error naming the option.
TEST(Cli, KdTreeGivesTheBvhsPicture) {
  const fs::path bvh = temp("accel_bvh.png"), kd = temp("accel_kd.png");
  const std::string common = "render --renderer whitted --width 96 --height 54 ";
  const CliRun a = run(common + "--accel bvh -o " + bvh.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const CliRun b = run(common + "--accel kd --stats -o " + kd.string());
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_NE(b.output.find("accel:     kd"), std::string::npos) << b.output;
  auto ia = io::read_png(bvh.string()), ib = io::read_png(kd.string());
  ASSERT_TRUE(ia && ib);
  ASSERT_EQ(ia->width, ib->width);
  ASSERT_EQ(ia->height, ib->height);
  EXPECT_EQ(ia->pixels, ib->pixels);
  const CliRun bad = run(common + "--accel kdtree -o " + kd.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--accel"), std::string::npos) << bad.output;
}

TEST(Cli, UsageErrorsAreExitTwo) {
  EXPECT_EQ(run("render --rasterizer nonsense").status, 2);
  EXPECT_EQ(run("render --cull sideways").status, 2);
  EXPECT_EQ(run("render --width -3").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("").status, 2);
}

// candela bench runs candela-bench from the build's bench/ folder; skipped when the benchmarks
// were not built (CANDELA_BENCH=OFF).
bool bench_built() {
  return fs::exists(fs::path(CANDELA_BINARY).parent_path() / "bench" / "candela-bench");
}

TEST(Cli, BenchRefusesBadRasterWorkloadOptions) {
  if (!bench_built()) GTEST_SKIP() << "candela-bench not built";
  EXPECT_EQ(run("bench --only mesh --width 0").status, 2);
  EXPECT_EQ(run("bench --only fill --height 20000").status, 2);
  EXPECT_EQ(run("bench --only mesh --subdivide 0").status, 2);
  // A missing mesh is reported and skipped, not a crash.
  const CliRun r = run("bench --only mesh --data /nonexistent --frames 1 --warmup 0 --threads 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/meshes/stanford-bunny.obj"), std::string::npos) << r.output;
}

// The llvmpipe peer draws exactly the workload candela draws: on the fill layers (whole pixels,
// no rounding question) the same fragments pass the depth test, and the same triangles go in.
TEST(Cli, BenchBesideLlvmpipePassesTheSameFragments) {
  const fs::path runner = fs::path(CANDELA_BINARY).parent_path() / "bench" / "candela-llvmpipe";
  if (!bench_built() || !fs::exists(runner)) GTEST_SKIP() << "candela-llvmpipe not built (OSMesa)";
  const CliRun r =
      run("bench --only fill --vs-llvmpipe --width 96 --height 64 --frames 1 --warmup 0 "
          "--threads 1");
  ASSERT_EQ(r.status, 0) << r.output;
  // Back to front every layer passes (16 * 96 * 64), front to back only the nearest.
  EXPECT_NE(r.output.find("fragments passed candela 98304, llvmpipe 98304 (+0.000%)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("fragments passed candela 6144, llvmpipe 6144 (+0.000%)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("triangles submitted candela 32, llvmpipe 32"), std::string::npos)
      << r.output;
  const CliRun bad = run_program(runner.string() + " --workload nonsense");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("unknown workload 'nonsense'"), std::string::npos) << bad.output;
}

TEST(Cli, UnwritableOutputIsExitOne) {
  const CliRun r = run("render -o /nonexistent/dir/out.png --width 8 --height 8");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/dir/out.png"), std::string::npos) << r.output;
}

TEST(Cli, EveryOptionCombinationRenders) {
  for (const char* opts : {"--rasterizer scanline", "--hidden-surface painter", "--cull none",
                           "--cull front --front-face cw", "--shading flat", "--shading gouraud",
                           "--shading unlit", "--depth-func lequal", "--threads 1", "--threads 3",
                           "--wireframe", "--edges", "--edges --aa msaa4"}) {
    const CliRun r = run(std::string("render -o ") + temp("opt.png").string() +
                         " --width 64 --height 36 " + opts);
    EXPECT_EQ(r.status, 0) << opts << "\n" << r.output;
  }
}

TEST(Cli, DrawsAnSvgAtTheRequestedSize) {
  const fs::path out = temp("drawing.png");
  const CliRun r = run("draw " + std::string(CANDELA_GOLDEN) + "/svg/shapes.svg -o " +
                       out.string() + " --width 300");
  ASSERT_EQ(r.status, 0) << r.output;
  auto img = io::read_png(out.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 300);
}

TEST(Cli, MalformedSvgIsExitOneNamingTheFile) {
  const fs::path svg = temp("bad.svg");
  std::ofstream(svg) << "<svg width='10' height='10'><rect";
  const CliRun r = run("draw " + svg.string() + " -o " + temp("bad.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(svg.string()), std::string::npos) << r.output;
}

// Whitted's shadow rays: --shadows opaque (the default) or filtered; anything else is a usage
// error, and the option with another renderer is named as ignored.
TEST(Cli, WhittedShadowModes) {
  const std::string scene = std::string(CANDELA_EXAMPLES) + "/filtered_shadows.json";
  for (const char* mode : {"opaque", "filtered"}) {
    const CliRun r = run("render " + scene + " --renderer whitted --width 64 --height 36 -o " +
                         temp("shadows.png").string() + " --shadows " + mode);
    EXPECT_EQ(r.status, 0) << mode << "\n" << r.output;
  }
  const CliRun bad = run("render " + scene + " --renderer whitted --shadows glass");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("expected one of opaque, filtered"), std::string::npos) << bad.output;
  const CliRun raster = run("render " + scene + " --width 32 --height 18 --shadows filtered -o " +
                            temp("shadows.png").string());
  EXPECT_EQ(raster.status, 0) << raster.output;
  EXPECT_NE(raster.output.find("--shadows does not apply"), std::string::npos) << raster.output;
}

// candela draw composites in sRGB by default (SVG's rule), in linear light on request: the
// centre of examples/translucent.svg's 50% green square over white is 255 x (0.5, 0.75098, 0.5)
// = (127.5, 191.5, 127.5), rounded up; in linear light (188, 205, 188) (docs/svg.md).
TEST(Cli, DrawBlendsInSrgbByDefaultAndInLinearLightOnRequest) {
  const std::string svg = std::string(CANDELA_EXAMPLES) + "/translucent.svg";
  const auto centre = [&](const std::string& flags) {
    const fs::path out = temp("blend.png");
    const CliRun r = run("draw " + svg + " -o " + out.string() + flags);
    EXPECT_EQ(r.status, 0) << r.output;
    auto img = io::read_png(out.string(), 4);
    EXPECT_TRUE(img);
    if (!img) return std::array<int, 3>{};
    const uint8_t* p = &img->pixels[(size_t(40) * img->width + 40) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(centre(""), (std::array<int, 3>{128, 192, 128}));
  EXPECT_EQ(centre(" --blending srgb"), (std::array<int, 3>{128, 192, 128}));
  EXPECT_EQ(centre(" --blending linear"), (std::array<int, 3>{188, 205, 188}));
  EXPECT_EQ(run("draw " + svg + " -o " + temp("blend.png").string() + " --blending gamma").status,
            2);
}

TEST(Cli, AntiAliasingModesRender) {
  for (const char* aa : {"msaa2", "msaa4", "msaa8", "ssaa2", "ssaa3"}) {
    const CliRun r =
        run("render -o " + temp("aa.png").string() + " --width 64 --height 36 --aa " + aa);
    EXPECT_EQ(r.status, 0) << aa << "\n" << r.output;
  }
  EXPECT_EQ(run("render --aa msaa3").status, 2);
  EXPECT_EQ(run("render --aa msaa4 --rasterizer scanline -o " + temp("aa.png").string()).status, 2);
}

TEST(Cli, AovsGoToOneExrOrToSeparateFiles) {
  const fs::path exr = temp("aov.exr");
  fs::remove(exr);
  CliRun r = run("render -o " + temp("a.png").string() +
                 " --width 48 --height 32 --aov all --aov-out " + exr.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(exr), 1000u);
  const fs::path prefix = temp("aovs");
  r = run("render -o " + temp("a.png").string() +
          " --width 48 --height 32 --aov depth,id,mask --aov-out " + prefix.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // Files are named by the AOV's one name, object_id (as in the EXR's object_id.id layer, the
  // API and Python); "id" is still accepted on the command line.
  for (const char* f : {"_depth.npy", "_object_id.npy", "_object_id.png", "_mask.png"})
    EXPECT_TRUE(fs::exists(prefix.string() + f)) << f;
  EXPECT_EQ(run("render --aov nonsense -o " + temp("a.png").string()).status, 1);
}

TEST(Cli, PathTracerRendersProgressivelyForATimeBudget) {
  const fs::path out = temp("progressive.png");
  fs::remove(out);
  const std::string scene = std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json";
  const CliRun r = run(
      "render " + scene +
      " --renderer path --width 32 --height 32 --spp 4 --time 600ms --write-every 0.1 --stats -o " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(r.output.find(" spp, "), std::string::npos) << r.output;  // progress on stderr
  EXPECT_NE(r.output.find("variance:"), std::string::npos) << r.output;
  auto img = io::read_png(out.string());
  ASSERT_TRUE(img) << img.error().to_string();
  EXPECT_EQ(img->width, 32);
  const CliRun bad = run("render " + scene + " --renderer path --time soon -o " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--time"), std::string::npos) << bad.output;
}

TEST(Cli, ViewsRenderEveryCameraFromOneLoad) {
  const fs::path views = temp("views.json");
  std::ofstream(views)
      << R"({"views": [{"eye": [0, 2, 8]}, {"eye": [5, 2, 5]}, {"eye": [-5, 3, 5]}]})";
  const fs::path out = temp("view.png");
  const CliRun r =
      run("render -o " + out.string() + " --width 40 --height 30 --views " + views.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3 rendered"), std::string::npos) << r.output;
  for (const char* f : {"view_000.png", "view_001.png", "view_002.png"})
    EXPECT_TRUE(fs::exists(temp(f))) << f;
  std::ofstream(views) << R"({"views": [{"eye": [0, 5, 0], "up": [0, 1, 0]}]})";
  EXPECT_EQ(run("render -o " + out.string() + " --views " + views.string()).status, 1);
}

TEST(Cli, EnvironmentMapSceneRendersWithEitherLightPick) {
  for (const char* pick : {"power", "uniform"}) {
    const fs::path out = temp(std::string("sky_") + pick + ".png");
    fs::remove(out);
    const CliRun r = run("render " + std::string(CANDELA_EXAMPLES) +
                         "/sky_spheres.json --renderer path --spp 1 " +
                         "--width 48 --height 27 --light-pick " + pick + " -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    auto img = io::read_png(out.string());
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width, 48);
  }
  EXPECT_EQ(run("render --light-pick sideways").status, 2);
}

TEST(Cli, MissingEnvironmentMapIsExitOneNamingTheFile) {
  const fs::path scene = temp("env_missing.json");
  std::ofstream(scene) << R"({"environment": {"map": "no_such_sky.hdr"}})";
  const CliRun r =
      run("render " + scene.string() + " --renderer path -o " + temp("x.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no_such_sky.hdr"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace candela::test
