// The command line on hostile input (exit 1 with a message naming the file and the problem,
// exit 2 for a bad option value), its limit options (--max-memory, --max-instances,
// --max-triangles, --strict, --allow-outside-paths) and its outputs: each written whole or not
// at all, and with --views every finished view kept when another fails.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("candela_cli_robust_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(CliRobustness, EndlessInputsAreExitOneNamingTheFile) {
  const fs::path d = fresh_dir("endless");
  fs::create_symlink("/dev/zero", d / "scene.json");
  fs::create_symlink("/dev/zero", d / "views.json");
  fs::create_symlink("/dev/zero", d / "drawing.svg");
  fs::create_symlink("/dev/zero", d / "solution.rad");
  const std::string out = (d / "out.png").string();
  for (const std::string& args :
       {"render " + (d / "scene.json").string() + " -o " + out,
        "render -o " + out + " --width 8 --height 8 --views " + (d / "views.json").string(),
        "draw " + (d / "drawing.svg").string() + " -o " + out,
        "render " + std::string(CANDELA_EXAMPLES) +
            "/cornell_diffuse.json --renderer radiosity --width 8 --height 8 --load-radiosity " +
            (d / "solution.rad").string() + " -o " + out}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_TRUE(has(r.output, "a device, only regular files are read")) << r.output;
    EXPECT_TRUE(has(r.output, d.string())) << r.output;
  }
}

TEST(CliRobustness, MemoryBudgetOptionRefusesAndIsValidated) {
  const fs::path d = fresh_dir("memory");
  const fs::path obj = write(d / "m.obj", kTriangle);
  const std::string out = (d / "out.png").string();
  const CliRun small = run("render " + obj.string() + " --max-memory 100 -o " + out);
  EXPECT_EQ(small.status, 1) << small.output;
  EXPECT_TRUE(has(small.output, obj.string())) << small.output;
  EXPECT_TRUE(has(small.output, "over the memory budget of 100 bytes")) << small.output;
  EXPECT_TRUE(has(small.output, "(--max-memory raises it)")) << small.output;
  EXPECT_EQ(
      run("render " + obj.string() + " --max-memory 64M --width 8 --height 8 -o " + out).status, 0);
  const CliRun bad = run("render " + obj.string() + " --max-memory lots -o " + out);
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "--max-memory")) << bad.output;
  EXPECT_EQ(run("render --max-instances 0 -o " + out).status, 2);
  EXPECT_EQ(run("render --max-instances 99999999999 -o " + out).status, 2);
}

TEST(CliRobustness, InstanceAndTriangleLimitsCanBeRaised) {
  const fs::path d = fresh_dir("instances");
  write(d / "tri.obj", kTriangle);
  std::string nodes;
  for (int i = 0; i < 20; ++i) nodes += std::string(i ? ", " : "") + R"({"mesh": "tri.obj"})";
  const fs::path scene = write(d / "s.json", R"({"nodes": [)" + nodes + "]}");
  const std::string base =
      "render " + scene.string() + " --width 8 --height 8 -o " + (d / "out.png").string();
  const CliRun low = run(base + " --max-instances 10");
  EXPECT_EQ(low.status, 1) << low.output;
  EXPECT_TRUE(has(low.output, "expands to 20 instances")) << low.output;
  EXPECT_EQ(run(base + " --max-instances 20").status, 0);
  const CliRun tris = run(base + " --max-triangles 19");
  EXPECT_EQ(tris.status, 1) << tris.output;
  EXPECT_TRUE(has(tris.output, "20 triangles to draw")) << tris.output;
  const CliRun stats = run(base + " --stats");
  EXPECT_EQ(stats.status, 0) << stats.output;
  EXPECT_TRUE(has(stats.output, "graph:     20 instances, 20 triangles to draw")) << stats.output;
}

TEST(CliRobustness, DroppedFacesAreReportedAndStrictRefusesThem) {
  const fs::path d = fresh_dir("strict");
  const fs::path obj = write(d / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 5\n");
  const std::string out = (d / "out.png").string();
  const CliRun lax = run("render " + obj.string() + " --width 8 --height 8 --stats -o " + out);
  EXPECT_EQ(lax.status, 0) << lax.output;
  EXPECT_TRUE(has(lax.output, "warning: " + obj.string() + ": nothing to draw: no triangles"))
      << lax.output;
  EXPECT_TRUE(has(lax.output,
                  "dropped:   1 faces with bad indices, 0 with fewer than 3 corners, "
                  "0 with more than 255; 1 point or line elements"))
      << lax.output;
  const CliRun strict = run("render " + obj.string() + " --strict -o " + out);
  EXPECT_EQ(strict.status, 1) << strict.output;
  EXPECT_TRUE(has(strict.output, obj.string() + ": nothing to draw")) << strict.output;
}

TEST(CliRobustness, OutsidePathsNeedTheOption) {
  const fs::path d = fresh_dir("outside");
  write(d / "red.mtl", "newmtl red\nKd 1 0 0\n");
  fs::create_directories(d / "in");
  const fs::path obj =
      write(d / "in" / "m.obj", std::string("mtllib ../red.mtl\nusemtl red\n") + kTriangle);
  const std::string out = (d / "out.png").string();
  const CliRun refused = run("render " + obj.string() + " -o " + out);
  EXPECT_EQ(refused.status, 1) << refused.output;
  EXPECT_TRUE(has(refused.output, "mtllib \"../red.mtl\": refused")) << refused.output;
  EXPECT_EQ(run("render " + obj.string() + " --allow-outside-paths --width 8 --height 8 -o " + out)
                .status,
            0);
}

TEST(CliRobustness, HugeDrawingIsRefusedBeforeTheCanvasIsAllocated) {
  const fs::path d = fresh_dir("draw");
  const fs::path svg = write(d / "big.svg",
                             "<svg xmlns='http://www.w3.org/2000/svg' width='16384' "
                             "height='16384'><rect width='10' height='10'/></svg>");
  const CliRun r = run("draw " + svg.string() + " -o " + (d / "big.png").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r.output, svg.string())) << r.output;
  EXPECT_TRUE(
      has(r.output, "a 16384x16384 canvas needs 5.0 GiB, over the memory budget of 4.0 GiB"))
      << r.output;
  EXPECT_FALSE(fs::exists(d / "big.png"));
}

TEST(CliRobustness, GarbageOrInjectedBackgroundIsAUsageError) {
  const fs::path d = fresh_dir("background");
  const fs::path svg = write(d / "s.svg",
                             "<svg xmlns='http://www.w3.org/2000/svg' width='4' height='4'>"
                             "<rect width='2' height='2' fill='red'/></svg>");
  const std::string base = "draw " + svg.string() + " -o " + (d / "o.png").string();
  for (const char* bad : {"nonsense", "\"red'/><rect width='9' height='9' fill='blue\""}) {
    const CliRun r = run(base + " --background " + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
    EXPECT_TRUE(has(r.output, "--background: cannot read colour")) << r.output;
  }
  EXPECT_EQ(run(base + " --background '#204080'").status, 0);
}

TEST(CliRobustness, ViewsKeepEveryFinishedViewWhenOneFails) {
  const fs::path d = fresh_dir("views");
  const fs::path views =
      write(d / "views.json",
            R"({"views": [{"eye": [0, 2, 8]}, {"eye": [5, 2, 5]}, {"eye": [-5, 3, 5]}]})");
  fs::create_directories(d / "view_001.png");  // view 1 cannot be written
  const CliRun r = run("render -o " + (d / "view.png").string() +
                       " --width 40 --height 30 --views " + views.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r.output, "view 1 of " + views.string() + " failed")) << r.output;
  EXPECT_TRUE(has(r.output, "1 of 3 views failed (1); the others were written")) << r.output;
  EXPECT_TRUE(fs::is_regular_file(d / "view_000.png"));
  EXPECT_TRUE(fs::is_regular_file(d / "view_002.png"));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_FALSE(has(e.path().filename().string(), ".tmp-")) << e.path();  // no leftovers
}

TEST(CliRobustness, ViewsFileWarnsAboutMisspeltKeys) {
  const fs::path d = fresh_dir("views_keys");
  const fs::path views =
      write(d / "v.json", R"({"views": [{"eye": [0, 2, 8], "targte": [0, 0, 0]}]})");
  const CliRun r = run("render -o " + (d / "v.png").string() + " --width 8 --height 8 --views " +
                       views.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(
      has(r.output, "warning: " + views.string() + ": views[0].targte: unknown key ignored"))
      << r.output;
}

}  // namespace
}  // namespace candela::test
