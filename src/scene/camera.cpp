// Viewing and projection matrices (OpenGL conventions, right-handed view space looking down -z),
// and OpenCV pinhole cameras (intrinsics fx, fy, cx, cy, skew; extrinsics [R | t]) turned into
// the same matrices so that the rasterizer lands points on the pixels OpenCV predicts
// (docs/cameras.md).
#include "scene/camera.h"

#include <cmath>

namespace candela::scene {

Result<Mat4> look_at(Vec3 eye, Vec3 target, Vec3 up) {
  if (!is_finite(eye) || !is_finite(target) || !is_finite(up))
    return Error{"", 0, "camera: eye, target and up must be finite"};
  const Vec3 view = target - eye;
  if (length(view) == 0) return Error{"", 0, "camera: eye and target are the same point"};
  const Vec3 f = normalize(view);
  const Vec3 side = cross(f, up);
  // Parallel when the sine of the angle between up and the view direction is ~0. The tolerance
  // is relative to |up| so that short up vectors behave like long ones.
  if (length(up) == 0 || length(side) <= 1e-6f * length(up))
    return Error{"", 0, "camera: the up vector is parallel to the view direction"};
  const Vec3 s = normalize(side);
  const Vec3 u = cross(s, f);
  Mat4 m;
  m.m[0][0] = s.x, m.m[0][1] = s.y, m.m[0][2] = s.z, m.m[0][3] = -dot(s, eye);
  m.m[1][0] = u.x, m.m[1][1] = u.y, m.m[1][2] = u.z, m.m[1][3] = -dot(u, eye);
  m.m[2][0] = -f.x, m.m[2][1] = -f.y, m.m[2][2] = -f.z, m.m[2][3] = dot(f, eye);
  return m;
}

Mat4 perspective(float fov_y_deg, float aspect, float near, float far) {
  const float t = 1.0f / std::tan(radians(fov_y_deg) * 0.5f);
  Mat4 m;
  m.m[0][0] = t / aspect;
  m.m[1][1] = t;
  m.m[2][2] = (far + near) / (near - far);
  m.m[2][3] = 2 * far * near / (near - far);
  m.m[3][2] = -1;
  m.m[3][3] = 0;
  return m;
}

Mat4 orthographic(float height, float aspect, float near, float far) {
  Mat4 m;
  m.m[0][0] = 2.0f / (height * aspect);
  m.m[1][1] = 2.0f / height;
  m.m[2][2] = -2.0f / (far - near);
  m.m[2][3] = -(far + near) / (far - near);
  return m;
}

Mat4 orthographic(const OrthoWindow& w, float near, float far) {
  Mat4 m;
  m.m[0][0] = 2.0f / (w.right - w.left);
  m.m[0][3] = -(w.right + w.left) / (w.right - w.left);
  m.m[1][1] = 2.0f / (w.top - w.bottom);
  m.m[1][3] = -(w.top + w.bottom) / (w.top - w.bottom);
  m.m[2][2] = -2.0f / (far - near);
  m.m[2][3] = -(far + near) / (far - near);
  return m;
}

ViewRays make_view_rays(const Mat4& p, bool orthographic) {
  ViewRays r;
  r.inv_p00 = 1.0f / p.m[0][0];
  r.inv_p11 = 1.0f / p.m[1][1];
  r.p01 = p.m[0][1], r.p02 = p.m[0][2], r.p03 = p.m[0][3];
  r.p12 = p.m[1][2], r.p13 = p.m[1][3];
  r.orthographic = orthographic;
  return r;
}

Mat4 opencv_projection(const OpenCvCamera& cv, float near, float far) {
  // clip = (x_ndc, y_ndc) * w with w = Z = -z_view; x_window = (x_ndc + 1) W / 2 must equal
  // u + 0.5 = fx X/Z + skew Y/Z + cx + 0.5 with X = x_view, Y = -y_view; likewise for y.
  const float w = static_cast<float>(cv.width), h = static_cast<float>(cv.height);
  Mat4 m;
  m.m[0][0] = 2 * cv.fx / w;
  m.m[0][1] = -2 * cv.skew / w;
  m.m[0][2] = 1 - 2 * (cv.cx + 0.5f) / w;
  m.m[1][1] = 2 * cv.fy / h;
  m.m[1][2] = 2 * (cv.cy + 0.5f) / h - 1;
  m.m[2][2] = (far + near) / (near - far);
  m.m[2][3] = 2 * far * near / (near - far);
  m.m[3][2] = -1;
  m.m[3][3] = 0;
  return m;
}

Mat4 opencv_view_from_world(const OpenCvCamera& cv) {
  Mat4 flip;
  flip.m[1][1] = -1;
  flip.m[2][2] = -1;
  return flip * cv.camera_from_world;
}

namespace {

Status check_opencv(const OpenCvCamera& cv) {
  const auto finite_pos = [](float v) { return std::isfinite(v) && v > 0; };
  if (!finite_pos(cv.fx) || !finite_pos(cv.fy) || !std::isfinite(cv.cx) || !std::isfinite(cv.cy) ||
      !std::isfinite(cv.skew))
    return Error{"", 0, "camera: OpenCV intrinsics need finite fx, fy > 0 and finite cx, cy"};
  if (cv.width <= 0 || cv.height <= 0 || cv.width > 16384 || cv.height > 16384)
    return Error{"", 0, "camera: OpenCV image size out of range"};
  const Mat4& e = cv.camera_from_world;
  for (const auto& row : e.m)
    for (float v : row)
      if (!std::isfinite(v)) return Error{"", 0, "camera: OpenCV extrinsics must be finite"};
  if (e.m[3][0] != 0 || e.m[3][1] != 0 || e.m[3][2] != 0 || e.m[3][3] != 1)
    return Error{"", 0, "camera: OpenCV extrinsics' last row must be (0, 0, 0, 1)"};
  if (!inverse(e)) return Error{"", 0, "camera: OpenCV extrinsics are singular"};
  return {};
}

}  // namespace

Status set_opencv(Camera& camera, const OpenCvCamera& cv) {
  auto ok = check_opencv(cv);
  if (!ok) return ok;
  const Mat4 world_from_camera = *inverse(cv.camera_from_world);
  camera.opencv = cv;
  camera.projection = Projection::Perspective;
  camera.eye = transform_point(world_from_camera, {0, 0, 0});
  camera.target = transform_point(world_from_camera, {0, 0, 1});           // OpenCV looks down +z
  camera.up = normalize(transform_vector(world_from_camera, {0, -1, 0}));  // and y is down
  camera.fov_y_deg = 2 * std::atan(static_cast<float>(cv.height) / (2 * cv.fy)) * 180.0f / kPi;
  return {};
}

Result<CameraMatrices> camera_matrices(const Camera& c, float aspect) {
  if (!(std::isfinite(c.near) && std::isfinite(c.far) && c.near > 0 && c.far > c.near))
    return Error{"", 0, "camera: need 0 < near < far"};
  if (c.opencv) {
    auto ok = check_opencv(*c.opencv);
    if (!ok) return ok.error();
    const Mat4 view = opencv_view_from_world(*c.opencv);
    const Mat4 proj = opencv_projection(*c.opencv, c.near, c.far);
    return CameraMatrices{view, proj, proj * view};
  }
  if (!(std::isfinite(aspect) && aspect > 0)) return Error{"", 0, "camera: bad aspect ratio"};
  Mat4 proj;
  if (c.projection == Projection::Perspective) {
    if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180))
      return Error{"", 0, "camera: fov_y must be between 0 and 180 degrees"};
    proj = perspective(c.fov_y_deg, aspect, c.near, c.far);
  } else if (c.ortho_window) {
    const OrthoWindow& w = *c.ortho_window;
    if (!(std::isfinite(w.left) && std::isfinite(w.right) && std::isfinite(w.bottom) &&
          std::isfinite(w.top) && w.left < w.right && w.bottom < w.top))
      return Error{"", 0, "camera: the orthographic window needs left < right and bottom < top"};
    proj = orthographic(w, c.near, c.far);
  } else {
    if (!(std::isfinite(c.ortho_height) && c.ortho_height > 0))
      return Error{"", 0, "camera: ortho_height must be positive"};
    proj = orthographic(c.ortho_height, aspect, c.near, c.far);
  }
  auto view = look_at(c.eye, c.target, c.up);
  if (!view) return view.error();
  return CameraMatrices{*view, proj, proj * *view};
}

}  // namespace candela::scene
