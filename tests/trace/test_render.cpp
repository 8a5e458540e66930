// Whole frames: camera rays match the rasterizer's projection; every example renders without
// NaN or infinite pixels; pictures are bit-identical for any thread count; huge and tiny scene
// scales give the same picture; empty scenes and a camera inside glass are handled; the
// ray-traced and rasterized pictures of a scene without shadows or mirrors agree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/image_file.h"
#include "io/scene_file.h"
#include "scene/camera.h"
#include "trace/camera_rays.h"
#include "trace/render.h"

using namespace candela;
using namespace candela::trace;

namespace {

scene::Scene load(const std::string& name) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/" + name);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().to_string());
  return s.ok() ? std::move(s).value() : scene::Scene{};
}

TraceImage render(const scene::Scene& sc, TraceSettings s, int w, int h) {
  TraceImage img;
  auto r = render_trace(sc, s, w, h, img);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (!r.ok()) img.pixels.assign(size_t(w) * h, Color{});
  return img;
}

// Fraction of pixels whose 8-bit sRGB channels differ by more than `tol`.
double fraction_differing(const Image8& a, const Image8& b, int tol) {
  size_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    n += d > tol;
  }
  return double(n) / double(a.pixels.size() / 3);
}

}  // namespace

// Every point of a camera ray between the near and far planes projects onto the ray's pixel;
// rays leave the eye (orthographic: the plane through the eye, along the view direction) and
// are not bounded by near and far, which only set the rasterizer's depth range (docs/cameras.md).
// Before, rays started on the near plane and ended on the far one.
TEST(CameraRays, ProjectOntoTheirPixelsLikeTheRasterizer) {
  for (auto proj : {scene::Projection::Perspective, scene::Projection::Orthographic}) {
    scene::Camera cam;
    cam.eye = {1, 2, 5};
    cam.target = {0, 0.5f, 0};
    cam.projection = proj;
    const int w = 64, h = 36;
    auto rays = make_camera_rays(cam, w, h);
    ASSERT_TRUE(rays.ok());
    auto m = scene::camera_matrices(cam, float(w) / h);
    ASSERT_TRUE(m.ok());
    const Vec3 forward = normalize(cam.target - cam.eye);
    for (float wx : {0.5f, 10.5f, 63.5f})
      for (float wy : {0.5f, 20.5f, 35.5f}) {
        const Ray r = camera_ray(*rays, wx, wy);
        EXPECT_EQ(r.t_max, kInfinity);
        if (proj == scene::Projection::Perspective) {
          EXPECT_NEAR(length(r.o - cam.eye), 0, 1e-5f);
        } else {
          EXPECT_NEAR(dot(r.o - cam.eye, forward), 0, 1e-5f);  // on the eye's plane
          EXPECT_NEAR(dot(r.d, forward), 1, 1e-6f);
        }
        // Points at view depths near, midway and far: on the pixel, at those depths.
        for (float depth : {cam.near, (cam.near + cam.far) / 2, cam.far}) {
          const Vec3 p = r.o + r.d * (depth / dot(r.d, forward));
          const Vec4 c = m->clip_from_world * Vec4{p.x, p.y, p.z, 1};
          EXPECT_NEAR((c.x / c.w + 1) * 0.5f * w, wx, 2e-3f);
          EXPECT_NEAR((c.y / c.w + 1) * 0.5f * h, wy, 2e-3f);
          const float expected_z = depth == cam.near ? -1.0f : depth == cam.far ? 1.0f : c.z / c.w;
          EXPECT_NEAR(c.z / c.w, expected_z, 1e-3f);
        }
      }
  }
}

TEST(Render, NoNanOrInfinitePixelsInAnyExample) {
  size_t scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CANDELA_EXAMPLES)) {
    if (entry.path().extension() != ".json") continue;
    auto sc = io::load_scene_file(entry.path().string());
    if (!sc) continue;  // e.g. bunny_glass.json without ../shared/data
    for (int spp : {1, 2}) {
      TraceSettings s;
      s.spp = spp;
      s.threads = 2;
      const TraceImage img = render(*sc, s, 96, 54);
      for (const Color& c : img.pixels) ASSERT_TRUE(is_finite(c)) << entry.path();
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 4u);
}

TEST(Render, BitIdenticalForAnyThreadCount) {
  const scene::Scene sc = load("whitted.json");
  TraceSettings s;
  s.spp = 4;
  s.filter = PixelFilter::Tent;
  s.seed = 9;
  s.threads = 1;
  const TraceImage a = render(sc, s, 80, 45);
  s.threads = 3;
  const TraceImage b = render(sc, s, 80, 45);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)));
}

TEST(Render, AllAccelerationStructuresGiveTheSamePicture) {
  const scene::Scene sc = load("demo.json");
  TraceSettings s;
  s.threads = 2;
  s.accel = AccelKind::Bvh;
  const TraceImage a = render(sc, s, 64, 36);
  s.accel = AccelKind::Grid;
  const TraceImage b = render(sc, s, 64, 36);
  s.accel = AccelKind::None;
  const TraceImage c = render(sc, s, 64, 36);
  s.accel = AccelKind::Kd;
  const TraceImage k = render(sc, s, 64, 36);
  EXPECT_EQ(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)));
  EXPECT_EQ(0, std::memcmp(a.pixels.data(), c.pixels.data(), a.pixels.size() * sizeof(Color)));
  ASSERT_EQ(a.pixels.size(), k.pixels.size());
  EXPECT_EQ(0, std::memcmp(a.pixels.data(), k.pixels.data(), a.pixels.size() * sizeof(Color)));
}

TEST(Render, HugeAndTinySceneScalesGiveThePicture) {
  const scene::Scene base = load("whitted.json");
  TraceSettings s;
  s.threads = 2;
  const Image8 ref = to_srgb8(render(base, s, 96, 54));
  for (float k : {1e-4f, 1e6f}) {
    scene::Scene sc = base;
    sc.camera.eye = sc.camera.eye * k;
    sc.camera.target = sc.camera.target * k;
    sc.camera.near *= k;
    sc.camera.far *= k;
    for (scene::Light& l : sc.lights)
      if (auto* p = std::get_if<scene::PointLight>(&l)) p->position = p->position * k;
    // Absorption is per world-space length; the checker lives in object space, which the
    // scaled root nodes do not change.
    for (scene::Material& m : sc.materials) m.phong()->absorption = m.phong()->absorption * (1 / k);
    for (scene::NodeId r : sc.roots) sc.nodes[r].local = scale({k, k, k}) * sc.nodes[r].local;
    const TraceImage img = render(sc, s, 96, 54);
    for (const Color& c : img.pixels) ASSERT_TRUE(is_finite(c));
    // Rounding moves a few silhouette and shadow-edge pixels; the picture is the same.
    EXPECT_LT(fraction_differing(ref, to_srgb8(img), 8), 0.02) << "scale " << k;
  }
}

TEST(Render, EmptySceneIsTheBackgroundAndBadSettingsAreErrors) {
  scene::Scene sc;
  sc.materials.push_back({});
  TraceSettings s;
  const TraceImage img = render(sc, s, 8, 8);
  for (const Color& c : img.pixels) EXPECT_EQ(c, sc.image.background);
  TraceImage out;
  s.spp = 0;
  EXPECT_FALSE(render_trace(sc, s, 8, 8, out).ok());
  s.spp = 1;
  s.max_depth = -1;
  EXPECT_FALSE(render_trace(sc, s, 8, 8, out).ok());
  s.max_depth = 8;
  EXPECT_FALSE(render_trace(sc, s, 0, 8, out).ok());
  sc.camera.up = {0, 0, 1};  // parallel to the view direction
  EXPECT_FALSE(render_trace(sc, s, 8, 8, out).ok());
}

TEST(Render, CameraInsideAGlassSphere) {
  scene::Scene sc = load("whitted.json");
  sc.camera.eye = {0.2f, 1.1f, 1.3f};  // the glass ball's centre is (0.2, 1, 1.3)
  sc.camera.target = {0.2f, 1.0f, -3};
  TraceSettings s;
  s.threads = 2;
  TraceImage img;
  auto st = render_trace(sc, s, 64, 36, img);
  ASSERT_TRUE(st.ok());
  for (const Color& c : img.pixels) ASSERT_TRUE(is_finite(c));
  EXPECT_GT(st->rays.refraction, 0u);
  EXPECT_LE(st->rays.depth[9], 0u);  // --max-depth 8 holds
}

// The rasterizer (through the candela binary, which the build makes alongside this test) and
// the ray tracer, on the tessellated demo scene without shadows: both use shading::phong on
// the same triangles, so they differ only where the two sample geometry differently (edges,
// rasterizer's fixed-point snapping) and in Gouraud/flat materials, which the tracer lights per
// pixel. Threshold: at most 3% of pixels differ by more than 12 levels of 255 (measured: 1.0%,
// and 3.2% by more than 2 levels).
TEST(Render, RasterAndRayTracedPicturesAgree) {
  const std::string binary = CANDELA_BINARY;
  if (!std::filesystem::exists(binary)) GTEST_SKIP() << binary << " not built";
  scene::Scene sc = load("shading.json");
  const std::string png =
      (std::filesystem::temp_directory_path() / "candela_trace_raster.png").string();
  const std::string cmd = binary + " render " + CANDELA_EXAMPLES + "/shading.json -o " + png +
                          " --width 160 --height 90 > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto raster = io::read_png(png, 3);
  ASSERT_TRUE(raster.ok());
  TraceSettings s;
  s.threads = 2;
  s.tessellate = true;
  s.max_depth = 0;  // no reflection or refraction
  const Image8 traced = to_srgb8(render(sc, s, 160, 90));
  const double diff = fraction_differing(*raster, traced, 12);
  std::printf(
      "raster vs ray traced: %.4f of pixels differ by more than 12/255 (%.4f by more than 2)\n",
      diff, fraction_differing(*raster, traced, 2));
  EXPECT_LT(diff, 0.03) << "fraction of pixels differing: " << diff;
  std::filesystem::remove(png);
}
