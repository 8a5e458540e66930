// Cameras of the API (candela/camera.h): the factories, and the OpenCV view of any pinhole
// camera read back from the matrices every renderer uses (scene::camera_matrices), by inverting
// scene::opencv_projection's entries.
#include "scene/camera.h"

#include <candela/camera.h>

#include "render/convert.h"
#include "render/errors.h"

namespace candela {

Camera Camera::look_at(Float3 eye, Float3 target, Float3 up, float fov_y_deg, float near,
                       float far) {
  Camera c;
  c.projection = Projection::Perspective;
  c.eye = eye, c.target = target, c.up = up;
  c.fov_y_deg = fov_y_deg;
  c.near = near, c.far = far;
  validate(c);
  return c;
}

Camera Camera::orthographic(float left, float right, float bottom, float top, float near, float far,
                            Float3 eye, Float3 target, Float3 up) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.left = left, c.right = right, c.bottom = bottom, c.top = top;
  c.near = near, c.far = far;
  c.eye = eye, c.target = target, c.up = up;
  validate(c);
  return c;
}

Camera Camera::from_opencv(const Matrix3& K, const Matrix3& R, Float3 t, int width, int height,
                           float near, float far) {
  Camera c;
  c.projection = Projection::OpenCv;
  c.K = K, c.R = R, c.t = t;
  c.width = width, c.height = height;
  c.near = near, c.far = far;
  validate(c);
  return c;
}

void validate(const Camera& camera) {
  (void)api::to_internal(camera);
}

namespace {

scene::CameraMatrices matrices(const Camera& camera, int width, int height) {
  if (width < 1 || height < 1) api::raise("camera: the image size must be positive");
  return api::take(scene::camera_matrices(api::to_internal(camera), float(width) / float(height)));
}

}  // namespace

PinholeParameters opencv_parameters(const Camera& camera, int width, int height) {
  if (camera.projection == Projection::Orthographic)
    api::raise("camera: an orthographic camera has no OpenCV pinhole");
  const scene::CameraMatrices m = matrices(camera, width, height);
  const Mat4& p = m.clip_from_view;
  const Mat4& v = m.view_from_world;
  const float w = float(width), h = float(height);
  PinholeParameters out;
  // opencv_projection: P00 = 2 fx / W, P01 = -2 skew / W, P02 = 1 - 2 (cx + 0.5) / W,
  // P11 = 2 fy / H, P12 = 2 (cy + 0.5) / H - 1.
  out.K = {p.m[0][0] * w / 2,
           -p.m[0][1] * w / 2,
           (1 - p.m[0][2]) * w / 2 - 0.5f,
           0,
           p.m[1][1] * h / 2,
           (p.m[1][2] + 1) * h / 2 - 0.5f,
           0,
           0,
           1};
  // camera_from_world = diag(1, -1, -1) * view_from_world.
  for (int i = 0; i < 3; ++i) {
    const float s = i == 0 ? 1.0f : -1.0f;
    for (int k = 0; k < 3; ++k) out.R[size_t(3 * i + k)] = s * v.m[i][k];
    out.t[size_t(i)] = s * v.m[i][3];
  }
  return out;
}

std::array<float, 3> project(const Camera& camera, Float3 world_point, int width, int height) {
  const scene::CameraMatrices m = matrices(camera, width, height);
  const Vec4 p_view = m.view_from_world * Vec4{world_point[0], world_point[1], world_point[2], 1};
  const Vec4 clip = m.clip_from_view * p_view;
  const float wx = (clip.x / clip.w + 1) * float(width) / 2;
  const float wy = (clip.y / clip.w + 1) * float(height) / 2;
  return {wx - 0.5f, float(height) - wy - 0.5f, -p_view.z};
}

}  // namespace candela
