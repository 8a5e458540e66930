// Ray-triangle watertightness and the analytic shapes. Closed tessellated meshes (sphere,
// torus, cube) must stop every ray from inside, including rays aimed exactly at shared vertices
// and edge midpoints, on every SIMD target; spheres are hit from outside and inside and by
// tangent rays; planes and boxes return the expected t.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "parallel/parallel_for.h"
#include "scene/shapes.h"
#include "simd/targets.h"
#include "trace/accel/intersect_shapes.h"
#include "trace/accel/intersect_triangle4.h"
#include "trace/accel/mesh_accel.h"

using namespace candela;
using namespace candela::trace;

bool load_obj_for_test(scene::Scene& sc, const std::string& path);  // test_util.cpp
Vec3 random_unit(std::mt19937& rng);                                // test_util.cpp

namespace {

// Both queries: the nearest-hit walk and the any-hit walk (8-wide nodes, four triangles a test).
bool hits(const MeshAccel& m, Vec3 o, Vec3 d) {
  MeshHit h;
  const MeshRay r = make_mesh_ray(o, d);
  const bool nearest = intersect_mesh(m, r, h);
  return nearest && occluded_mesh(m, r, kInfinity);
}

}  // namespace

TEST(Watertight, RaysAtSharedVerticesAndEdgesNeverEscape) {
  parallel::Executor ex(1);
  for (const simd::Target& isa : simd::available_targets())
    for (const scene::Mesh& mesh : {scene::make_uv_sphere(1, 24, 12),
                                    scene::make_torus(1, 0.4f, 24, 12), scene::make_cube(2)}) {
      simd::ScopedTarget force(isa);
      const MeshAccel m = build_mesh_accel(mesh, AccelKind::Bvh, ex);
      // From a point inside toward every vertex and every edge midpoint, exactly.
      const Vec3 inside = mesh.name == "torus" ? Vec3{1, 0, 0} : Vec3{0, 0, 0};
      size_t tested = 0;
      for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
          const Vec3 a = mesh.positions[mesh.indices[3 * t + k]];
          const Vec3 b = mesh.positions[mesh.indices[3 * t + (k + 1) % 3]];
          for (const Vec3 target : {a, (a + b) * 0.5f}) {
            const Vec3 d = target - inside;
            if (mesh.name == "torus" && std::fabs(target.z) > 0.3f) continue;  // other tube side
            ASSERT_TRUE(hits(m, inside, d))
                << isa.name << " " << mesh.name << " triangle " << t << " corner " << k
                << " target " << target.x << "," << target.y << "," << target.z;
            ++tested;
          }
        }
      }
      EXPECT_GE(tested, 72u);  // the cube: 12 triangles, 3 corners and 3 midpoints each
    }
}

// The four-lane triangle test and its scalar twin agree lane by lane on every target: on random
// rays and on rays aimed exactly at the shared vertices and edge midpoints of a cube (the double
// fallback).
TEST(Triangle4, LanesMatchTheScalarTestOnEveryTarget) {
  for (const simd::Target& target : simd::available_targets()) {
    simd::ScopedTarget force(target);
    const AccelKernels& kernels = accel_kernels();
    const scene::Mesh cube = scene::make_cube(2);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    size_t hit_lanes = 0, rays = 0;
    for (size_t first = 0; first + 4 <= cube.triangle_count(); first += 4) {
      Triangle4 q;
      for (int lane = 0; lane < 4; ++lane)
        for (int v = 0; v < 3; ++v)
          for (int a = 0; a < 3; ++a)
            q.p[v][a][lane] = cube.positions[cube.indices[3 * (first + lane) + v]][a];
      const auto check = [&](Vec3 o, Vec3 d, float t_max) {
        const TriangleRay r = make_triangle_ray(o, d);
        const unsigned mask = kernels.triangle4_any(r, q, t_max);
        ASSERT_EQ(mask, triangle4_any_scalar(r, q, t_max)) << target.name;
        hit_lanes += std::popcount(mask);
        ++rays;
      };
      for (int i = 0; i < 2000; ++i)
        check({u(rng), u(rng), u(rng)}, random_unit(rng), i % 2 ? 1.5f : kInfinity);
      for (int lane = 0; lane < 4; ++lane)
        for (int v = 0; v < 3; ++v) {
          const Vec3 a{q.p[v][0][lane], q.p[v][1][lane], q.p[v][2][lane]};
          const Vec3 b{q.p[(v + 1) % 3][0][lane], q.p[(v + 1) % 3][1][lane],
                       q.p[(v + 1) % 3][2][lane]};
          for (const Vec3 target : {a, (a + b) * 0.5f})
            check({0.1f, 0.2f, 0.3f}, target - Vec3{0.1f, 0.2f, 0.3f}, kInfinity);
        }
    }
    EXPECT_GT(hit_lanes, rays / 4);
  }
}

// 200,000 seeded random rays (the "millions", scaled to run in well under a second;
// the release build takes about 0.1 s) from random points inside a closed sphere all hit it.
TEST(Watertight, RandomRaysFromInsideAClosedSphereAllHit) {
  parallel::Executor ex(1);
  for (const simd::Target& target : simd::available_targets()) {
    simd::ScopedTarget force(target);
    const MeshAccel m = build_mesh_accel(scene::make_uv_sphere(1, 64, 32), AccelKind::Bvh, ex);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    size_t escaped = 0;
    for (int i = 0; i < 200000; ++i) {
      const Vec3 o{u(rng), u(rng), u(rng)};
      escaped += !hits(m, o, random_unit(rng));
    }
    EXPECT_EQ(escaped, 0u) << target.name;
  }
}

TEST(Watertight, RandomRaysFromInsideTheBunnyAllHitWhereItIsClosed) {
  // The scanned bunny has holes in its base; rays go upward from a point inside its body, where
  // the surface is closed.
  scene::Scene sc;
  sc.materials.push_back({});
  const std::string path = std::string(CANDELA_SHARED_DATA) + "/meshes/stanford-bunny.obj";
  if (!load_obj_for_test(sc, path)) GTEST_SKIP() << path << " not present";
  parallel::Executor ex(2);
  for (const simd::Target& target : simd::available_targets()) {
    simd::ScopedTarget force(target);
    const MeshAccel m = build_mesh_accel(sc.meshes[0], AccelKind::Bvh, ex);
    const Vec3 inside{-0.02f, 0.11f, 0.0f};
    std::mt19937 rng(11);
    size_t escaped = 0, tested = 0;
    for (int i = 0; i < 50000; ++i) {
      Vec3 d = random_unit(rng);
      if (d.y < 0.3f) continue;
      ++tested;
      escaped += !hits(m, inside, d);
    }
    EXPECT_GT(tested, 10000u);
    EXPECT_EQ(escaped, 0u) << target.name;
  }
}

TEST(Sphere, OutsideInsideAndTangent) {
  EXPECT_FLOAT_EQ(*intersect_sphere({0, 0, 5}, {0, 0, -1}, 1, kInfinity), 4.0f);
  EXPECT_FLOAT_EQ(*intersect_sphere({0, 0, 0}, {0, 0, -1}, 1, kInfinity), 1.0f);  // from inside
  EXPECT_FLOAT_EQ(*intersect_sphere({0, 0, 0}, {0, 0, -2}, 1, kInfinity), 0.5f);  // unnormalised d
  const auto tangent = intersect_sphere({1, 0, 5}, {0, 0, -1}, 1, kInfinity);
  ASSERT_TRUE(tangent.has_value());
  EXPECT_NEAR(*tangent, 5.0f, 1e-3f);
  EXPECT_FALSE(intersect_sphere({1.0001f, 0, 5}, {0, 0, -1}, 1, kInfinity));
  EXPECT_FALSE(intersect_sphere({0, 0, 5}, {0, 0, 1}, 1, kInfinity));  // pointing away
  EXPECT_FALSE(intersect_sphere({0, 0, 5}, {0, 0, -1}, 1, 3.5f));      // beyond t_max
  // A large, distant sphere keeps its accuracy (the stable quadratic).
  const auto far = intersect_sphere({0, 0, 1e6f}, {0, 0, -1}, 10, kInfinity);
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(*far, 1e6f - 10, 0.5f);
}

TEST(Sphere, SurfacePointIsOnTheSphereWithAnErrorBound) {
  scene::AnalyticShape s{scene::AnalyticKind::Sphere, {2, 2, 2}};
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 o = random_unit(rng) * 10, d = normalize(random_unit(rng) * 0.5f - o);
    const auto t = intersect_shape(s, o, d, kInfinity);
    if (!t) continue;
    const ShapeSurface ss = shape_surface(s, o, d, *t);
    EXPECT_NEAR(length(ss.p), 2.0f, 4e-6f);
    EXPECT_NEAR(length(ss.n), 1.0f, 1e-5f);
    EXPECT_GT(ss.p_error.x + ss.p_error.y + ss.p_error.z, 0.0f);
  }
}

TEST(PlaneAndBox, HitsAndMisses) {
  EXPECT_FLOAT_EQ(*intersect_plane({0, 2, 0}, {0, -1, 0}, 1, 1, kInfinity), 2.0f);
  EXPECT_FALSE(
      intersect_plane({0.6f, 2, 0}, {0, -1, 0}, 1, 1, kInfinity));       // outside the rectangle
  EXPECT_FALSE(intersect_plane({0, 2, 0}, {1, 0, 0}, 1, 1, kInfinity));  // parallel
  EXPECT_FALSE(intersect_plane({0, 2, 0}, {0, 1, 0}, 1, 1, kInfinity));  // away
  EXPECT_FLOAT_EQ(*intersect_box({0, 0, 5}, {0, 0, -1}, {1, 1, 1}, kInfinity), 4.0f);
  EXPECT_FLOAT_EQ(*intersect_box({0, 0, 0}, {0, 0, -1}, {1, 1, 1}, kInfinity), 1.0f);  // inside
  EXPECT_FALSE(intersect_box({2, 0, 5}, {0, 0, -1}, {1, 1, 1}, kInfinity));
  scene::AnalyticShape box{scene::AnalyticKind::Box, {2, 2, 2}};
  const ShapeSurface ss = shape_surface(box, {0.3f, 0.2f, 5}, {0, 0, -1}, 4.0f);
  EXPECT_EQ(ss.p.z, 1.0f);
  EXPECT_EQ(ss.n.z, 1.0f);
}

TEST(Triangle, BarycentricsAndBothFaces) {
  const TriangleRay r = make_triangle_ray({0.25f, 0.25f, 1}, {0, 0, -1});
  TriangleHit h;
  ASSERT_TRUE(intersect_triangle(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, kInfinity, h));
  EXPECT_FLOAT_EQ(h.t, 1);
  EXPECT_NEAR(h.b0, 0.5f, 1e-6f);
  EXPECT_NEAR(h.b1, 0.25f, 1e-6f);
  EXPECT_NEAR(h.b2, 0.25f, 1e-6f);
  ASSERT_TRUE(intersect_triangle(r, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, kInfinity, h));   // back face
  EXPECT_FALSE(intersect_triangle(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.5f, h));       // t_max
  EXPECT_FALSE(intersect_triangle(r, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}, kInfinity, h));  // behind
}

// The hit loops' inline nextafter agrees with std::nextafter, signed zeros, denormals and
// infinities included.
TEST(Ray, NextFloatMatchesNextafter) {
  std::mt19937 rng(9);
  std::vector<float> xs = {0.0f,
                           -0.0f,
                           1.0f,
                           -1.0f,
                           kInfinity,
                           -kInfinity,
                           std::numeric_limits<float>::denorm_min(),
                           -std::numeric_limits<float>::denorm_min(),
                           std::numeric_limits<float>::max(),
                           -std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::min()};
  for (int i = 0; i < 10000; ++i) xs.push_back(std::bit_cast<float>(static_cast<uint32_t>(rng())));
  for (float x : xs) {
    if (std::isnan(x)) continue;
    ASSERT_EQ(std::bit_cast<uint32_t>(next_float_up(x)),
              std::bit_cast<uint32_t>(std::nextafter(x, kInfinity)))
        << x;
    ASSERT_EQ(std::bit_cast<uint32_t>(next_float_down(x)),
              std::bit_cast<uint32_t>(std::nextafter(x, -kInfinity)))
        << x;
  }
}
