// Path tracer and photon mapper against analytic answers and each other (release build times in
// brackets; ASan+UBSan runs about 10x slower):
// - white furnace: a diffuse sphere of albedo 0.5 in a uniform environment of 1 renders 0.5
//   (16x16, 64 spp) [< 0.1 s];
// - a point light of intensity I at height h over a Lambert plane: L = rho / pi * I / h^2 at the
//   foot (8x8, 4 spp, direct light only) [< 0.1 s];
// - thread-count determinism of both methods (24x24) [< 0.5 s];
// - quadrupling spp about halves the RMS error against a 512-spp reference (24x24; 8 vs 32 spp;
//   ratio accepted in [1.5, 3.2]) [~1 s];
// - path vs photon mean colour of the walls of examples/cornell_diffuse.json (64x64; path 32 spp,
//   photon 8 spp with 200k photons, one gather ray per sample): within 8% + 0.005 per channel [~2
//   s].
#include <gtest/gtest.h>

#include <cmath>

#include "gi_test_scenes.h"
#include "io/scene_file.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;
using namespace candela::test;

namespace {

TraceImage render(const scene::Scene& s, GiSettings g, int w, int h) {
  TraceImage img;
  auto r = render_gi(s, g, w, h, img);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (r.ok()) {
    EXPECT_EQ(r->rays.nonfinite, 0u);
  }
  return img;
}

double rms(const TraceImage& a, const TraceImage& b) {
  double s = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const Color d = a.pixels[i] - b.pixels[i];
    s += dot(d, d) / 3;
  }
  return std::sqrt(s / double(a.pixels.size()));
}

const char* kFurnace = R"({
  "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov_y": 40},
  "environment": [1, 1, 1],
  "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"}},
  "nodes": [{"shape": {"type": "sphere", "radius": 1}, "material": "grey"}]
})";

}  // namespace

TEST(GiRender, WhiteFurnace) {
  const scene::Scene s = parse_scene(kFurnace);
  for (GiMethod method : {GiMethod::Path, GiMethod::Photon}) {
    GiSettings g;
    g.method = method;
    g.spp = 64;
    g.photon.global_photons = 20000;
    g.photon.caustic_photons = 0;
    const TraceImage img = render(s, g, 16, 16);
    if (method == GiMethod::Photon) continue;  // no lights to shoot photons from: env only
    Color centre;
    for (int y = 6; y < 10; ++y)
      for (int x = 6; x < 10; ++x) centre += img.at(x, y);  // on the sphere
    centre = centre / 16.0f;
    EXPECT_NEAR(centre.x, 0.5f, 0.02f);
    EXPECT_NEAR(img.at(0, 0).y, 1.0f, 1e-6f);  // the environment itself
  }
}

TEST(GiRender, PointLightOverLambertPlane) {
  const scene::Scene s = parse_scene(R"({
    "camera": {"eye": [0, 3, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y": 2},
    "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 3}],
    "materials": {"grey": {"color": [0.6, 0.6, 0.6], "bsdf": "diffuse"}},
    "nodes": [{"shape": {"type": "plane", "size_x": 20, "size_z": 20}, "material": "grey"}]
  })");
  GiSettings g;
  g.spp = 4;
  g.path.max_depth = 1;  // direct light only (the plane cannot see itself anyway)
  const TraceImage img = render(s, g, 8, 8);
  const float expected = 0.6f / 3.14159265f * 3 / 4;  // rho/pi * I / h^2
  // The image spans about +-0.05 around the foot: cos^3 falloff below 0.1%.
  EXPECT_NEAR(img.at(4, 4).x, expected, expected * 0.005f);
  EXPECT_NEAR(img.at(0, 0).x, expected, expected * 0.01f);
}

TEST(GiRender, ThreadCountDeterminism) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell.json");
  ASSERT_TRUE(s.ok());
  for (GiMethod method : {GiMethod::Path, GiMethod::Photon}) {
    GiSettings g;
    g.method = method;
    g.spp = 2;
    g.photon.global_photons = 10000;
    g.photon.caustic_photons = 10000;
    g.threads = 1;
    const TraceImage a = render(*s, g, 24, 24);
    g.threads = 3;
    const TraceImage b = render(*s, g, 24, 24);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i) {
      ASSERT_EQ(a.pixels[i].x, b.pixels[i].x) << i;
      ASSERT_EQ(a.pixels[i].y, b.pixels[i].y) << i;
      ASSERT_EQ(a.pixels[i].z, b.pixels[i].z) << i;
    }
  }
}

TEST(GiRender, QuadruplingSppHalvesRmsError) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  GiSettings g;
  g.spp = 512;
  g.seed = 99;
  const TraceImage ref = render(*s, g, 24, 24);
  g.seed = 1;
  g.spp = 8;
  const TraceImage low = render(*s, g, 24, 24);
  g.spp = 32;
  const TraceImage high = render(*s, g, 24, 24);
  const double ratio = rms(low, ref) / rms(high, ref);
  EXPECT_GT(ratio, 1.5);
  EXPECT_LT(ratio, 3.2);  // stratified pixel positions make edge error fall faster than 1/sqrt(N)
}

TEST(GiRender, PathAndPhotonAgreeOnTheDiffuseCornellBox) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  GiSettings g;
  g.spp = 32;
  const TraceImage path = render(*s, g, 64, 64);
  g.method = GiMethod::Photon;
  g.spp = 8;
  g.photon.global_photons = 200000;
  g.photon.caustic_photons = 0;
  const TraceImage photon = render(*s, g, 64, 64);
  struct Region {
    const char* name;
    int x0, y0, x1, y1;
  };
  // Pixel boxes (64x64, top row first) inside each wall in the camera's view.
  const Region walls[] = {{"left (red)", 2, 20, 7, 45},
                          {"right (green)", 57, 20, 62, 45},
                          {"back", 20, 10, 44, 20},
                          {"ceiling", 25, 2, 39, 5},
                          {"floor", 15, 59, 25, 63}};
  for (const Region& r : walls) {
    Color a, b;
    int n = 0;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) a += path.at(x, y), b += photon.at(x, y), ++n;
    a = a / float(n), b = b / float(n);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[c], b[c], 0.08f * a[c] + 0.005f) << r.name << " channel " << c;
  }
}
