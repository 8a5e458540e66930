// Light transport that does not depend on where the scene sits, against analytic answers.
// - Translation: examples/cornell_diffuse.json (its green wall lies in x = 0, its floor in
//   y = 0) rendered at the origin and translated by 1, 1e3 and 1e-3 (scene and camera) gives the
//   same mean luminance per wall within 4 combined standard errors, with the walls as analytic
//   planes and as triangles, for the path tracer (64x64, 32 spp) and the photon mapper (one
//   final-gather ray per sample, 8 spp) [~10 s on a loaded machine]. A secondary ray that restarts
//   on its own surface darkens the green wall by about 12% at the origin and not when translated.
// - Direct irradiance: with the blocks taken out, a narrow camera inside the box looks at the
// centre of each wall; with
//   direct light only the pixel is rho / pi * Le * E, E the irradiance of the light rectangle by
//   Lambert's polygon formula (the ceiling sees only the light's back: 0) [< 1 s].
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "color/color_space.h"
#include "gi_test_scenes.h"
#include "io/scene_file.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::light;
using namespace candela::test;

namespace {

scene::Scene cornell(bool triangles, bool blocks = true) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  EXPECT_TRUE(s.ok());
  if (!s.ok()) return {};
  if (triangles)
    for (scene::Mesh& m : s->meshes) m.analytic.kind = scene::AnalyticKind::None;
  if (!blocks)
    std::erase_if(s->roots, [&](scene::NodeId r) {
      return s->nodes[r].name.find("block") != std::string::npos;
    });
  return std::move(s).value();
}

scene::Scene translated(scene::Scene s, Vec3 t) {
  for (scene::NodeId r : s.roots) s.nodes[r].local = translate(t) * s.nodes[r].local;
  s.camera.eye += t;
  s.camera.target += t;
  EXPECT_TRUE(s.lights.empty());
  return s;
}

struct Region {
  const char* name;
  int x0, y0, x1, y1;
};
// Pixel boxes (64x64, top row first) inside each wall in the camera's view.
constexpr Region kWalls[] = {{"red", 2, 20, 7, 45},
                             {"green", 57, 20, 62, 45},
                             {"back", 20, 10, 44, 20},
                             {"ceiling", 25, 2, 39, 5},
                             {"floor", 15, 59, 25, 63}};
constexpr int kWallCount = sizeof(kWalls) / sizeof(kWalls[0]);

struct RegionMeans {
  double mean[kWallCount] = {}, stderr_[kWallCount] = {};
};

RegionMeans region_means(const scene::Scene& s, const GiSettings& g) {
  trace::TraceImage img;
  GiAccumulator acc;
  auto r = render_gi(s, g, 64, 64, img, &acc);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  RegionMeans out;
  if (!r.ok()) return out;
  EXPECT_EQ(r->rays.nonfinite, 0u);
  const double n_samples = acc.samples;
  for (int k = 0; k < kWallCount; ++k) {
    const Region& w = kWalls[k];
    double sum = 0, var = 0;
    int n = 0;
    for (int y = w.y0; y < w.y1; ++y)
      for (int x = w.x0; x < w.x1; ++x) {
        const size_t i = size_t(y) * 64 + size_t(x);
        const double m = color::luminance(acc.mean(i));
        sum += m;
        var += std::max(0.0, acc.sum_sq[i] / n_samples - m * m) / (n_samples - 1);
        ++n;
      }
    out.mean[k] = sum / n;
    out.stderr_[k] = std::sqrt(var) / n;
  }
  return out;
}

void expect_translation_invariant(const GiSettings& g, bool triangles, const char* what) {
  const scene::Scene base = cornell(triangles);
  const RegionMeans at_origin = region_means(base, g);
  for (float t : {1.0f, 1e3f, 1e-3f}) {
    const RegionMeans moved = region_means(translated(base, Vec3{t, t, t}), g);
    for (int k = 0; k < kWallCount; ++k) {
      const double a = at_origin.mean[k], b = moved.mean[k];
      const double tol = 4 * std::hypot(at_origin.stderr_[k], moved.stderr_[k]);
      std::printf("%s %-9s %-7s origin %.5f  +%g %.5f  (%+.2f%%, 4 sigma %.2f%%)\n", what,
                  triangles ? "triangles" : "planes", kWalls[k].name, a, double(t), b,
                  100 * (b - a) / a, 100 * tol / a);
      EXPECT_NEAR(a, b, tol) << what << " " << kWalls[k].name << " translated by " << t;
    }
  }
}

}  // namespace

TEST(GiTransport, PathTracedCornellBoxIsTranslationInvariant) {
  GiSettings g;
  g.spp = 32;
  for (bool triangles : {false, true}) expect_translation_invariant(g, triangles, "path");
}

TEST(GiTransport, PhotonMappedCornellBoxIsTranslationInvariant) {
  GiSettings g;
  g.method = GiMethod::Photon;
  g.spp = 8;
  g.photon.global_photons = 50000;
  g.photon.caustic_photons = 0;
  g.photon.gather_rays = 1;
  for (bool triangles : {false, true}) expect_translation_invariant(g, triangles, "photon");
}

namespace {

// Irradiance at x (unit normal n) from a uniform Lambertian polygon of unit radiance that x
// sees whole and from its front (Lambert; Arvo 1995, "Applications of irradiance tensors").
double polygon_irradiance(Vec3 x, Vec3 n, const Vec3* v, int count) {
  double e = 0;
  for (int i = 0; i < count; ++i) {
    const Vec3 a = normalize(v[i] - x), b = normalize(v[(i + 1) % count] - x);
    const Vec3 c = cross(a, b);
    const double len = length(c);
    if (len == 0) continue;
    const double angle = std::atan2(len, double(dot(a, b)));
    e += angle * dot(c, n) / len;
  }
  return std::fabs(e) / 2;
}

}  // namespace

TEST(GiTransport, DirectIrradianceOnEveryWallMatchesLambertsFormula) {
  for (bool triangles : {false, true})
    for (float t : {0.0f, 1e3f}) {
      const Vec3 shift{t, t, t};
      scene::Scene s = translated(cornell(triangles, false), shift);
      // The light: the node with the emissive material, a plane of size.x by size.z in its y = 0.
      const scene::Node* light = nullptr;
      for (const scene::Node& nd : s.nodes)
        if (nd.material != scene::kNone && max_component(s.materials[nd.material].emissive) > 0)
          light = &nd;
      ASSERT_NE(light, nullptr);
      const Vec3 size = s.meshes[light->mesh].analytic.size;
      Vec3 corners[4];
      const float sx[4] = {-1, 1, 1, -1}, sz[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k)
        corners[k] =
            transform_point(light->local, Vec3{sx[k] * size.x / 2, 0, sz[k] * size.z / 2}) - shift;
      const Color le = s.materials[light->material].emissive;
      struct Wall {
        const char* name;
        Vec3 point, normal;
        const char* material;
        bool lit;
      };
      const Wall walls[] = {{"floor", {0.278f, 0, 0.2795f}, {0, 1, 0}, "white", true},
                            {"green", {0, 0.2744f, 0.2795f}, {1, 0, 0}, "green", true},
                            {"red", {0.556f, 0.2744f, 0.2795f}, {-1, 0, 0}, "red", true},
                            {"back", {0.278f, 0.2744f, 0.559f}, {0, 0, -1}, "white", true},
                            {"ceiling", {0.2f, 0.5488f, 0.2f}, {0, -1, 0}, "white", false}};
      for (const Wall& w : walls) {
        Color rho;
        for (const scene::Material& m : s.materials)
          if (m.name == w.material) rho = m.color;
        const double e = w.lit ? polygon_irradiance(w.point, w.normal, corners, 4) : 0;
        const double expected = color::luminance(rho * le) / 3.14159265358979 * e;
        const Vec3 eye = w.point + w.normal * 0.2f;
        s.camera.eye = eye + shift;
        s.camera.target = w.point + shift;
        s.camera.up = std::fabs(w.normal.y) > 0.5f ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
        s.camera.fov_y_deg = 0.5f;
        GiSettings g;
        g.spp = 256;
        g.path.max_depth = 1;  // direct light only
        const GiMean m = render_mean(s, g, 4, 4);
        std::printf("direct %-9s +%g %-7s expected %.5f path %.5f +- %.5f (%+.2f%%)\n",
                    triangles ? "triangles" : "planes", double(t), w.name, expected, m.value,
                    m.stderr_, expected > 0 ? 100 * (m.value - expected) / expected : 0.0);
        EXPECT_NEAR(m.value, expected, 4 * m.stderr_ + 0.003 * expected + 1e-7)
            << w.name << " translated by " << t;
        if (w.lit) {
          EXPECT_LT(m.stderr_, 0.005 * expected);
        }
      }
    }
}

namespace {

// Inside the closed unit box with every wall emitting Le and reflecting rho (diffuse), the
// radiance everywhere is Le / (1 - rho): every bounce counts. A hard cap of N bounces gives
// Le (1 - rho^(N+1)) / (1 - rho) instead (rho = 0.9, N = 16: -16.7%).
scene::Scene glowing_closed_box(float rho, float le) {
  scene::Scene s = closed_box();
  s.materials[0].color = {rho, rho, rho};
  s.materials[0].emissive = {le, le, le};
  s.camera.eye = {0.5f, 0.5f, 0.5f};
  s.camera.target = {0.3f, 0.4f, 1};
  s.camera.fov_y_deg = 60;
  return s;
}

}  // namespace

TEST(GiTransport, BrightClosedBoxKeepsEveryBounceAtTheDefaults) {
  const scene::Scene s = glowing_closed_box(0.9f, 0.1f);
  const double expected = 0.1 / (1 - 0.9);
  GiSettings g;
  g.spp = 64;
  const GiMean path = render_mean(s, g, 16, 16);
  std::printf("closed box rho 0.9: expected %.4f path %.4f +- %.4f\n", expected, path.value,
              path.stderr_);
  // The default cap of 64 bounces leaves rho^65 = 0.1% of the light out.
  EXPECT_NEAR(path.value, expected, 4 * path.stderr_ + 0.002 * expected);
  EXPECT_LT(path.stderr_, 0.01 * expected);
  g.method = GiMethod::Photon;
  g.photon.global_photons = 20000;
  g.photon.caustic_photons = 0;
  g.photon.gather_rays = 1;
  g.spp = 8;
  const GiMean photon = render_mean(s, g, 8, 8);
  std::printf("closed box rho 0.9: photon %.4f +- %.4f\n", photon.value, photon.stderr_);
  EXPECT_NEAR(photon.value, expected, 4 * photon.stderr_ + 0.02 * expected);
  // A cap that binds loses what the formula says.
  g.method = GiMethod::Path;
  g.spp = 64;
  g.path.max_depth = 4;
  const double capped_expected = 0.1 * (1 - std::pow(0.9, 5)) / (1 - 0.9);
  const GiMean capped = render_mean(s, g, 16, 16);
  std::printf("closed box rho 0.9, 4 bounces: expected %.4f path %.4f +- %.4f\n", capped_expected,
              capped.value, capped.stderr_);
  EXPECT_NEAR(capped.value, capped_expected, 4 * capped.stderr_ + 0.002 * capped_expected);
}

TEST(GiTransport, RouletteSurvivesFullThroughputAndReweightsTheRest) {
  SampleRng rng = SampleRng::make(1, 2, 3, 4);
  int survived = 0;
  for (int i = 0; i < 4000; ++i) {
    Color full{1, 0.5f, 0.2f};
    ASSERT_TRUE(survive_russian_roulette(full, rng));
    ASSERT_EQ(full, (Color{1, 0.5f, 0.2f}));  // q = 1: no reweighting
    Color half{0.5f, 0.25f, 0};
    if (survive_russian_roulette(half, rng)) {
      ++survived;
      ASSERT_EQ(half, (Color{1, 0.5f, 0}));
    }
  }
  EXPECT_NEAR(survived / 4000.0, 0.5, 4 * std::sqrt(0.25 / 4000));
}

TEST(GiTransport, BounceCapsOutOfRangeAreErrors) {
  const scene::Scene s = glowing_closed_box(0.5f, 1);
  trace::TraceImage img;
  GiSettings g;
  g.photon.max_bounces = -1;
  auto r = render_gi(s, g, 4, 4, img);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("between 0 and 64"), std::string::npos)
      << r.error().to_string();
  g.photon.max_bounces = 65;
  EXPECT_FALSE(render_gi(s, g, 4, 4, img).ok());
  g.photon.max_bounces = 64;
  g.path.max_depth = 65;
  EXPECT_FALSE(render_gi(s, g, 4, 4, img).ok());
  g.path.max_depth = 64;
  EXPECT_TRUE(render_gi(s, g, 4, 4, img).ok());
}
