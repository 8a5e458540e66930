// The load limits of the public API (candela/limits.h): LoadOptions::limits and ::strict reach
// every loader, a refusal throws candela::Exception naming the file and the number, what a load
// dropped and expanded is in SceneInfo::load, progress can cancel a load, DrawOptions carries
// the memory budget of a drawing, and the byte sizes of the options parse as the CLI takes them.
#include <candela/candela.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("candela_api_limits_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The message of the Exception f throws ("" when it throws none).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(LoadLimits, MemoryBudgetRefusesNamingTheFileAndTheBudget) {
  const fs::path obj = write(fresh_dir("memory") / "m.obj", kTriangle);
  LoadOptions lo;
  lo.limits.max_memory_bytes = 100;
  const std::string e = error_of([&] { Scene::load(obj.string(), lo); });
  EXPECT_TRUE(has(e, obj.string())) << e;
  EXPECT_TRUE(has(e, "over the memory budget of 100 bytes")) << e;
  lo.limits.max_memory_bytes = 64 << 20;
  EXPECT_EQ(Scene::load(obj.string(), lo).info().triangles, 1u);
}

TEST(LoadLimits, InstancesAndTrianglesAreCountedAndLimited) {
  const fs::path d = fresh_dir("instances");
  write(d / "tri.obj", kTriangle);
  std::string nodes;
  for (int i = 0; i < 20; ++i) nodes += std::string(i ? ", " : "") + R"({"mesh": "tri.obj"})";
  const std::string scene = write(d / "s.json", R"({"nodes": [)" + nodes + "]}").string();
  const LoadReport r = Scene::load(scene).info().load;
  EXPECT_EQ(r.instances, 20u);
  EXPECT_EQ(r.instanced_triangles, 20u);
  EXPECT_GT(r.memory_bytes, 0u);
  LoadOptions lo;
  lo.limits.max_instances = 10;
  const std::string e = error_of([&] { Scene::load(scene, lo); });
  EXPECT_TRUE(has(e, "expands to 20 instances")) << e;
  lo.limits.max_instances = 20;
  lo.limits.max_triangles = 19;
  const std::string t = error_of([&] { Scene::load(scene, lo); });
  EXPECT_TRUE(has(t, "20 triangles to draw")) << t;
}

TEST(LoadLimits, DroppedFacesAreReportedAndStrictRefusesThem) {
  const fs::path obj =
      write(fresh_dir("strict") / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 5\n");
  const SceneInfo info = Scene::load(obj.string()).info();
  EXPECT_EQ(info.load.faces_bad_index, 1u);
  EXPECT_EQ(info.load.faces_too_few_corners, 0u);
  EXPECT_EQ(info.load.points_lines_dropped, 1u);
  LoadOptions lo;
  lo.strict = true;
  const std::string e = error_of([&] { Scene::load(obj.string(), lo); });
  EXPECT_TRUE(has(e, obj.string() + ": nothing to draw")) << e;
}

TEST(LoadLimits, ProgressIsReportedAndCanCancel) {
  const fs::path obj = write(fresh_dir("progress") / "m.obj", kTriangle);
  LoadOptions lo;
  size_t calls = 0;
  lo.progress = [&](const std::string& file, const std::string&, uint64_t, uint64_t) {
    EXPECT_EQ(file, obj.string());
    ++calls;
    return true;
  };
  Scene::load(obj.string(), lo);
  EXPECT_GT(calls, 0u);
  lo.progress = [](const std::string&, const std::string&, uint64_t, uint64_t) { return false; };
  const std::string e = error_of([&] { Scene::load(obj.string(), lo); });
  EXPECT_TRUE(has(e, "load cancelled")) << e;
}

TEST(LoadLimits, OutsidePathsNeedTheOption) {
  const fs::path d = fresh_dir("outside");
  write(d / "red.mtl", "newmtl red\nKd 1 0 0\n");
  fs::create_directories(d / "in");
  const fs::path obj =
      write(d / "in" / "m.obj", std::string("mtllib ../red.mtl\nusemtl red\n") + kTriangle);
  const std::string e = error_of([&] { Scene::load(obj.string()); });
  EXPECT_TRUE(has(e, "mtllib \"../red.mtl\": refused")) << e;
  LoadOptions lo;
  lo.allow_outside_paths = true;
  EXPECT_EQ(Scene::load(obj.string(), lo).info().materials.size(), 2u);  // default and red
}

TEST(LoadLimits, ViewsAreReadWithinLimitsAndWarnAboutUnknownKeys) {
  const fs::path views = write(fresh_dir("views") / "v.json",
                               R"({"views": [{"eye": [0, 2, 8], "targte": [0, 0, 0]}]})");
  std::vector<std::string> warnings;
  EXPECT_EQ(load_views(views.string(), 1, {}, &warnings).size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(has(warnings[0], "views[0].targte: unknown key ignored")) << warnings[0];
  LoadLimits small;
  small.max_file_bytes = 10;
  const std::string e = error_of([&] { load_views(views.string(), 1, small); });
  EXPECT_TRUE(has(e, "over the file size limit of 10 bytes")) << e;
}

TEST(LoadLimits, DrawingMemoryBudgetAndBackgroundColour) {
  const fs::path svg = write(fresh_dir("draw") / "s.svg",
                             "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='64'>"
                             "<rect width='2' height='2' fill='red'/></svg>");
  DrawOptions o;
  o.max_memory_bytes = 1000;
  const std::string e = error_of([&] { draw_svg(svg.string(), o); });
  EXPECT_TRUE(has(e, svg.string())) << e;
  EXPECT_TRUE(has(e, "over the memory budget of 1000 bytes")) << e;
  o = {};
  o.background = "#204080";
  const DrawingImage image = draw_svg(svg.string(), o);
  ASSERT_EQ(image.rgba.size(), 64u * 64 * 4);
  EXPECT_EQ(image.rgba[(63 * 64 + 63) * 4 + 0], 0x20);  // a corner the rect does not cover
  EXPECT_EQ(image.rgba[(63 * 64 + 63) * 4 + 2], 0x80);
  EXPECT_TRUE(is_svg_color("#204080"));
  EXPECT_TRUE(is_svg_color("white"));
  EXPECT_FALSE(is_svg_color("nonsense"));
  EXPECT_FALSE(is_svg_color("red'/><rect width='9' height='9' fill='blue"));
  o.background = "red'/><rect width='9' height='9' fill='blue";
  EXPECT_TRUE(has(error_of([&] { draw_svg(svg.string(), o); }), "background: cannot read colour"));
}

TEST(LoadLimits, ByteSizesParseAsTheOptionsTakeThem) {
  EXPECT_EQ(parse_byte_size("4G"), uint64_t{4} << 30);
  EXPECT_EQ(parse_byte_size("512M"), uint64_t{512} << 20);
  EXPECT_EQ(parse_byte_size("1000000"), uint64_t{1000000});
  EXPECT_FALSE(parse_byte_size("lots"));
  EXPECT_FALSE(parse_byte_size("0"));
  EXPECT_EQ(format_byte_size(uint64_t{4} << 30), "4.0 GiB");
  EXPECT_EQ(format_byte_size(100), "100 bytes");
}

}  // namespace
}  // namespace candela::test
