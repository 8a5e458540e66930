// OpenCV cameras: known 3D points through camera_matrices and the viewport transform of
// docs/pipeline.md (window x = (ndc_x + 1) W / 2, y = (ndc_y + 1) H / 2, y up, lower-left pixel
// centre at (0.5, 0.5)) land at OpenCV's pixels u = fx X/Z + s Y/Z + cx, v = fy Y/Z + cy, i.e.
// window (u + 0.5, H - (v + 0.5)), within 0.01 pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/camera.h"

namespace candela::scene {
namespace {

struct Pixel {
  double u, v;
};

// OpenCV's projectPoints without distortion, in double precision.
Pixel opencv_project(const OpenCvCamera& c, Vec3 p) {
  const Mat4& e = c.camera_from_world;
  double x[3];
  for (int i = 0; i < 3; ++i)
    x[i] = double(e.m[i][0]) * p.x + double(e.m[i][1]) * p.y + double(e.m[i][2]) * p.z + e.m[i][3];
  return {c.fx * x[0] / x[2] + c.skew * x[1] / x[2] + c.cx, c.fy * x[1] / x[2] + c.cy};
}

OpenCvCamera sample_camera() {
  OpenCvCamera c;
  c.fx = 812.5f;
  c.fy = 790.25f;
  c.cx = 331.7f;
  c.cy = 245.1f;
  c.width = 640;
  c.height = 480;
  c.camera_from_world = translate({0.2f, -0.1f, 4.0f}) * rotate_euler_xyz({12, -25, 7});
  return c;
}

void expect_matches(const OpenCvCamera& cv) {
  Camera cam;
  cam.near = 0.05f;
  cam.far = 50;
  ASSERT_TRUE(set_opencv(cam, cv));
  auto m = camera_matrices(cam, float(cv.width) / float(cv.height));
  ASSERT_TRUE(m) << m.error().message;
  const Vec3 points[] = {{0, 0, 0},           {0.5f, 0.3f, -0.2f},   {-0.7f, 0.4f, 0.6f},
                         {0.9f, -0.8f, 0.1f}, {-0.3f, -0.6f, -0.9f}, {0.05f, 0.95f, 0.45f}};
  for (const Vec3& p : points) {
    const Vec4 clip = m->clip_from_world * Vec4{p.x, p.y, p.z, 1};
    ASSERT_GT(clip.w, 0);
    const double wx = (double(clip.x) / clip.w + 1) * 0.5 * cv.width;
    const double wy = (double(clip.y) / clip.w + 1) * 0.5 * cv.height;
    const Pixel px = opencv_project(cv, p);
    EXPECT_NEAR(wx, px.u + 0.5, 0.01) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(wy, cv.height - (px.v + 0.5), 0.01) << p.x << " " << p.y << " " << p.z;
    const double zndc = double(clip.z) / clip.w;
    EXPECT_GT(zndc, -1);
    EXPECT_LT(zndc, 1);
  }
}

TEST(CameraOpenCv, ProjectsWhereOpenCvPredicts) {
  expect_matches(sample_camera());
}

TEST(CameraOpenCv, SkewAndOddImageSize) {
  OpenCvCamera c = sample_camera();
  c.skew = 3.5f;
  c.width = 1001;
  c.height = 333;
  c.cx = 500.0f;
  c.cy = 166.0f;
  expect_matches(c);
}

TEST(CameraOpenCv, PrincipalPointIsThePixelCentre) {
  // A point on the optical axis lands on the centre of pixel (cx, cy): with cx = 0, cy = 0,
  // the centre of the top-left pixel, window (0.5, H - 0.5).
  OpenCvCamera c;
  c.cx = 0;
  c.cy = 0;
  c.camera_from_world = Mat4::identity();
  Camera cam;
  ASSERT_TRUE(set_opencv(cam, c));
  auto m = camera_matrices(cam, 1);
  ASSERT_TRUE(m);
  const Vec4 clip = m->clip_from_world * Vec4{0, 0, 3, 1};
  EXPECT_NEAR((clip.x / clip.w + 1) * 0.5f * c.width, 0.5f, 1e-4f);
  EXPECT_NEAR((clip.y / clip.w + 1) * 0.5f * c.height, c.height - 0.5f, 1e-3f);
}

TEST(CameraOpenCv, PoseFieldsFollowTheExtrinsics) {
  OpenCvCamera c;
  c.camera_from_world = translate({0, 0, 5});  // camera at (0, 0, -5) looking down +z
  Camera cam;
  ASSERT_TRUE(set_opencv(cam, c));
  EXPECT_NEAR(cam.eye.z, -5, 1e-5f);
  EXPECT_NEAR(cam.target.z, -4, 1e-5f);
  EXPECT_NEAR(cam.up.y, -1, 1e-5f);  // OpenCV's y is down
  EXPECT_NEAR(cam.fov_y_deg, 2 * std::atan(240.0f / 500.0f) * 180 / kPi, 1e-3f);
}

TEST(CameraOpenCv, RefusesBadParameters) {
  Camera cam;
  OpenCvCamera c;
  c.fx = 0;
  EXPECT_FALSE(set_opencv(cam, c));
  c = {};
  c.width = 0;
  EXPECT_FALSE(set_opencv(cam, c));
  c = {};
  c.camera_from_world.m[3][0] = 1;
  EXPECT_FALSE(set_opencv(cam, c));
  c = {};
  c.camera_from_world.m[0][0] = NAN;
  EXPECT_FALSE(set_opencv(cam, c));
  cam.opencv = c;
  EXPECT_FALSE(camera_matrices(cam, 1));
}

}  // namespace
}  // namespace candela::scene
