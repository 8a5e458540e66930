// Tests of core/mat4.h: inverse (well-conditioned random matrices and singular ones), the
// rotation conventions (right-handed axis-angle, Euler order Rz * Ry * Rx), normals under
// non-uniform scale and the stretch bound max_scale.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/mat4.h"

namespace candela {
namespace {

void expect_mat_near(const Mat4& a, const Mat4& b, float tol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << "entry " << i << j;
}

void expect_vec_near(Vec3 a, Vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  for (;;) {
    const Vec3 v{n(rng), n(rng), n(rng)};
    if (length(v) > 1e-3f) return normalize(v);
  }
}

TEST(Mat4, ProductAndIdentity) {
  const Mat4 t = translate({1, 2, 3}), s = scale({2, 3, 4});
  EXPECT_EQ(t * Mat4::identity(), t);
  EXPECT_EQ(Mat4::identity() * s, s);
  // Right to left: scale first, then translate.
  EXPECT_EQ(transform_point(t * s, {1, 1, 1}), (Vec3{3, 5, 7}));
  EXPECT_EQ(transform_vector(t * s, {1, 1, 1}), (Vec3{2, 3, 4}));
  EXPECT_EQ(transpose(transpose(t)), t);
}

TEST(Mat4, InverseOfRandomWellConditionedMatrices) {
  // Two families with condition numbers below ~100: rigid-times-scale transforms, and
  // diagonally dominant dense matrices. float round-off then stays near 1e-6.
  constexpr float kTol = 1e-5f;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1), us(0.3f, 3), ua(-180, 180), ut(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat4 a = translate({ut(rng), ut(rng), ut(rng)}) *
                   rotate_axis_angle(random_unit(rng), ua(rng)) *
                   scale({us(rng), us(rng), us(rng)});
    Mat4 b;
    for (auto& row : b.m)
      for (float& x : row) x = u(rng);
    for (int i = 0; i < 4; ++i) b.m[i][i] += (u(rng) < 0 ? -5.0f : 5.0f);
    for (const Mat4& m : {a, b}) {
      const auto inv = inverse(m);
      ASSERT_TRUE(inv.has_value()) << "trial " << trial;
      expect_mat_near(m * *inv, Mat4::identity(), kTol);
      expect_mat_near(*inv * m, Mat4::identity(), kTol);
    }
  }
  // Exact for a scale and a translation by powers of two.
  EXPECT_EQ(*inverse(scale({2, 4, 0.5f})), scale({0.5f, 0.25f, 2}));
  EXPECT_EQ(*inverse(translate({1, -2, 8})), translate({-1, 2, -8}));
  // Tiny but regular: singularity is judged relative to the size of the rows.
  EXPECT_EQ(*inverse(scale({1e-10f, 1, 0.5f})), scale({1 / 1e-10f, 1, 2}));
}

TEST(Mat4, SingularHasNoInverse) {
  EXPECT_FALSE(inverse(scale({1, 0, 1})).has_value());
  Mat4 zero;
  for (auto& row : zero.m)
    for (float& x : row) x = 0;
  EXPECT_FALSE(inverse(zero).has_value());
  // Two equal rows, with values that are not exactly representable sums.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Mat4 m;
    for (auto& row : m.m)
      for (float& x : row) x = u(rng);
    for (int j = 0; j < 4; ++j) m.m[2][j] = m.m[0][j];
    EXPECT_FALSE(inverse(m).has_value()) << "trial " << trial;
    // Rank 3 by a linear dependence of the columns: column 3 = column 0 + column 1.
    for (auto& row : m.m)
      for (float& x : row) x = static_cast<float>(static_cast<int>(u(rng) * 8));
    for (int i = 0; i < 4; ++i) m.m[i][3] = m.m[i][0] + m.m[i][1];
    EXPECT_FALSE(inverse(m).has_value()) << "trial " << trial;
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(inverse(translate({nan, 0, 0})).has_value());
}

TEST(Mat4, RotateAxisAngleIsRightHanded) {
  constexpr float kTol = 1e-6f;  // cos(90 deg) in float is about -4e-8
  expect_vec_near(transform_vector(rotate_axis_angle({0, 0, 1}, 90), {1, 0, 0}), {0, 1, 0}, kTol);
  expect_vec_near(transform_vector(rotate_axis_angle({0, 0, 1}, 90), {0, 1, 0}), {-1, 0, 0}, kTol);
  expect_vec_near(transform_vector(rotate_axis_angle({1, 0, 0}, 90), {0, 1, 0}), {0, 0, 1}, kTol);
  expect_vec_near(transform_vector(rotate_axis_angle({0, 1, 0}, 90), {0, 0, 1}), {1, 0, 0}, kTol);
  // The axis is normalised here; the axis itself is fixed.
  expect_vec_near(transform_vector(rotate_axis_angle({0, 0, 7}, 90), {1, 0, 0}), {0, 1, 0}, kTol);
  expect_vec_near(transform_vector(rotate_axis_angle({1, 1, 1}, 37), {2, 2, 2}), {2, 2, 2},
                  kTol * 4);
  // 120 degrees about (1,1,1) cycles the axes.
  expect_vec_near(transform_vector(rotate_axis_angle({1, 1, 1}, 120), {1, 0, 0}), {0, 1, 0}, kTol);
}

TEST(Mat4, EulerOrderIsZTimesYTimesX) {
  const Vec3 angles{30, -50, 70};
  EXPECT_EQ(rotate_euler_xyz(angles), rotate_axis_angle({0, 0, 1}, 70) *
                                          rotate_axis_angle({0, 1, 0}, -50) *
                                          rotate_axis_angle({1, 0, 0}, 30));
  // x first, then y: with (90, 90, 0), y goes to z (about x) and then z to x (about y).
  // The other order (Rx * Ry) would send y to y and x to (0, 0, -1) -> (0, 1, 0).
  constexpr float kTol = 1e-6f;
  const Mat4 r = rotate_euler_xyz({90, 90, 0});
  expect_vec_near(transform_vector(r, {0, 1, 0}), {1, 0, 0}, kTol);
  expect_vec_near(transform_vector(r, {1, 0, 0}), {0, 0, -1}, kTol);
}

TEST(Mat4, NormalMatrixKeepsNormalsPerpendicular) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> us(0.2f, 5), ua(-180, 180), ut(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat4 m =
        translate({ut(rng), ut(rng), ut(rng)}) * rotate_axis_angle(random_unit(rng), ua(rng)) *
        scale({us(rng), us(rng), -us(rng)}) * rotate_axis_angle(random_unit(rng), ua(rng));
    const Mat4 nm = normal_matrix(m);
    const Vec3 n = random_unit(rng);
    const Vec3 t = normalize(cross(n, random_unit(rng)));  // a tangent
    const Vec3 n2 = normalize(transform_vector(nm, n));
    const Vec3 t2 = normalize(transform_vector(m, t));
    EXPECT_NEAR(dot(n2, t2), 0, 1e-5) << "trial " << trial;
  }
  // Non-uniform scale of a 45-degree plane: the plain matrix would tilt the normal wrongly.
  const Mat4 s = scale({4, 1, 1});
  const Vec3 n = normalize(transform_vector(normal_matrix(s), normalize(Vec3{1, 1, 0})));
  const Vec3 t = normalize(transform_vector(s, {1, -1, 0}));
  EXPECT_NEAR(dot(n, t), 0, 1e-6);
  EXPECT_GT(std::fabs(dot(normalize(transform_vector(s, {1, 1, 0})), t)), 0.1f);
  // Singular matrices give the identity (documented fallback).
  EXPECT_EQ(normal_matrix(scale({1, 0, 1})), Mat4::identity());
}

TEST(Mat4, MaxScaleOfRotationTimesScale) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> us(0.1f, 10), ua(-180, 180), ut(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 s{us(rng), us(rng), us(rng)};
    const float largest = std::fmax(s.x, std::fmax(s.y, s.z));
    const Vec3 signed_s{s.x, trial % 2 ? -s.y : s.y, s.z};  // mirrors too
    const Mat4 m = translate({ut(rng), ut(rng), ut(rng)}) *
                   rotate_axis_angle(random_unit(rng), ua(rng)) * scale(signed_s);
    EXPECT_NEAR(max_scale(m), largest, 1e-5f * largest) << "trial " << trial;
  }
  EXPECT_EQ(max_scale(Mat4::identity()), 1.0f);
  EXPECT_EQ(max_scale(scale({2, -3, 0.5f})), 3.0f);
  // For any matrix it bounds the stretch of every vector.
  const Mat4 shear = [] {
    Mat4 m;
    m.m[0][1] = 2;
    m.m[1][2] = -1;
    return m;
  }();
  const float bound = max_scale(shear);
  std::mt19937 r2(8);
  for (int i = 0; i < 100; ++i) {
    const Vec3 v = random_unit(r2);
    EXPECT_LE(length(transform_vector(shear, v)), bound * (1 + 1e-6f));
  }
}

}  // namespace
}  // namespace candela
