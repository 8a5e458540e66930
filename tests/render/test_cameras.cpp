// One camera model in every renderer: an OpenCV camera with its principal point 60 and 40 px off
// centre and a non-zero skew renders the same ids and mask in the rasterizer and the Whitted ray
// tracer (pixel for pixel, but for the few pixels on silhouette edges where the two coverage
// rules may differ) and the same depth and distance; points projected with K [R | t] in double
// precision land on the pixels showing them; an off-centre glOrtho window likewise. And the
// docs' R + t example of camera.opencv loads, in scenes and views files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "api_scenes.h"

namespace candela::test {
namespace {

Camera off_centre_opencv() {
  // 96 x 72 image; cx, cy moved by (+25, +15) px (a quarter of the image), skew 12: far from the
  // centred, square-pixel case the ray tracers used to assume.
  const Matrix3 K{70, 12, 47.5f + 25, 0, 72, 35.5f + 15, 0, 0, 1};
  // Looking at (0, 0.4, 0) from (0.3, 1.6, 4): R's rows are the camera's x (right), y (down) and
  // z (forward) axes in world space; right = forward x world up, down = forward x right.
  const double eye[3] = {0.3, 1.6, 4}, target[3] = {0, 0.4, 0};
  double z[3], x[3], y[3];
  for (int k = 0; k < 3; ++k) z[k] = target[k] - eye[k];
  const auto normalise = [](double* v) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; ++k) v[k] /= l;
  };
  normalise(z);
  x[0] = -z[2], x[1] = 0, x[2] = z[0];
  normalise(x);
  y[0] = z[1] * x[2] - z[2] * x[1], y[1] = z[2] * x[0] - z[0] * x[2],
  y[2] = z[0] * x[1] - z[1] * x[0];
  Matrix3 R;
  Float3 t;
  for (int k = 0; k < 3; ++k)
    R[size_t(k)] = float(x[k]), R[size_t(3 + k)] = float(y[k]), R[size_t(6 + k)] = float(z[k]);
  for (int i = 0; i < 3; ++i)
    t[size_t(i)] = -float(R[size_t(3 * i)] * eye[0] + R[size_t(3 * i + 1)] * eye[1] +
                          R[size_t(3 * i + 2)] * eye[2]);
  return Camera::from_opencv(K, R, t, 96, 72, 0.1f, 100);
}

struct Agreement {
  size_t pixels = 0, id_mismatches = 0, both_hit = 0;
  double worst_depth = 0, worst_distance = 0;
};

Agreement compare(const Frame& a, const Frame& b) {
  Agreement g;
  g.pixels = a.object_id.size();
  for (size_t i = 0; i < g.pixels; ++i) {
    if (a.object_id[i] != b.object_id[i] || a.mask[i] != b.mask[i]) {
      ++g.id_mismatches;
      continue;
    }
    if (a.object_id[i] == 0) continue;
    ++g.both_hit;
    g.worst_depth = std::max(g.worst_depth, double(std::abs(a.depth[i] - b.depth[i]) / a.depth[i]));
    g.worst_distance =
        std::max(g.worst_distance, double(std::abs(a.distance[i] - b.distance[i]) / a.distance[i]));
  }
  return g;
}

void expect_renderers_agree(const Scene& s, const Camera& camera) {
  RenderOptions o;
  o.camera = camera;
  o.aovs = {Aov::ObjectId, Aov::Mask, Aov::Depth, Aov::Distance};
  o.raster.cull = Cull::None;  // the ray tracers see back faces too
  const Frame raster = render(s, o);
  o.renderer = Renderer::Whitted;
  o.raster = {};
  const Frame whitted = render(s, o);
  const Agreement g = compare(raster, whitted);
  EXPECT_GT(g.both_hit, g.pixels / 3);
  // Silhouette pixels whose centre lies within float round-off of an edge: a handful at most.
  EXPECT_LE(g.id_mismatches, g.pixels / 500) << g.id_mismatches << " of " << g.pixels;
  EXPECT_LT(g.worst_depth, 1e-4);
  EXPECT_LT(g.worst_distance, 1e-4);
}

TEST(Cameras, OffCentreSkewedOpenCvIsTheSameInRasterAndRayTracer) {
  expect_renderers_agree(boxes_scene(), off_centre_opencv());
}

TEST(Cameras, OffCentreOrthographicWindowIsTheSameInRasterAndRayTracer) {
  expect_renderers_agree(boxes_scene(), Camera::orthographic(-1.0f, 2.5f, -0.6f, 1.9f, 0.1f, 50,
                                                             {0.3f, 1.6f, 4}, {0, 0.4f, 0}));
}

// Corners of the near square projected by K [R | t] (double precision, as cv2.projectPoints
// without distortion) land on pixels whose object id is that square's, in both renderers, and
// the depth there is the point's camera z.
TEST(Cameras, OpenCvProjectionLandsOnTheRenderedPixels) {
  const Scene s = boxes_scene();
  const Camera cam = off_centre_opencv();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    RenderOptions o;
    o.renderer = r;
    o.camera = cam;
    o.aovs = {Aov::ObjectId, Aov::Depth};
    const Frame f = render(s, o);
    ASSERT_EQ(f.width, 96);  // the OpenCV camera's own size
    // Points inside the near square (object 2): its centre and points towards its corners.
    for (const auto& local :
         {Float2{0, 0}, Float2{0.6f, 0.6f}, Float2{-0.6f, 0.5f}, Float2{0.5f, -0.6f}}) {
      const double X[3] = {-0.8 + 0.6 * local[0], 0.6 + 0.6 * local[1], 0.3};
      double c[3];
      for (int i = 0; i < 3; ++i)
        c[i] = cam.R[size_t(3 * i)] * X[0] + cam.R[size_t(3 * i + 1)] * X[1] +
               cam.R[size_t(3 * i + 2)] * X[2] + cam.t[size_t(i)];
      const double u = (cam.K[0] * c[0] + cam.K[1] * c[1]) / c[2] + cam.K[2];
      const double v = cam.K[4] * c[1] / c[2] + cam.K[5];
      const int i = int(std::lround(u)), j = int(std::lround(v));
      ASSERT_TRUE(i >= 0 && i < f.width && j >= 0 && j < f.height) << u << "," << v;
      EXPECT_EQ(f.object_id[size_t(j) * f.width + i], 2u)
          << renderer_name(r) << " " << u << "," << v;
      const std::array<float, 3> p =
          project(cam, {float(X[0]), float(X[1]), float(X[2])}, f.width, f.height);
      EXPECT_NEAR(p[0], u, 1e-3);
      EXPECT_NEAR(p[1], v, 1e-3);
      EXPECT_NEAR(p[2], c[2], 1e-4);
    }
  }
}

TEST(Cameras, OpenCvParametersOfALookAtCameraReprojectItsPixels) {
  const Camera cam = Camera::look_at({1, 2, 3}, {0, 0, 0}, {0, 1, 0}, 50);
  const PinholeParameters p = opencv_parameters(cam, 200, 100);
  const double fy = 50 / std::tan(50 * M_PI / 360);  // (H / 2) / tan(fov_y / 2)
  EXPECT_NEAR(p.K[4], fy, 1e-3);
  EXPECT_NEAR(p.K[0], fy, 1e-3);  // square pixels
  EXPECT_NEAR(p.K[2], 99.5, 1e-4);
  EXPECT_NEAR(p.K[5], 49.5, 1e-4);
  // The target lands on the principal point, at depth |eye - target|.
  const auto px = project(cam, {0, 0, 0}, 200, 100);
  EXPECT_NEAR(px[0], 99.5, 1e-3);
  EXPECT_NEAR(px[1], 49.5, 1e-3);
  EXPECT_NEAR(px[2], std::sqrt(14.0), 1e-5);
  EXPECT_THROW(opencv_parameters(Camera::orthographic(-1, 1, -1, 1, 0.1f, 10), 10, 10), Exception);
}

// docs/cameras.md's example, verbatim.
constexpr const char* kDocsExample = R"("camera": {"near": 0.05, "far": 100,
           "opencv": {"fx": 800, "fy": 800, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480,
                      "R": [[1, 0, 0], [0, -1, 0], [0, 0, -1]], "t": [0, 0, 5]}})";

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("candela_api_" + name);
}

TEST(Cameras, TheDocsRAndTExampleLoadsInScenesAndViews) {
  const auto scene_path = temp("docs_camera.json");
  std::ofstream(scene_path) << "{" << kDocsExample << "}";
  const Scene s = Scene::load(scene_path.string());
  const Camera c = s.camera();
  ASSERT_EQ(c.projection, Projection::OpenCv);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.t[2], 5);
  EXPECT_EQ(c.R[4], -1);
  // "a camera at (0, 0, 5) looking down world -z with world +y up": the origin lands on the
  // principal point, (0, 1, 0) 160 px above it (fy / 5).
  auto p = project(c, {0, 0, 0}, 640, 480);
  EXPECT_NEAR(p[0], 319.5, 1e-3);
  EXPECT_NEAR(p[1], 239.5, 1e-3);
  EXPECT_NEAR(p[2], 5, 1e-5);
  p = project(c, {0, 1, 0}, 640, 480);
  EXPECT_NEAR(p[1], 239.5 - 160, 1e-3);
  const auto views_path = temp("docs_views.json");
  std::string camera = kDocsExample;
  camera = camera.substr(camera.find('{'));
  std::ofstream(views_path) << "{\"views\": [" << camera << ", " << camera << "]}";
  const std::vector<Camera> views = load_views(views_path.string());
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[1].projection, Projection::OpenCv);
  EXPECT_EQ(views[1].K[0], 800);
}

TEST(Cameras, BadCamerasThrowNamingTheProblem) {
  EXPECT_THROW(Camera::look_at({0, 0, 0}, {0, 0, 0}), Exception);
  EXPECT_THROW(Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1}), Exception);
  EXPECT_THROW(Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45, 1, 0.5f), Exception);
  EXPECT_THROW(Camera::orthographic(1, -1, -1, 1, 0.1f, 10), Exception);
  const Matrix3 K{500, 0, 320, 0, 500, 240, 0, 0, 1}, I{1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_THROW(Camera::from_opencv(K, I, {0, 0, 0}, 0, 480), Exception);
  EXPECT_THROW(Camera::from_opencv({-1, 0, 320, 0, 500, 240, 0, 0, 1}, I, {0, 0, 0}, 640, 480),
               Exception);
  EXPECT_THROW(Camera::from_opencv(K, {0, 0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0}, 640, 480), Exception);
  try {
    Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1});
    FAIL();
  } catch (const Exception& e) {
    EXPECT_NE(std::string(e.what()).find("up vector"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace candela::test
