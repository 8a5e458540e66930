// Tests of the viewing transforms (scene/camera.h): look-at against hand-computed matrices and
// its error cases, the perspective and orthographic matrices against their formulas, and the
// checks of camera_matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "scene/camera.h"

namespace candela::scene {
namespace {

// Float round-off of a few operations on values of order 1.
constexpr float kTol = 1e-6f;

void expect_mat_near(const Mat4& a, const Mat4& b, float tol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << "entry " << i << j;
}

Vec3 ndc(const Mat4& clip_from_view, Vec3 p_view) {
  const Vec4 c = clip_from_view * Vec4{p_view.x, p_view.y, p_view.z, 1};
  return c.xyz() / c.w;
}

TEST(LookAt, AlongMinusZIsATranslation) {
  const auto v = look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v, translate({0, 0, -5}));  // exact: only 0, 1 and 5 are involved
}

TEST(LookAt, EyeOnTheXAxisRotatesBy90Degrees) {
  // Looking from +x toward the origin: view x = world -z, view y = world y, view z = world x.
  const auto v = look_at({5, 0, 0}, {0, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(v.ok());
  Mat4 expected;
  expected.m[0][0] = 0, expected.m[0][2] = -1;
  expected.m[2][0] = 1, expected.m[2][2] = 0, expected.m[2][3] = -5;
  EXPECT_EQ(*v, expected);
  expect_mat_near(*v, translate({0, 0, -5}) * rotate_axis_angle({0, 1, 0}, -90), kTol);
  const Vec3 target_view = transform_point(*v, {0, 0, 0});
  EXPECT_EQ(target_view, (Vec3{0, 0, -5}));
  EXPECT_EQ(transform_point(*v, {5, 0, 0}), (Vec3{0, 0, 0}));
}

TEST(LookAt, ViewMatrixIsOrthonormalAndRightHanded) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 eye{u(rng), u(rng), u(rng)}, target{u(rng), u(rng), u(rng)},
        up{u(rng), u(rng), u(rng)};
    const auto v = look_at(eye, target, up);
    if (!v.ok()) continue;
    const Vec3 r[3] = {{v->m[0][0], v->m[0][1], v->m[0][2]},
                       {v->m[1][0], v->m[1][1], v->m[1][2]},
                       {v->m[2][0], v->m[2][1], v->m[2][2]}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(dot(r[i], r[j]), i == j ? 1.0f : 0.0f, 1e-5);
    EXPECT_NEAR(dot(cross(r[0], r[1]), r[2]), 1.0f, 1e-5);  // determinant +1
    EXPECT_EQ(v->m[3][0], 0);
    EXPECT_EQ(v->m[3][3], 1);
    // The eye goes to the origin, the target onto the -z axis at its distance.
    const Vec3 e = transform_point(*v, eye), t = transform_point(*v, target);
    EXPECT_NEAR(length(e), 0, 1e-4);
    EXPECT_NEAR(t.x, 0, 1e-4);
    EXPECT_NEAR(t.y, 0, 1e-4);
    EXPECT_NEAR(t.z, -length(target - eye), 1e-4);
    // Up lands in the upper half of the view's y-z plane.
    EXPECT_GT(transform_vector(*v, up).y, 0);
  }
}

TEST(LookAt, Errors) {
  EXPECT_FALSE(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1}).ok());   // up along the view direction
  EXPECT_FALSE(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, -3}).ok());  // anti-parallel, any length
  EXPECT_FALSE(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 0}).ok());
  EXPECT_FALSE(look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}).ok());  // eye == target
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(look_at({nan, 0, 5}, {0, 0, 0}, {0, 1, 0}).ok());
  EXPECT_FALSE(look_at({0, 0, 5}, {0, 0, 0}, {0, nan, 0}).ok());
  // A short up vector is fine.
  EXPECT_TRUE(look_at({0, 0, 5}, {0, 0, 0}, {0, 1e-3f, 0}).ok());
}

TEST(Perspective, EntriesMatchTheFormula) {
  // fov 90: cot(45 deg) = 1; aspect 2, near 1, far 10.
  const Mat4 p = perspective(90, 2, 1, 10);
  Mat4 expected;
  expected.m[0][0] = 0.5f;
  expected.m[1][1] = 1;
  expected.m[2][2] = -11.0f / 9;  // (f + n) / (n - f)
  expected.m[2][3] = -20.0f / 9;  // 2 f n / (n - f)
  expected.m[3][2] = -1;
  expected.m[3][3] = 0;
  expect_mat_near(p, expected, kTol);
  EXPECT_EQ(p.m[3][2], -1.0f);
  EXPECT_EQ(p.m[3][3], 0.0f);
  EXPECT_EQ(p.m[0][1], 0.0f);
}

TEST(Perspective, NearAndFarMapToMinusOneAndOne) {
  const Mat4 p = perspective(90, 2, 1, 10);
  EXPECT_NEAR(ndc(p, {0, 0, -1}).z, -1, kTol);
  EXPECT_NEAR(ndc(p, {0, 0, -10}).z, 1, kTol);
  // The corners of the near rectangle (half-height 1, half-width 2) go to the NDC corners.
  const Vec3 c = ndc(p, {2, 1, -1});
  EXPECT_NEAR(c.x, 1, kTol);
  EXPECT_NEAR(c.y, 1, kTol);
  const Vec3 d = ndc(p, {-20, -10, -10});
  EXPECT_NEAR(d.x, -1, kTol);
  EXPECT_NEAR(d.y, -1, kTol);
  EXPECT_NEAR(d.z, 1, kTol);
}

TEST(Orthographic, EntriesAndMapping) {
  // Height 4, aspect 2 (width 8), near 1, far 10.
  const Mat4 o = orthographic(4, 2, 1, 10);
  Mat4 expected;
  expected.m[0][0] = 0.25f;
  expected.m[1][1] = 0.5f;
  expected.m[2][2] = -2.0f / 9;
  expected.m[2][3] = -11.0f / 9;
  expect_mat_near(o, expected, kTol);
  EXPECT_EQ(o.m[3][3], 1.0f);
  EXPECT_EQ(o.m[3][2], 0.0f);
  EXPECT_NEAR(ndc(o, {0, 0, -1}).z, -1, kTol);
  EXPECT_NEAR(ndc(o, {0, 0, -10}).z, 1, kTol);
  const Vec3 c = ndc(o, {4, -2, -5});
  EXPECT_NEAR(c.x, 1, kTol);
  EXPECT_NEAR(c.y, -1, kTol);
}

TEST(CameraMatrices, ValidatesTheCamera) {
  const Camera good;
  const auto m = camera_matrices(good, 1.5f);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->clip_from_world, m->clip_from_view * m->view_from_world);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto rejects = [](Camera c, float aspect = 1.5f) {
    return !camera_matrices(c, aspect).ok();
  };
  Camera c;
  c.near = 0;
  EXPECT_TRUE(rejects(c));
  c.near = -1;
  EXPECT_TRUE(rejects(c));
  c.near = nan;
  EXPECT_TRUE(rejects(c));
  c = good, c.far = c.near;
  EXPECT_TRUE(rejects(c));
  c = good, c.far = c.near / 2;
  EXPECT_TRUE(rejects(c));
  c = good, c.far = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(rejects(c));
  for (const float fov : {0.0f, 180.0f, -10.0f, 200.0f, nan}) {
    c = good, c.fov_y_deg = fov;
    EXPECT_TRUE(rejects(c)) << fov;
  }
  c = good, c.fov_y_deg = 179;
  EXPECT_FALSE(rejects(c));
  c = good, c.up = {0, 0, 1};  // parallel to eye -> target of the default camera
  EXPECT_TRUE(rejects(c));
  c = good, c.target = c.eye;
  EXPECT_TRUE(rejects(c));
  EXPECT_TRUE(rejects(good, 0));
  EXPECT_TRUE(rejects(good, nan));

  c = good, c.projection = Projection::Orthographic;
  EXPECT_FALSE(rejects(c));
  c.fov_y_deg = 0;  // unused by orthographic cameras
  EXPECT_FALSE(rejects(c));
  c.ortho_height = 0;
  EXPECT_TRUE(rejects(c));
  c.ortho_height = -2;
  EXPECT_TRUE(rejects(c));
}

}  // namespace
}  // namespace candela::scene
