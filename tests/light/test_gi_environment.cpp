// Environment maps (src/light/environment.*, src/io/environment_file.*):
// - direction <-> (u, v) conventions (u = 0.5 looks down -z, v = 0 is +y) and the round trip
//   under a rotation;
// - the solid-angle density integrates to 1 over the sphere (1%, a 1024x512 quadrature) and a
//   sample's density equals environment_pdf in its direction;
// - a missing, an undecodable and an absurdly large (header only) map are errors naming the
//   file; an .hdr written and read back keeps its texels to RGBE precision, a float .exr exactly;
// - white furnace with a constant map of 1: a diffuse sphere of albedo 0.5 shows 0.5 within
//   noise, like the uniform colour, for the path tracer; the photon mapper's global map alone
//   (photons emitted from the environment) within 5%; the background reads exactly 1;
// - thread-count determinism (1 vs 3 threads, bit-identical) on examples/sky_spheres.json;
// - a map that is black but for a 2x2-texel patch of 5000 over a Lambert plane: NEE with importance
//   sampling and BSDF sampling alone agree on the mean within 4 standard errors, and BSDF
//   sampling's variance per sample is over 20 times larger (measured 63x).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/rng.h"
#include "gi_test_scenes.h"
#include "io/environment_file.h"
#include "io/exr_file.h"
#include "io/scene_file.h"
#include "light/environment.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;
using namespace candela::test;

namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("candela_env_" + name)).string();
}

scene::EnvironmentMap patch_map() {
  scene::EnvironmentMap m;
  m.width = 64, m.height = 32;
  m.texels.assign(64 * 32, Color{});
  for (int j = 8; j < 10; ++j)
    for (int i = 20; i < 22; ++i) m.texels[size_t(j) * 64 + size_t(i)] = {5000, 5000, 5000};
  return m;
}

std::string furnace(const std::string& environment) {
  return R"({
    "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov_y": 40},
    "environment": )" +
         environment + R"(,
    "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"}},
    "nodes": [{"shape": {"type": "sphere", "radius": 1}, "material": "grey"}]
  })";
}

}  // namespace

TEST(GiEnvironment, DirectionConventions) {
  scene::EnvironmentMap m = patch_map();
  Environment e = make_environment(m);
  const Vec3 front = environment_direction(e, {0.5f, 0.5f});
  EXPECT_NEAR(front.z, -1, 1e-6f);
  const Vec3 right = environment_direction(e, {0.75f, 0.5f});
  EXPECT_NEAR(right.x, 1, 1e-6f);
  EXPECT_NEAR(environment_direction(e, {0.3f, 0.0f}).y, 1, 1e-6f);
  m.rotation_deg = 37;
  e = make_environment(m);
  SampleRng rng{9};
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv{rng.next(), 0.01f + 0.98f * rng.next()};
    const Vec2 back = environment_uv(e, environment_direction(e, uv));
    ASSERT_NEAR(back.x, uv.x, 1e-4f);
    ASSERT_NEAR(back.y, uv.y, 1e-4f);
  }
}

TEST(GiEnvironment, DensityIntegratesToOne) {
  scene::EnvironmentMap m = patch_map();
  m.rotation_deg = 20;
  for (size_t i = 0; i < m.texels.size(); i += 7) m.texels[i] = {0.3f, 0.2f, 0.1f};  // some sky
  const Environment e = make_environment(m);
  constexpr int nu = 1024, nv = 512;
  double integral = 0;
  for (int j = 0; j < nv; ++j) {
    const double theta = 3.14159265358979 * (j + 0.5) / nv;
    for (int i = 0; i < nu; ++i) {
      const double phi = 2 * 3.14159265358979 * (i + 0.5) / nu;
      const Vec3 w{float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                   float(std::sin(theta) * std::sin(phi))};
      integral += environment_pdf(e, w) * std::sin(theta) * (3.14159265358979 / nv) *
                  (2 * 3.14159265358979 / nu);
    }
  }
  EXPECT_NEAR(integral, 1.0, 0.01);
  SampleRng rng{4};
  for (int i = 0; i < 1000; ++i) {
    EnvironmentSample s;
    if (!sample_environment(e, rng.next(), rng.next(), s)) continue;
    ASSERT_NEAR(s.pdf, environment_pdf(e, s.wi), 2e-3f * s.pdf);
  }
}

TEST(GiEnvironment, LoadErrorsNameTheFile) {
  const std::string missing = temp_file("missing.hdr");
  std::filesystem::remove(missing);
  auto a = io::load_environment_map(missing);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().to_string().find(missing), std::string::npos) << a.error().to_string();

  const std::string garbage = temp_file("garbage.hdr");
  std::ofstream(garbage) << "not an image at all";
  auto b = io::load_environment_map(garbage);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().to_string().find(garbage), std::string::npos);
  EXPECT_NE(b.error().to_string().find("cannot decode"), std::string::npos)
      << b.error().to_string();

  const std::string huge = temp_file("huge.hdr");  // a header promising 100000 x 100000 texels
  std::ofstream(huge, std::ios::binary)
      << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n";
  auto c = io::load_environment_map(huge);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().to_string().find("100000x100000"), std::string::npos)
      << c.error().to_string();

  // Through the scene file: the error names the key and the file.
  auto d = io::parse_scene_json(R"({"environment": {"map": ")" + missing + R"("}})", "t.json", ".");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().to_string().find("environment.map"), std::string::npos)
      << d.error().to_string();
  EXPECT_NE(d.error().to_string().find(missing), std::string::npos);

  const std::string ok = temp_file("roundtrip.hdr");
  const scene::EnvironmentMap m = patch_map();
  ASSERT_TRUE(io::write_hdr(ok, m.width, m.height, m.texels).ok());
  auto e = io::load_environment_map(ok);
  ASSERT_TRUE(e.ok()) << e.error().to_string();
  ASSERT_EQ(e->width, 64);
  ASSERT_EQ(e->height, 32);
  for (size_t i = 0; i < m.texels.size(); ++i)
    ASSERT_NEAR(e->texels[i].x, m.texels[i].x, 0.01f * m.texels[i].x) << i;
  for (const std::string& f : {garbage, huge, ok}) std::filesystem::remove(f);
}

TEST(GiEnvironment, ExrMapLoadsItsFloats) {
  // A 4x2 float EXR (R, G, B; rows top first) comes back exactly, top row first.
  const std::string file = temp_file("map.exr");
  std::vector<io::ExrChannel> ch{{"R", {}}, {"G", {}}, {"B", {}}};
  for (int i = 0; i < 8; ++i) {
    ch[0].values.push_back(float(i) * 0.5f);
    ch[1].values.push_back(1000.0f + float(i));
    ch[2].values.push_back(1e-3f * float(i));
  }
  ASSERT_TRUE(io::write_exr(file, 4, 2, ch).ok());
  auto m = io::load_environment_map(file);
  ASSERT_TRUE(m.ok()) << m.error().to_string();
  ASSERT_EQ(m->width, 4);
  ASSERT_EQ(m->height, 2);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(m->texels[i].x, ch[0].values[i]) << i;
    EXPECT_EQ(m->texels[i].y, ch[1].values[i]) << i;
    EXPECT_EQ(m->texels[i].z, ch[2].values[i]) << i;
  }
  std::filesystem::remove(file);
}

TEST(GiEnvironment, ConstantMapIsAWhiteFurnace) {
  const std::string file = temp_file("white.hdr");
  ASSERT_TRUE(io::write_hdr(file, 16, 8, std::vector<Color>(16 * 8, Color{1, 1, 1})).ok());
  const scene::Scene mapped =
      parse_scene(furnace(R"({"map": ")" + file + R"(", "rotation_deg": 30})"));
  ASSERT_TRUE(mapped.environment_map.has_value());
  const scene::Scene uniform = parse_scene(furnace("[1, 1, 1]"));
  GiSettings g;
  g.spp = 64;
  // The centre 4x4 pixels of 16x16 lie on the sphere.
  const auto centre = [](const TraceImage& img) {
    double s = 0;
    for (int y = 6; y < 10; ++y)
      for (int x = 6; x < 10; ++x) s += img.at(x, y).y;
    return s / 16;
  };
  TraceImage a, b;
  const GiMean ma = render_mean(mapped, g, 16, 16, &a);
  const GiMean mb = render_mean(uniform, g, 16, 16, &b);
  EXPECT_NEAR(centre(a), 0.5, 0.02);
  EXPECT_NEAR(centre(b), 0.5, 0.02);
  EXPECT_NEAR(ma.value, mb.value, 4 * std::hypot(ma.stderr_, mb.stderr_));
  EXPECT_NEAR(a.at(0, 0).y, 1.0f, 1e-6f);  // the map itself, bilinear over equal texels

  g.method = GiMethod::Photon;  // the global map alone: every photon comes from the environment
  g.spp = 4;
  g.photon.global_photons = 400000;
  g.photon.caustic_photons = 0;
  g.photon.gather_rays = 0;
  TraceImage p;
  render_mean(mapped, g, 16, 16, &p);
  EXPECT_NEAR(centre(p), 0.5, 0.025);
  std::printf("furnace: map %.4f, uniform %.4f, photon map %.4f\n", centre(a), centre(b),
              centre(p));
  std::filesystem::remove(file);
}

TEST(GiEnvironment, ImportanceSamplingBeatsBsdfSamplingOnASmallBrightPatch) {
  const std::string file = temp_file("patch.hdr");
  const scene::EnvironmentMap m = patch_map();
  ASSERT_TRUE(io::write_hdr(file, m.width, m.height, m.texels).ok());
  const scene::Scene s = parse_scene(R"({
    "camera": {"eye": [0, 2, 0.001], "target": [0, 0, 0], "fov_y": 1},
    "environment": {"map": ")" + file +
                                     R"(", "intensity": 1},
    "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"}},
    "nodes": [{"shape": {"type": "plane", "size_x": 10, "size_z": 10}, "material": "grey"}]
  })");
  GiSettings g;
  g.spp = 256;
  g.path.max_depth = 1;
  const GiMean nee = render_mean(s, g, 8, 8);
  g.path.nee = false;
  g.spp = 4096;
  const GiMean bsdf = render_mean(s, g, 8, 8);
  EXPECT_GT(nee.value, 0.1);
  EXPECT_NEAR(nee.value, bsdf.value, 4 * std::hypot(nee.stderr_, bsdf.stderr_))
      << "nee " << nee.value << " +- " << nee.stderr_ << ", bsdf " << bsdf.value << " +- "
      << bsdf.stderr_;
  std::printf("patch: nee %.5f +- %.5f (var %.4g), bsdf %.5f +- %.5f (var %.4g)\n", nee.value,
              nee.stderr_, nee.pixel_variance, bsdf.value, bsdf.stderr_, bsdf.pixel_variance);
  EXPECT_GT(bsdf.pixel_variance, 20 * nee.pixel_variance)
      << "variance per sample: bsdf " << bsdf.pixel_variance << ", nee " << nee.pixel_variance;
  std::filesystem::remove(file);
}

TEST(GiEnvironment, ThreadCountDeterminismWithMapAndDisk) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/sky_spheres.json");
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  ASSERT_TRUE(s->environment_map.has_value());
  for (GiMethod method : {GiMethod::Path, GiMethod::Photon}) {
    GiSettings g;
    g.method = method;
    g.spp = 2;
    g.photon.global_photons = 10000;
    g.photon.caustic_photons = 10000;
    g.photon.gather_rays = 1;
    g.threads = 1;
    TraceImage a, b;
    render_mean(*s, g, 24, 24, &a);
    g.threads = 3;
    render_mean(*s, g, 24, 24, &b);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i) {
      ASSERT_EQ(a.pixels[i].x, b.pixels[i].x) << i;
      ASSERT_EQ(a.pixels[i].y, b.pixels[i].y) << i;
      ASSERT_EQ(a.pixels[i].z, b.pixels[i].z) << i;
    }
  }
}
