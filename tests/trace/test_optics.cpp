// Refraction and the Fresnel equations against closed forms: a glass slab (an analytic box)
// shifts a ray sideways by h sin(ti - tt) / cos(tt) and leaves it parallel to itself; total
// internal reflection starts exactly at the critical angle asin(n_t / n_i); R + T = 1. Also the
// ray-origin offset rule, pixel sampling and the sample RNG.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "parallel/parallel_for.h"
#include "trace/optics.h"
#include "trace/pixel_samples.h"
#include "trace/ray_offset.h"
#include "trace/trace_scene.h"

using namespace candela;
using namespace candela::trace;

TEST(Fresnel, ReflectancePlusTransmittanceIsOne) {
  for (float n : {1.33f, 1.5f, 2.4f}) {
    for (int i = 0; i <= 90; ++i) {
      const float cos_i = std::cos(radians(static_cast<float>(i)));
      for (auto [ni, nt] : {std::pair{1.0f, n}, std::pair{n, 1.0f}}) {
        const Fresnel f = fresnel_dielectric(cos_i, ni, nt);
        EXPECT_NEAR(f.reflectance + f.transmittance, 1.0f, 2e-5f) << n << " " << i;
        EXPECT_GE(f.reflectance, 0.0f);
      }
    }
  }
  // Normal incidence: ((n - 1) / (n + 1))^2 = 0.04 for glass.
  EXPECT_NEAR(fresnel_dielectric(1, 1, 1.5f).reflectance, 0.04f, 1e-6f);
}

TEST(Refraction, TotalInternalReflectionExactlyPastTheCriticalAngle) {
  const float n = 1.5f;
  const double critical = std::asin(1.0 / n);
  // A ray inside glass going up through the surface y = 0 toward air: normal on its side is -y.
  const auto up = [](double angle) {
    return Vec3{static_cast<float>(std::sin(angle)), static_cast<float>(std::cos(angle)), 0};
  };
  const Vec3 n_inside{0, -1, 0};
  EXPECT_TRUE(refract(up(critical - 1e-4), n_inside, n).has_value());
  EXPECT_FALSE(refract(up(critical + 1e-4), n_inside, n).has_value());
  EXPECT_LT(fresnel_dielectric(static_cast<float>(std::cos(critical - 1e-4)), n, 1).reflectance,
            1.0f);
  EXPECT_EQ(fresnel_dielectric(static_cast<float>(std::cos(critical + 1e-4)), n, 1).reflectance,
            1.0f);
  // Just below the critical angle the refracted ray grazes the surface.
  const Vec3 t = *refract(up(critical - 1e-4), n_inside, n);
  EXPECT_GT(t.x, 0.99f);
  // Snell: n1 sin t1 = n2 sin t2.
  const Vec3 into = *refract(normalize(Vec3{0.5f, -1, 0}), {0, 1, 0}, 1 / n);
  EXPECT_NEAR(std::sqrt(1 - 1 / 1.25f), n * std::fabs(into.x), 1e-5f);
}

TEST(Refraction, GlassSlabShiftsTheRayAndKeepsItsDirection) {
  scene::Scene sc;
  sc.materials.push_back({});
  scene::Mesh slab;
  slab.analytic = {scene::AnalyticKind::Box, {100, 0.5f, 100}};  // thickness h = 0.5 in y
  sc.meshes.push_back(slab);
  scene::Node node;
  node.mesh = 0;
  node.local = translate({0, 0.25f, 0});  // faces at y = 0 and y = 0.5
  sc.nodes.push_back(node);
  sc.roots.push_back(0);
  parallel::Executor ex(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  const float ior = 1.5f, h = 0.5f;
  for (float deg : {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 80.0f}) {
    const float ti = radians(deg);
    const Vec3 d0{std::sin(ti), -std::cos(ti), 0};
    Ray r{Vec3{0, 2, 0} - d0 * 1.0f, d0, kInfinity};
    SceneHit hit;
    ASSERT_TRUE(intersect(*ts, r, hit));
    SurfacePoint a = surface_point(*ts, r, hit);
    const Vec3 d1 = *refract(d0, a.ng, 1 / ior);
    Ray inside{offset_ray_origin(a.p, a.p_error, a.ng, d1), d1, kInfinity};
    ASSERT_TRUE(intersect(*ts, inside, hit));
    SurfacePoint b = surface_point(*ts, inside, hit);
    EXPECT_NEAR(b.p.y, 0.0f, 1e-6f);
    const Vec3 n_in = -b.ng;  // the exit face's outward normal is -y; the ray comes from above
    const Vec3 d2 = *refract(d1, n_in, ior);
    EXPECT_NEAR(d2.x, d0.x, 2e-6f) << deg;
    EXPECT_NEAR(d2.y, d0.y, 2e-6f) << deg;
    // Lateral offset: distance between the exit line and the unrefracted line.
    const float tt = std::asin(std::sin(ti) / ior);
    const float expected = h * std::sin(ti - tt) / std::cos(tt);
    const Vec3 straight = a.p + d0 * (h / std::cos(ti));  // where the unbent ray would exit
    const Vec3 gap = b.p - straight;
    const float offset = length(gap - d0 * dot(gap, d0));
    EXPECT_NEAR(offset, expected, 2e-6f) << deg;
  }
}

TEST(RayOffset, OriginLeavesTheErrorBoxOnTheSideOfTheNewDirection) {
  const Vec3 p{1, 2, 3}, err{1e-6f, 1e-6f, 1e-6f}, n{0, 0, 1};
  const Vec3 up = offset_ray_origin(p, err, n, {0, 0.3f, 1});
  const Vec3 down = offset_ray_origin(p, err, n, {0, 0.3f, -1});
  EXPECT_GT(up.z, 3 + 1e-6f);
  EXPECT_LT(down.z, 3 - 1e-6f);
  EXPECT_EQ(up.x, 1.0f);
  // A point with a zero bound still moves, by the floor relative to its largest coordinate
  // (before the floor it stayed put, and a ray from a surface in a coordinate plane could hit
  // that surface again), and by no more than the floor plus rounding.
  const float lifted = offset_ray_origin(p, {}, n, {0, 0, 1}).z;
  EXPECT_GT(lifted, 3 + 3 * kOffsetFloor * 0.99f);
  EXPECT_LT(lifted, 3 + 3 * kOffsetFloor * 1.5f);
}

TEST(RayOffset, NeverZeroOnCoordinatePlanesNorAtTheOrigin) {
  // The floor of y = 0 and the wall of x = 0, exact bounds of 0 on their axes.
  const Vec3 on_floor = offset_ray_origin({0.3f, 0, 0.2f}, {1e-8f, 0, 1e-8f}, {0, 1, 0}, {0, 1, 0});
  EXPECT_GT(on_floor.y, 0.3f * kOffsetFloor * 0.99f);
  EXPECT_EQ(on_floor.x, 0.3f);
  const Vec3 off_wall = offset_ray_origin({0, 0.5f, 0.5f}, {}, {1, 0, 0}, {-0.1f, 1, 0});
  EXPECT_LT(off_wall.x, 0.0f);  // to the side the direction leaves through
  EXPECT_GT(offset_ray_origin({}, {}, {0, 0, 1}, {0, 0, 1}).z, 0.0f);
  EXPECT_LT(offset_ray_origin({}, {}, {0, 0, 1}, {0, 0, -1}).z, 0.0f);
  EXPECT_GT(offset_distance({}, {}, {0, 0, 1}), 0.0f);
  // The larger of the bound and the floor.
  EXPECT_EQ(offset_distance({1, 2, 3}, {0, 0, 1e-3f}, {0, 0, 1}), 1e-3f);
  EXPECT_EQ(offset_distance({1, 2, 3}, {}, {0, 0, 1}), 3 * kOffsetFloor);
}

TEST(RayOffset, RayBetweenTwoPointsStartsAndEndsOffTheirSurfaces) {
  // From the floor y = 0 to a point on a light in y = 1 facing down.
  const Ray r = ray_between({0.25f, 0, 0.5f}, {}, {0, 1, 0}, {0.25f, 1, 0.5f}, {0, -1, 0});
  EXPECT_GT(r.o.y, 0.0f);
  const Vec3 end = r.o + r.d * r.t_max;
  EXPECT_LT(end.y, 1.0f);
  EXPECT_GT(end.y, 0.999f);
  EXPECT_LT(r.t_max, 1.0f);
  EXPECT_EQ(r.t_max, 1 - kSegmentMargin);
}

TEST(Sampling, OneSampleIsThePixelCentreAndStrataAreCovered) {
  EXPECT_EQ(pixel_sample_offset(5, 7, 0, 1, 0, PixelFilter::Box), (Vec2{0, 0}));
  bool cell[4][4] = {};
  for (uint32_t i = 0; i < 16; ++i) {
    const Vec2 o = pixel_sample_offset(5, 7, i, 16, 42, PixelFilter::Box);
    ASSERT_GE(o.x, -0.5f);
    ASSERT_LT(o.x, 0.5f);
    cell[static_cast<int>((o.x + 0.5f) * 4)][static_cast<int>((o.y + 0.5f) * 4)] = true;
  }
  for (auto& row : cell)
    for (bool c : row) EXPECT_TRUE(c);
  EXPECT_EQ(pixel_sample_offset(5, 7, 3, 16, 42, PixelFilter::Box).x,
            pixel_sample_offset(5, 7, 3, 16, 42, PixelFilter::Box).x);
  EXPECT_NE(pixel_sample_offset(5, 7, 3, 16, 42, PixelFilter::Box).x,
            pixel_sample_offset(5, 7, 3, 16, 43, PixelFilter::Box).x);
  EXPECT_FLOAT_EQ(sample_tent(0.5f), 0.0f);
  EXPECT_FLOAT_EQ(sample_tent(0.0f), -1.0f);
  EXPECT_NEAR(sample_tent(0.125f), -0.5f, 1e-6f);  // CDF (1 + x)^2 / 2 at x = -1/2
}

TEST(Sampling, RngIsInTheUnitInterval) {
  SampleRng r = SampleRng::make(1, 2, 3, 4);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const float u = r.next();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}
