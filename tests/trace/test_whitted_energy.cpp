// The Whitted integrator's energy split and its shadow rays (trace/whitted.h, trace/shadow.h).
// Furnace: under a white background (radiance 1 from every direction), no lights and no ambient,
// a surface with ka = kd = ks = 0 returns the sum of its secondary rays' weights. Over a grid of
// reflectivity, transparency, index of refraction and angle, on both sides of a surface (the back
// side: leaving the medium, total internal reflection past the critical angle), one bounce
// returns exactly kr + kt (1 - kr) (never above 1; before, kr + kt: 1.1 for kr = 0.1, kt = 1 at
// total internal reflection), and up to 10 bounces inside and around a sphere stay <= 1.
// Filtered shadows: a light behind a slab of transparency kt, reflectivity kr, absorption sigma
// and thickness d arrives times (kt (1 - kr))^2 exp(-sigma d) (two faces crossed, Beer-Lambert
// over d), for a directional and a point light, and a lit floor point's radiance scales by it;
// opaque shadows (the default) still block.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mat4.h"
#include "scene/shapes.h"
#include "trace/shadow.h"
#include "trace/whitted.h"

using namespace candela;
using namespace candela::trace;

namespace {

scene::Material phong_material(float kd, float kr, float kt, float ior, Color absorption = {}) {
  scene::PhongModel p;
  p.ka = 0, p.kd = kd, p.ks = 0;
  p.reflectivity = kr, p.transparency = kt, p.ior = ior, p.absorption = absorption;
  scene::Material m;
  m.color = {1, 1, 1};
  m.model = p;
  return m;
}

void add(scene::Scene& sc, scene::Mesh mesh, scene::Material m, const Mat4& world_from_object) {
  sc.meshes.push_back(std::move(mesh));
  sc.materials.push_back(std::move(m));
  sc.nodes.push_back({"n",
                      world_from_object,
                      static_cast<scene::MeshId>(sc.meshes.size() - 1),
                      static_cast<scene::MaterialId>(sc.materials.size() - 1),
                      {}});
  sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
}

// The square [-h, h]^2 in z = 0 facing +z.
scene::Mesh quad(float h) {
  scene::Mesh q;
  q.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  q.normals.assign(4, {0, 0, 1});
  q.indices = {0, 1, 2, 0, 2, 3};
  return q;
}

scene::Mesh analytic(scene::Mesh m, scene::AnalyticKind kind, Vec3 size) {
  m.analytic = {kind, size};
  return m;
}

// A scene lit by the background alone.
scene::Scene furnace_scene() {
  scene::Scene sc;
  sc.image.background = {1, 1, 1};
  sc.ambient_light = {0, 0, 0};
  sc.materials.push_back({});
  return sc;
}

// The prepared scene points into `sc`, which must outlive it (a temporary would not).
TraceScene prepare(const scene::Scene&&) = delete;
TraceScene prepare(const scene::Scene& sc) {
  parallel::Executor executor(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, executor);
  EXPECT_TRUE(ts.ok()) << (ts.ok() ? "" : ts.error().to_string());
  return std::move(ts).value();
}

Color radiance(const TraceScene& ts, const WhittedSettings& ws, Vec3 o, Vec3 d) {
  Ray r;
  r.o = o, r.d = normalize(d);
  RayCounts counts;
  WhittedScratch scratch;
  return whitted_radiance(ts, ws, r, {}, 0, 1, counts, scratch);
}

constexpr float kGrid[] = {0, 0.1f, 0.25f, 0.5f, 0.75f, 0.9f, 1};
constexpr float kIors[] = {1, 1.1f, 1.33f, 1.5f, 2, 2.42f};

}  // namespace

TEST(WhittedEnergy, OneBounceReturnsReflectivityPlusTheTransparentRest) {
  int tir = 0;
  for (const float kr : kGrid)
    for (const float kt : kGrid)
      for (const float ior : kIors) {
        scene::Scene sc = furnace_scene();
        add(sc, quad(100), phong_material(0, kr, kt, ior), Mat4::identity());
        const TraceScene ts = prepare(sc);
        WhittedSettings ws;
        ws.max_depth = 1, ws.min_weight = 0;
        const float expected = kr + kt * (1 - kr);
        for (int degrees = 0; degrees < 90; degrees += 7)
          for (const float side : {1.0f, -1.0f}) {  // -1: from below, leaving the medium
            const float a = float(degrees) * 3.14159265f / 180;
            const Vec3 d{std::sin(a), 0, -side * std::cos(a)};
            const Color c = radiance(ts, ws, -d * 2, d);
            tir += side < 0 && ior * std::sin(a) > 1 && kt > 0;
            SCOPED_TRACE(testing::Message() << "kr " << kr << " kt " << kt << " ior " << ior
                                            << " angle " << degrees << " side " << side);
            EXPECT_NEAR(c.x, expected, 2e-6f);
            EXPECT_LE(c.x, 1 + 1e-6f);
            EXPECT_EQ(c.x, c.y);
            EXPECT_EQ(c.x, c.z);
          }
      }
  EXPECT_GT(tir, 100);  // the grid crosses total internal reflection
}

TEST(WhittedEnergy, ManyBouncesInAndAroundASphereNeverExceedOne) {
  for (const float kr : kGrid)
    for (const float kt : kGrid)
      for (const float ior : kIors) {
        scene::Scene sc = furnace_scene();
        add(sc, analytic(scene::make_uv_sphere(1), scene::AnalyticKind::Sphere, {1, 1, 1}),
            phong_material(0, kr, kt, ior), Mat4::identity());
        const TraceScene ts = prepare(sc);
        WhittedSettings ws;
        ws.max_depth = 10, ws.min_weight = 1.0f / 1024;  // pruned branches only lose light
        float most = 0;
        for (int i = 0; i <= 10; ++i) {
          const float b = 0.099f * float(i);  // impact parameter: head-on to grazing
          most = std::fmax(most, radiance(ts, ws, {b, 0, 5}, {0, 0, -1}).x);
          most = std::fmax(most, radiance(ts, ws, {0, 0, b * 0.9f}, {1, 0.3f, 0}).x);  // inside
        }
        EXPECT_LE(most, 1 + 1e-5f) << "kr " << kr << " kt " << kt << " ior " << ior;
      }
}

namespace {

constexpr float kKt = 0.8f, kKr = 0.25f, kThickness = 0.3f;
const Color kSigma{0.5f, 1, 2};

// A floor (kd 1) in z = 0 and a glass slab 0.3 thick centred at z = 1 above it.
scene::Scene slab_scene(bool with_slab) {
  scene::Scene sc;
  sc.ambient_light = {0, 0, 0};
  sc.materials.push_back({});
  add(sc, quad(10), phong_material(1, 0, 0, 1.5f), Mat4::identity());
  if (with_slab)
    add(sc, analytic(scene::make_cube(1), scene::AnalyticKind::Box, {4, 4, kThickness}),
        phong_material(0, kKr, kKt, 1.5f, kSigma), translate({0, 0, 1}));
  return sc;
}

Color expected_through() {
  const float faces = kKt * (1 - kKr) * kKt * (1 - kKr);
  return {faces * std::exp(-kSigma.x * kThickness), faces * std::exp(-kSigma.y * kThickness),
          faces * std::exp(-kSigma.z * kThickness)};
}

void expect_near(Color a, Color b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(WhittedShadows, FilteredThroughASlabIsTransmissionTimesBeerLambert) {
  const scene::Scene sc = slab_scene(true);
  const TraceScene ts = prepare(sc);
  Ray to_sun;  // directional: unit d, unbounded
  to_sun.o = {0.3f, -0.2f, 1e-4f}, to_sun.d = {0, 0, 1}, to_sun.t_max = kInfinity;
  Ray to_point;  // point light at z = 3: d unnormalised, t_max 1
  to_point.o = to_sun.o, to_point.d = Vec3{0.3f, -0.2f, 3} - to_point.o, to_point.t_max = 1;
  for (const Ray& r : {to_sun, to_point}) {
    expect_near(shadow_transmittance(ts, r, ShadowMode::Filtered), expected_through(), 1e-5f);
    EXPECT_EQ(shadow_transmittance(ts, r, ShadowMode::Opaque), Color{});
  }
  Ray beside = to_sun;  // past the slab's edge: nothing in the way
  beside.o.x = 3;
  EXPECT_EQ(shadow_transmittance(ts, beside, ShadowMode::Filtered), (Color{1, 1, 1}));
  Ray point_below = to_point;  // a point light between floor and slab: the slab is behind it
  point_below.d = Vec3{0.3f, -0.2f, 0.5f} - point_below.o;
  EXPECT_EQ(shadow_transmittance(ts, point_below, ShadowMode::Filtered), (Color{1, 1, 1}));
}

TEST(WhittedShadows, FilteredShadowScalesTheLitFloorAndOpaqueStillBlocks) {
  const auto floor_radiance = [](bool slab, ShadowMode mode) {
    scene::Scene sc = slab_scene(slab);
    sc.lights.push_back(scene::DirectionalLight{{0, 0, -1}, {1, 1, 1}, 1});
    const TraceScene ts = prepare(sc);
    WhittedSettings ws;
    ws.shadows = mode;
    return radiance(ts, ws, {0.2f, 0.1f, 0.5f}, {0, 0, -1});  // between floor and slab
  };
  const Color lit = floor_radiance(false, ShadowMode::Opaque);
  ASSERT_GT(lit.x, 0.5f);
  expect_near(floor_radiance(true, ShadowMode::Filtered), lit * expected_through(), 1e-5f);
  EXPECT_EQ(floor_radiance(true, ShadowMode::Opaque), Color{});
  EXPECT_EQ(floor_radiance(false, ShadowMode::Filtered), lit);
}

TEST(WhittedShadows, AnOpaqueSurfaceBehindGlassStillBlocks) {
  scene::Scene sc = slab_scene(true);
  add(sc, analytic(scene::make_cube(1), scene::AnalyticKind::Box, {4, 4, 0.1f}),
      phong_material(1, 0, 0, 1.5f), translate({0, 0, 2}));
  const TraceScene ts = prepare(sc);
  Ray r;
  r.o = {0, 0, 1e-4f}, r.d = {0, 0, 1}, r.t_max = kInfinity;
  EXPECT_EQ(shadow_transmittance(ts, r, ShadowMode::Filtered), Color{});
}
