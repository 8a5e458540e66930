// Cameras (docs/cameras.md): a perspective look-at camera, an orthographic camera with a
// glOrtho-style window, or an OpenCV pinhole camera from intrinsics K and extrinsics R, t.
// Every renderer and every AOV uses the same camera model: rays leave the eye (orthographic: the
// plane through the eye, along the view direction); near and far only bound the rasterizer's
// depth range, and 0 < near < far. Pixel conventions: OpenCV's pixel (u, v) has the centre of
// the top-left pixel at (0, 0), v down; a Frame's rows are top row first, so Frame pixel
// (column i, row j) is OpenCV's (u, v) = (i, j).
#pragma once
#include <candela/export.h>
#include <candela/types.h>

namespace candela {

enum class Projection : uint8_t { Perspective, Orthographic, OpenCv };

struct CANDELA_API Camera {
  Projection projection = Projection::Perspective;
  // Perspective and Orthographic: the pose; the camera looks from eye to target, up is +y of
  // the picture.
  Float3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  float fov_y_deg = 45;  // Perspective: vertical field of view; the image aspect sets the other
  // Orthographic: the view volume's window in view space (x right, y up), like glOrtho; the
  // image shows exactly this window whatever its size (a different aspect stretches).
  float left = -1, right = 1, bottom = -1, top = 1;
  // OpenCv: intrinsics K = [fx skew cx; 0 fy cy; 0 0 1] for an image of width x height, and
  // extrinsics x_cam = R x_world + t (camera looks down +z, +y down). Rendering at another size
  // scales the picture; RenderOptions width/height 0 renders at width x height.
  Matrix3 K{500, 0, 319.5f, 0, 500, 239.5f, 0, 0, 1};
  Matrix3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Float3 t{0, 0, 0};
  int width = 0, height = 0;
  float near = 0.1f, far = 100.0f;

  static Camera look_at(Float3 eye, Float3 target, Float3 up = {0, 1, 0}, float fov_y_deg = 45,
                        float near = 0.1f, float far = 100.0f);
  static Camera orthographic(float left, float right, float bottom, float top, float near,
                             float far, Float3 eye = {0, 0, 0}, Float3 target = {0, 0, -1},
                             Float3 up = {0, 1, 0});
  static Camera from_opencv(const Matrix3& K, const Matrix3& R, Float3 t, int width, int height,
                            float near = 0.01f, float far = 1000.0f);
};

// A camera's pinhole as OpenCV writes it, for an image of width x height: K, R, t such that
// world point X lands on pixel (u, v) = (K (R X + t)).xy / z. For perspective and OpenCV
// cameras (an OpenCV camera at another size has its K scaled); throws for orthographic ones and
// for invalid cameras. What a dataset stores next to each rendered view.
struct PinholeParameters {
  Matrix3 K, R;
  Float3 t{};
};
CANDELA_API PinholeParameters opencv_parameters(const Camera& camera, int width, int height);

// Where a world point lands in a width x height image: OpenCV pixel (u, v) (centre of the top-left
// pixel (0, 0)) and the point's depth along the view direction (the depth AOV's quantity). Every
// renderer draws the point there. Throws for an invalid camera.
CANDELA_API std::array<float, 3> project(const Camera& camera, Float3 world_point, int width,
                                         int height);

// Throws candela::Exception naming the problem when the camera cannot render (non-finite values,
// near/far, fov, window, singular R, up parallel to the view direction).
CANDELA_API void validate(const Camera& camera);

}  // namespace candela
