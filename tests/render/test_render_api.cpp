// render() as a library call: progress reports and cancellation, the same picture for any
// thread count and for the renderers' own entry points (raster::render), options that a
// renderer does not use named, and the image writers' extensions.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "api_scenes.h"
#include "core/image.h"
#include "io/image_file.h"
#include "raster/pipeline.h"
#include "render/scene_impl.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

TEST(RenderApi, ProgressIsReportedAndEndsAtOne) {
  const Scene s = boxes_scene();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Radiosity}) {
    RenderOptions o;
    o.renderer = r;
    o.radiosity.max_patch_area = 0.5f;
    double last = -1;
    bool monotone = true;
    std::string stage;
    o.progress = [&](double f, const std::string& st) {
      if (st == stage && f < last) monotone = false;
      last = f, stage = st;
      return true;
    };
    render(s, o);
    EXPECT_TRUE(monotone) << renderer_name(r);
    EXPECT_EQ(last, 1.0) << renderer_name(r) << " " << stage;
  }
}

TEST(RenderApi, AFalseAnswerCancelsTheRender) {
  const Scene s = boxes_scene();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path}) {
    RenderOptions o;
    o.renderer = r;
    o.width = 320, o.height = 240;  // enough tiles that the ray tracers report before the end
    std::atomic<int> calls{0};
    o.progress = [&](double, const std::string&) {
      ++calls;
      return false;
    };
    EXPECT_THROW(render(s, o), Cancelled) << renderer_name(r);
    EXPECT_EQ(calls.load(), 1) << renderer_name(r);
  }
}

TEST(RenderApi, TheSamePictureForAnyThreadCount) {
  const Scene s = boxes_scene();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path}) {
    RenderOptions o;
    o.renderer = r;
    o.spp = 2;
    o.aovs = {Aov::Depth, Aov::ObjectId};
    o.threads = 1;
    const Frame one = render(s, o);
    o.threads = 3;
    const Frame three = render(s, o);
    EXPECT_EQ(one.color, three.color) << renderer_name(r);
    EXPECT_EQ(one.depth, three.depth) << renderer_name(r);
    EXPECT_EQ(one.object_id, three.object_id) << renderer_name(r);
  }
}

// The API's frame is the rasterizer's own picture, rows flipped to top first.
TEST(RenderApi, RasterFrameIsTheRasterizersPicture) {
  const Scene s = Scene::demo();
  RenderOptions o;
  o.width = 96, o.height = 54;
  const Frame f = render(s, o);
  EXPECT_EQ(f.stats.spp, 1u);
  EXPECT_NE(f.stats.report.find("triangles submitted"), std::string::npos);
  auto fb = raster::make_framebuffer(96, 54);
  ASSERT_TRUE(fb);
  ASSERT_TRUE(raster::render(s.impl().scene, raster::RasterSettings{}, *fb));
  EXPECT_EQ(to_srgb8(f), raster::to_srgb8(*fb).pixels);
}

TEST(RenderApi, UnusedOptionsAreNamed) {
  RenderOptions o;
  o.spp = 4;
  o.trace.filter = PixelFilter::Tent;
  o.tone.exposure = 1;
  EXPECT_EQ(unused_options(o), (std::vector<std::string>{"spp", "trace.filter"}));
  o.renderer = Renderer::Whitted;
  EXPECT_TRUE(unused_options(o).empty());
  o.antialias = Antialias::Msaa4;
  o.photon.k_nearest = 10;
  EXPECT_EQ(unused_options(o), (std::vector<std::string>{"antialias", "photon.k_nearest"}));
}

// Every renderer shows the scene's background where camera rays miss; in the GI renderers it
// lights nothing (the environment does that) and an environment, when set, is what they see.
TEST(RenderApi, EveryRendererShowsTheBackgroundWhereCameraRaysMiss) {
  Scene s = square_scene(0.5f);
  s.set_background({0.2f, 0.4f, 0.6f});
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path, Renderer::Photon,
                     Renderer::Radiosity}) {
    RenderOptions o;
    o.renderer = r, o.width = 16, o.height = 12, o.spp = 2, o.threads = 1;
    o.photon.global_photons = o.photon.caustic_photons = 1000;
    o.radiosity.max_patch_area = 0.05f;
    const Frame f = render(s, o);
    for (int c = 0; c < 3; ++c)  // the top-left pixel
      EXPECT_FLOAT_EQ(f.color[c], (std::array{0.2f, 0.4f, 0.6f}[c])) << renderer_name(r);
  }
  s.set_environment({0.5f, 0.5f, 0.5f});
  for (Renderer r : {Renderer::Path, Renderer::Photon, Renderer::Radiosity}) {
    RenderOptions o;
    o.renderer = r, o.width = 16, o.height = 12, o.spp = 2, o.threads = 1;
    o.photon.global_photons = o.photon.caustic_photons = 1000;
    o.radiosity.max_patch_area = 0.05f;
    const Frame f = render(s, o);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(f.color[c], 0.5f) << renderer_name(r);
  }
}

TEST(RenderApi, SceneFeaturesARendererIgnoresAreNamed) {
  Scene s = square_scene();
  EXPECT_TRUE(ignored_scene_features(s, Renderer::Path).empty());  // a directional light
  EXPECT_EQ(ignored_scene_features(s, Renderer::Radiosity),
            (std::vector<std::string>{"1 point, spot or directional light casts no light in "
                                      "radiosity, where only emitting surfaces shine"}));
  PointLight p;
  p.attenuation = {1, 0.1f, 0.02f};
  s.add_light(p);
  s.add_light(p);
  EXPECT_TRUE(ignored_scene_features(s, Renderer::Raster).empty());
  EXPECT_TRUE(ignored_scene_features(s, Renderer::Whitted).empty());
  EXPECT_EQ(ignored_scene_features(s, Renderer::Photon),
            (std::vector<std::string>{"the attenuation of 2 lights is ignored: --renderer photon "
                                      "falls off as 1/d^2, as light does"}));
}

TEST(RenderApi, WritersPickTheFormatByExtensionOrRefuse) {
  const Scene s = square_scene();
  RenderOptions o;
  o.aovs = {Aov::Depth, Aov::ObjectId, Aov::Mask};
  const Frame f = render(s, o);
  const fs::path dir = fs::temp_directory_path();
  const fs::path jpg = dir / "candela_api_out.jpg", png = dir / "candela_api_out.png";
  write_color(f, jpg.string());
  write_color(f, png.string());
  std::ifstream in(jpg, std::ios::binary);
  unsigned char magic[3] = {};
  in.read(reinterpret_cast<char*>(magic), 3);
  EXPECT_EQ(magic[0], 0xFF);  // JPEG SOI marker FF D8 FF
  EXPECT_EQ(magic[1], 0xD8);
  EXPECT_EQ(magic[2], 0xFF);
  auto read = io::read_png(png.string());
  ASSERT_TRUE(read);
  EXPECT_EQ(read->pixels, to_srgb8(f));
  EXPECT_THROW(write_color(f, (dir / "candela_api_out.bmp").string()), Exception);
  const std::vector<std::string> files = write_aovs(f, (dir / "candela_api_aov").string());
  EXPECT_EQ(files.size(), 5u);  // depth.npy, object_id.npy + .png, mask.npy + .png
  for (const std::string& p : files) EXPECT_TRUE(fs::exists(p)) << p;
}

// The (r, g, b) text after `key` in a debug_pixel story.
std::string triple_after(const std::string& text, const std::string& key) {
  const size_t k = text.find(key);
  if (k == std::string::npos) return "missing " + key;
  const size_t open = text.find('(', k), close = text.find(')', open);
  return text.substr(open, close - open + 1);
}

// The story adds up: the mean of the replayed samples is the pixel the frame shows.
TEST(RenderApi, DebugPixelReplaysThePixelTheFrameShows) {
  const Scene s = boxes_scene();
  for (Renderer r : {Renderer::Whitted, Renderer::Path}) {
    RenderOptions o;
    o.renderer = r;
    o.spp = 3;
    const std::string story = debug_pixel(s, o, 30, 35);
    const char* key = r == Renderer::Whitted ? "the mean " : "mean of 3 samples ";
    EXPECT_EQ(triple_after(story, key), triple_after(story, "pixel:     colour ")) << story;
  }
  RenderOptions o;
  const std::string raster = debug_pixel(s, o, 30, 35);
  EXPECT_NE(raster.find("passed the depth test"), std::string::npos) << raster;
  EXPECT_THROW(debug_pixel(s, o, 80, 0), Exception);
  EXPECT_THROW(debug_pixel(s, o, 0, -1), Exception);
}

// The public structs take C++20 designated initializers without -Wextra's
// missing-field-initializers (every class-type member has a default), as users write them.
TEST(RenderApi, PublicStructsTakeDesignatedInitializers) {
  const RenderOptions o{.width = 16, .height = 12, .aovs = {Aov::Depth}};
  Material m{.name = "glossy", .base_color = {0.2f, 0.4f, 0.8f}};
  m.model = Phong{.specular = 0.3f, .shininess = 40};
  Scene s = square_scene();
  s.set_material(2, m);
  s.add_light(PointLight{.position = {2, 4, 3}});
  const Frame f = render(s, o);
  EXPECT_EQ(f.width, 16);
  EXPECT_EQ(f.depth.size(), 16u * 12);
  EXPECT_EQ(std::get<Phong>(m.model).shininess, 40);
}

}  // namespace
}  // namespace candela::test
