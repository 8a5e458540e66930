// Tests of stages 2 and 3 (raster/geometry/cull.h): bounding spheres against the frustum of a
// perspective and an orthographic camera, and back-face / degenerate classification of snapped
// triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "raster/geometry/cull.h"
#include "scene/camera.h"

namespace candela::raster {
namespace {

Frustum camera_frustum(scene::Projection projection) {
  scene::Camera cam;
  cam.eye = {0, 0, 5};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.projection = projection;
  cam.fov_y_deg = 90;
  cam.ortho_height = 4;
  cam.near = 1;
  cam.far = 10;
  const auto m = scene::camera_matrices(cam, 2);  // aspect 2
  EXPECT_TRUE(m.ok());
  return frustum_planes(m->clip_from_world);
}

float distance(const Plane& p, Vec3 x) {
  return dot(p.n, x) + p.d;
}

TEST(FrustumPlanes, NormalisedAndAtTheRightPlaces) {
  // Perspective: half-height = depth (fov 90), half-width = 2 * depth; near at world z = 4,
  // far at z = -5.
  const Frustum f = camera_frustum(scene::Projection::Perspective);
  for (const Plane& p : f) EXPECT_NEAR(length(p.n), 1.0f, 1e-6);
  EXPECT_NEAR(distance(f[4], {0, 0, 0}), 4, 1e-5);    // near
  EXPECT_NEAR(distance(f[5], {0, 0, 0}), 5, 1e-5);    // far
  EXPECT_NEAR(distance(f[0], {-10, 0, 0}), 0, 1e-5);  // left edge at depth 5
  EXPECT_NEAR(distance(f[1], {10, 0, 0}), 0, 1e-5);
  EXPECT_NEAR(distance(f[2], {0, -5, 0}), 0, 1e-5);
  EXPECT_NEAR(distance(f[3], {0, 5, 0}), 0, 1e-5);
  // Distances are Euclidean: the top plane's normal is (0, -1, -1)/sqrt(2).
  EXPECT_NEAR(distance(f[3], {0, 0, 0}), 5 / std::sqrt(2.0f), 1e-5);

  // Orthographic: x in [-4, 4], y in [-2, 2], world z in [-5, 4].
  const Frustum o = camera_frustum(scene::Projection::Orthographic);
  for (const Plane& p : o) EXPECT_NEAR(length(p.n), 1.0f, 1e-6);
  EXPECT_NEAR(distance(o[0], {0, 0, 0}), 4, 1e-5);
  EXPECT_NEAR(distance(o[1], {0, 0, 0}), 4, 1e-5);
  EXPECT_NEAR(distance(o[2], {0, 0, 0}), 2, 1e-5);
  EXPECT_NEAR(distance(o[3], {0, 0, 0}), 2, 1e-5);
  EXPECT_NEAR(distance(o[4], {0, 0, 0}), 4, 1e-5);
  EXPECT_NEAR(distance(o[5], {0, 0, 0}), 5, 1e-5);
}

struct SphereCase {
  Sphere s;
  Containment expected;
  const char* what;
};

void expect_cases(const Frustum& f, std::initializer_list<SphereCase> cases) {
  for (const SphereCase& c : cases) EXPECT_EQ(classify_sphere(f, c.s), c.expected) << c.what;
}

TEST(ClassifySphere, PerspectiveCamera) {
  const Frustum f = camera_frustum(scene::Projection::Perspective);
  using C = Containment;
  expect_cases(f, {
                      {{{0, 0, 0}, 1}, C::Inside, "centre"},
                      {{{-20, 0, 0}, 1}, C::Outside, "left"},
                      {{{20, 0, 0}, 1}, C::Outside, "right"},
                      {{{0, -20, 0}, 1}, C::Outside, "bottom"},
                      {{{0, 20, 0}, 1}, C::Outside, "top"},
                      {{{0, 0, 4.6f}, 0.3f}, C::Outside, "between eye and near plane"},
                      {{{0, 0, 7}, 1}, C::Outside, "behind the eye"},
                      {{{0, 0, -8}, 1}, C::Outside, "beyond far"},
                      {{{10, 0, 0}, 0.5f}, C::Intersecting, "on the right plane"},
                      {{{0, 0, 4}, 0.5f}, C::Intersecting, "on the near plane"},
                      {{{0, 0, -5}, 0.5f}, C::Intersecting, "on the far plane"},
                      {{{0, 0, 0}, 1000}, C::Intersecting, "contains the frustum"},
                      {{{0, 0, 0}, 0}, C::Inside, "a point"},
                  });
}

TEST(ClassifySphere, OrthographicCamera) {
  const Frustum f = camera_frustum(scene::Projection::Orthographic);
  using C = Containment;
  expect_cases(f, {
                      {{{0, 0, 0}, 1}, C::Inside, "centre"},
                      {{{-6, 0, 0}, 1}, C::Outside, "left"},
                      {{{6, 0, 0}, 1}, C::Outside, "right"},
                      {{{0, -4, 0}, 1}, C::Outside, "bottom"},
                      {{{0, 4, 0}, 1}, C::Outside, "top"},
                      {{{0, 0, 4.8f}, 0.5f}, C::Outside, "between eye and near plane"},
                      {{{0, 0, -7}, 1}, C::Outside, "beyond far"},
                      {{{4, 0, 0}, 0.5f}, C::Intersecting, "on the right plane"},
                      {{{0, 2.2f, 0}, 0.5f}, C::Intersecting, "centre outside, overlapping"},
                      {{{0, 0, 0}, 1000}, C::Intersecting, "contains the frustum"},
                      // Exactly tangent from inside: distance == r counts as inside.
                      {{{0, 0, 0}, 2}, C::Inside, "tangent to top and bottom"},
                  });
}

TEST(ClassifySphere, NonFiniteIsIntersecting) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const auto projection : {scene::Projection::Perspective, scene::Projection::Orthographic}) {
    const Frustum f = camera_frustum(projection);
    EXPECT_EQ(classify_sphere(f, {{nan, 0, 0}, 1}), Containment::Intersecting);
    EXPECT_EQ(classify_sphere(f, {{0, 0, 0}, nan}), Containment::Intersecting);
    EXPECT_EQ(classify_sphere(f, {{0, 0, 0}, inf}), Containment::Intersecting);
    EXPECT_EQ(classify_sphere(f, {{-inf, 0, 0}, 1}), Containment::Intersecting);
  }
}

WindowVertex wv(int32_t x, int32_t y) {
  WindowVertex v{};
  v.x = x;
  v.y = y;
  return v;
}

TEST(SignedArea, ExactInIntegers) {
  EXPECT_EQ(signed_area_fixed(wv(0, 0), wv(256, 0), wv(0, 256)), 65536);
  EXPECT_EQ(signed_area_fixed(wv(0, 0), wv(0, 256), wv(256, 0)), -65536);
  // Near-collinear at the edge of the 24-bit range: n = 2^23 - 2, area (n+1)(n-1) - n^2 = -1,
  // which float or double arithmetic on the products would lose.
  const int32_t n = (1 << 23) - 2;
  EXPECT_EQ(signed_area_fixed(wv(0, 0), wv(n + 1, n), wv(n, n - 1)), -1);
  const int32_t m = (1 << 23) - 1;
  EXPECT_EQ(signed_area_fixed(wv(-m, -m), wv(m, -m), wv(-m, m)), int64_t{2 * m} * (2 * m));
}

TEST(ClassifyFace, WindingAndCullMode) {
  const WindowVertex a = wv(0, 0), b = wv(256, 0), c = wv(0, 256);  // counter-clockwise
  using F = FaceResult;
  constexpr auto ccw = FrontFace::CounterClockwise, cw = FrontFace::Clockwise;
  // Front face counter-clockwise.
  EXPECT_EQ(classify_face(a, b, c, CullMode::Back, ccw, false), F::Front);
  EXPECT_EQ(classify_face(a, c, b, CullMode::Back, ccw, false), F::Culled);
  EXPECT_EQ(classify_face(a, b, c, CullMode::Front, ccw, false), F::Culled);
  EXPECT_EQ(classify_face(a, c, b, CullMode::Front, ccw, false), F::Back);
  EXPECT_EQ(classify_face(a, b, c, CullMode::None, ccw, false), F::Front);
  EXPECT_EQ(classify_face(a, c, b, CullMode::None, ccw, false), F::Back);
  // Front face clockwise swaps the roles.
  EXPECT_EQ(classify_face(a, c, b, CullMode::Back, cw, false), F::Front);
  EXPECT_EQ(classify_face(a, b, c, CullMode::Back, cw, false), F::Culled);
  EXPECT_EQ(classify_face(a, c, b, CullMode::Front, cw, false), F::Culled);
  EXPECT_EQ(classify_face(a, b, c, CullMode::Front, cw, false), F::Back);
  // Rotating the vertices keeps the winding.
  EXPECT_EQ(classify_face(b, c, a, CullMode::Back, ccw, false), F::Front);
  EXPECT_EQ(classify_face(c, b, a, CullMode::Back, ccw, false), F::Culled);
}

TEST(ClassifyFace, TwoSidedNeverCulls) {
  const WindowVertex a = wv(0, 0), b = wv(256, 0), c = wv(0, 256);
  for (const CullMode mode : {CullMode::Back, CullMode::Front, CullMode::None}) {
    EXPECT_EQ(classify_face(a, b, c, mode, FrontFace::CounterClockwise, true), FaceResult::Front);
    EXPECT_EQ(classify_face(a, c, b, mode, FrontFace::CounterClockwise, true), FaceResult::Back);
    EXPECT_EQ(classify_face(a, c, b, mode, FrontFace::Clockwise, true), FaceResult::Front);
  }
}

TEST(ClassifyFace, DegenerateAlwaysDropped) {
  const WindowVertex collinear[3] = {wv(0, 0), wv(256, 256), wv(512, 512)};
  const WindowVertex repeated[3] = {wv(10, 20), wv(10, 20), wv(300, -7)};
  const WindowVertex zero[3] = {wv(0, 0), wv(0, 0), wv(0, 0)};
  for (const auto* t : {collinear, repeated, zero})
    for (const CullMode mode : {CullMode::Back, CullMode::Front, CullMode::None})
      for (const bool two_sided : {false, true}) {
        EXPECT_EQ(classify_face(t[0], t[1], t[2], mode, FrontFace::CounterClockwise, two_sided),
                  FaceResult::Degenerate);
        EXPECT_EQ(classify_face(t[2], t[1], t[0], mode, FrontFace::Clockwise, two_sided),
                  FaceResult::Degenerate);
      }
  // The smallest non-degenerate triangle (area of half a sub-pixel) is kept, not culled as small.
  EXPECT_EQ(classify_face(wv(0, 0), wv(1, 0), wv(0, 1), CullMode::Back, FrontFace::CounterClockwise,
                          false),
            FaceResult::Front);
}

}  // namespace
}  // namespace candela::raster
