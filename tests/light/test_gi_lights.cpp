// Disk area lights and power-based light picking against closed forms (noise bounds are 4 standard
// errors of the image mean, from the renderer's own per-pixel variance):
// - the concentric mapping is uniform on the disk (mean r^2 = 1/2, quadrant counts equal);
// - a disk in the scene file is intersected exactly (inside r: hit; just outside: miss);
// - a disk of radius r and radiance L facing down at height h over a Lambert plane of albedo rho:
//   E = pi L r^2 / (h^2 + r^2) at the foot, so the plane shows rho L r^2 / (h^2 + r^2); path tracer
//   (NEE + MIS) and photon mapper (its shadow-ray direct light) agree within noise, and the
//   photon map alone (1M photons, k = 1000) within 10% (density estimation is biased and noisy);
// - every photon from a lone disk light carries its full power pi A L, from a point on the disk;
// - pick probabilities are proportional to power for area (pi A L, x2 two-sided), point (4 pi I),
//   spot (2 pi (1 - (cos_i + cos_o)/2) I) and directional (pi R^2 E) lights; a bright and a dim
//   light render the same mean with power and uniform picking;
// - examples/cornell_disk.json (disk light of the quad's area) renders the mean of
//   cornell_diffuse.json within noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "gi_test_scenes.h"
#include "io/scene_file.h"
#include "light/bsdf.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;
using namespace candela::test;

namespace {

// rho = 0.5, L = 2 (grey), r = 0.5, h = 1; the camera looks at the foot from the side, below the
// disk, with a 0.2 degree field (the footprint is ~0.01 wide, where E is flat to 1e-4).
const char* kDiskOverPlane = R"({
  "camera": {"eye": [1.5, 0.8, 0], "target": [0, 0, 0], "fov_y": 0.2},
  "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"},
                "lamp": {"color": [0, 0, 0], "bsdf": "diffuse", "emissive": [2, 2, 2]}},
  "nodes": [{"shape": {"type": "plane", "size_x": 40, "size_z": 40}, "material": "grey"},
            {"shape": {"type": "disk", "radius": 0.5}, "material": "lamp",
             "transform": {"translate": [0, 1, 0], "rotate": {"axis": [1, 0, 0], "angle": 180}}}]
})";
constexpr double kDiskExpected = 0.5 * 2 * 0.25 / (1 + 0.25);  // rho L r^2 / (h^2 + r^2)

}  // namespace

TEST(GiLights, ConcentricDiskIsUniform) {
  SampleRng rng{3};
  double r2 = 0;
  int quadrant[4] = {0, 0, 0, 0};
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = sample_concentric_disk(rng.next(), rng.next());
    ASSERT_LE(p.x * p.x + p.y * p.y, 1.0f + 1e-6f);
    r2 += p.x * p.x + p.y * p.y;
    ++quadrant[(p.x > 0) + 2 * (p.y > 0)];
  }
  EXPECT_NEAR(r2 / n, 0.5, 0.005);                     // standard error 0.29 / sqrt(n) = 0.0006
  for (int q : quadrant) EXPECT_NEAR(q, n / 4, 1000);  // 4.5 sigma
}

TEST(GiLights, DiskIsHitExactly) {
  const scene::Scene s = parse_scene(kDiskOverPlane);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[1].analytic.kind, scene::AnalyticKind::Disk);
  EXPECT_EQ(s.meshes[1].triangle_count(), 64u);  // the fan the rasterizer draws
  parallel::Executor ex(1);
  auto ts = build_trace_scene(s, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  // Straight up from the plane's side: inside the radius the disk is hit at y = 1, outside the
  // fan's rim but inside the circle too (where a 64-segment fan would miss), beyond it not.
  // Halfway between two rim vertices the fan's chord is at 0.5 cos(pi / 64) = 0.49940.
  const float a = 3.14159265f / 64;
  for (Vec3 p : {Vec3{0, 0.5f, 0}, Vec3{0.3f, 0.5f, 0},
                 Vec3{0.4997f * std::cos(a), 0.5f, 0.4997f * std::sin(a)}}) {
    SceneHit hit;
    ASSERT_TRUE(intersect(*ts, Ray{p, {0, 1, 0}, kInfinity}, hit)) << p.x;
    EXPECT_NEAR(hit.t, 0.5f, 1e-6f);
  }
  SceneHit hit;
  EXPECT_FALSE(intersect(*ts, Ray{{0.5001f, 0.5f, 0}, {0, 1, 0}, kInfinity}, hit));
}

TEST(GiLights, DiskLightIrradianceMatchesTheClosedForm) {
  const scene::Scene s = parse_scene(kDiskOverPlane);
  GiSettings g;
  g.spp = 256;
  g.path.max_depth = 1;
  const GiMean path = render_mean(s, g, 4, 4);
  EXPECT_NEAR(path.value, kDiskExpected, 4 * path.stderr_ + 1e-5) << "stderr " << path.stderr_;
  std::printf("disk: expected %.5f, path %.5f +- %.5f\n", kDiskExpected, path.value, path.stderr_);
  EXPECT_LT(path.stderr_, 0.005 * kDiskExpected);  // the estimate is tight enough to mean something

  g.path.nee = false;  // BSDF sampling alone finds the disk too, with more noise
  g.spp = 1024;
  const GiMean bsdf = render_mean(s, g, 4, 4);
  EXPECT_NEAR(bsdf.value, kDiskExpected, 4 * bsdf.stderr_ + 1e-5) << "stderr " << bsdf.stderr_;
  std::printf("disk: bsdf only %.5f +- %.5f\n", bsdf.value, bsdf.stderr_);

  g.path.nee = true;
  g.method = GiMethod::Photon;
  g.spp = 64;
  g.photon.global_photons = 20000;
  g.photon.caustic_photons = 0;
  g.photon.gather_rays = 1;
  const GiMean photon = render_mean(s, g, 4, 4);
  EXPECT_NEAR(photon.value, kDiskExpected, 4 * photon.stderr_ + 1e-5)
      << "stderr " << photon.stderr_;
  std::printf("disk: photon (direct + gather) %.5f +- %.5f\n", photon.value, photon.stderr_);

  g.photon.gather_rays = 0;  // the global map alone: photons emitted from the disk
  g.photon.global_photons = 1000000;
  g.photon.k_nearest = 1000;
  g.spp = 1;
  const GiMean map = render_mean(s, g, 4, 4);
  EXPECT_NEAR(map.value, kDiskExpected, 0.1 * kDiskExpected);
  std::printf("disk: photon map alone %.5f\n", map.value);
}

TEST(GiLights, PhotonsFromADiskCarryItsPower) {
  const scene::Scene s = parse_scene(kDiskOverPlane);
  parallel::Executor ex(1);
  auto ts = build_trace_scene(s, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  const LightSet l = build_light_set(*ts);
  ASSERT_EQ(l.area.size(), 1u);
  EXPECT_TRUE(l.area[0].disk);
  EXPECT_NEAR(l.area[0].area, 3.14159265f * 0.25f, 1e-6f);  // the exact disk, not the fan
  SampleRng rng{5};
  for (int i = 0; i < 1000; ++i) {
    const EmittedPhoton e =
        emit_photon(l, rng.next(), rng.next(), rng.next(), rng.next(), rng.next());
    ASSERT_NEAR(e.power.x, 3.14159265f * l.area[0].area * 2, 1e-4f);
    ASSERT_NEAR(e.p.y, 1.0f, 1e-6f);
    ASSERT_LE(e.p.x * e.p.x + e.p.z * e.p.z, 0.25f + 1e-6f);
    ASSERT_LT(e.d.y, 0.0f);  // the front side faces down
  }
}

TEST(GiLights, PickProbabilityIsProportionalToPower) {
  const scene::Scene s = parse_scene(R"({
    "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 3},
               {"type": "spot", "position": [1, 2, 0], "direction": [0, -1, 0], "intensity": 5,
                "inner_angle": 20, "outer_angle": 30},
               {"type": "directional", "direction": [0, -1, 0], "intensity": 0.5}],
    "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"},
                  "bright": {"bsdf": "diffuse", "emissive": [40, 40, 40]},
                  "dim": {"bsdf": "diffuse", "emissive": [0.5, 0.5, 0.5], "two_sided": true}},
    "nodes": [{"shape": {"type": "plane", "size_x": 4, "size_z": 4}, "material": "grey"},
              {"shape": {"type": "disk", "radius": 0.1}, "material": "bright",
               "transform": {"translate": [-0.5, 1, 0], "rotate": {"axis": [1, 0, 0], "angle": 180}}},
              {"shape": {"type": "plane", "size_x": 1, "size_z": 0.5}, "material": "dim",
               "transform": {"translate": [0.5, 1, 0]}}]
  })");
  parallel::Executor ex(1);
  auto ts = build_trace_scene(s, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  const LightSet l = build_light_set(*ts);
  ASSERT_EQ(l.count(), 5u);
  const float pi = 3.14159265f, R = l.scene_radius;
  const float c_in = std::cos(20 * pi / 180), c_out = std::cos(30 * pi / 180);
  const float power[5] = {4 * pi * 3, 2 * pi * (1 - 0.5f * (c_in + c_out)) * 5, pi * R * R * 0.5f,
                          pi * (pi * 0.01f) * 40, pi * 0.5f * 0.5f * 2};
  float total = 0;
  for (float p : power) total += p;
  for (size_t k = 0; k < 5; ++k) EXPECT_NEAR(pick_probability(l, k), power[k] / total, 1e-5f) << k;
  const LightSet u = build_light_set(*ts, LightPick::Uniform);
  for (size_t k = 0; k < 5; ++k) EXPECT_FLOAT_EQ(pick_probability(u, k), 0.2f) << k;
}

TEST(GiLights, PowerAndUniformPickingRenderTheSameMean) {
  // A bright small disk and a dim large quad over a floor, seen from above.
  const scene::Scene s = parse_scene(R"({
    "camera": {"eye": [0, 3, 0.01], "target": [0, 0, 0], "fov_y": 60},
    "materials": {"grey": {"color": [0.5, 0.5, 0.5], "bsdf": "diffuse"},
                  "bright": {"color": [0, 0, 0], "bsdf": "diffuse", "emissive": [50, 50, 50]},
                  "dim": {"color": [0, 0, 0], "bsdf": "diffuse", "emissive": [0.2, 0.2, 0.2]}},
    "nodes": [{"shape": {"type": "plane", "size_x": 4, "size_z": 4}, "material": "grey"},
              {"shape": {"type": "disk", "radius": 0.1}, "material": "bright",
               "transform": {"translate": [-0.7, 1, 0], "rotate": {"axis": [1, 0, 0], "angle": 180}}},
              {"shape": {"type": "plane", "size_x": 1, "size_z": 1}, "material": "dim",
               "transform": {"translate": [0.7, 1, 0], "rotate": {"axis": [1, 0, 0], "angle": 180}}}]
  })");
  GiSettings g;
  g.spp = 64;
  g.path.max_depth = 3;
  const GiMean power = render_mean(s, g, 16, 16);
  g.light_pick = LightPick::Uniform;
  const GiMean uniform = render_mean(s, g, 16, 16);
  const double sigma = std::hypot(power.stderr_, uniform.stderr_);
  EXPECT_NEAR(power.value, uniform.value, 4 * sigma)
      << "power " << power.value << " uniform " << uniform.value;
  std::printf("picking: power %.5f +- %.5f, uniform %.5f +- %.5f\n", power.value, power.stderr_,
              uniform.value, uniform.stderr_);
  EXPECT_LT(power.stderr_, uniform.stderr_);  // the bright light dominates: picking it pays
}

TEST(GiLights, DiskAndQuadCornellBoxesAgree) {
  // examples/cornell_disk.json is cornell_diffuse.json with the quad light replaced by a disk of
  // the same area and radiance: the same power, so the image means agree within 4 standard
  // errors (the light's shape changes the picture only near the ceiling).
  auto quad = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  auto disk = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_disk.json");
  ASSERT_TRUE(quad.ok() && disk.ok());
  GiSettings g;
  g.spp = 64;
  const GiMean a = render_mean(*quad, g, 32, 32);
  const GiMean b = render_mean(*disk, g, 32, 32);
  std::printf("cornell: quad %.5f +- %.5f, disk %.5f +- %.5f\n", a.value, a.stderr_, b.value,
              b.stderr_);
  EXPECT_NEAR(a.value, b.value, 4 * std::hypot(a.stderr_, b.stderr_));
}
