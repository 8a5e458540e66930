// The viewing transforms: camera from eye/target/up (look-at), perspective and orthographic
// projections (OpenGL conventions: view space looks down -z, clip z in [-w, w]) and the
// viewport transform to window coordinates with the lower-left pixel's centre at (0.5, 0.5).
// pixel = D * P * C^-1 * M * p, with C^-1 = view_from_world.
#pragma once
#include <string>

#include "core/mat4.h"
#include "core/result.h"
#include "scene/scene.h"

namespace candela::scene {

// view_from_world for a camera at eye looking at target. An up vector parallel to the view
// direction (or eye == target, or non-finite input) is an error.
Result<Mat4> look_at(Vec3 eye, Vec3 target, Vec3 up);
Mat4 perspective(float fov_y_deg, float aspect, float near, float far);
Mat4 orthographic(float height, float aspect, float near, float far);

// OpenCV intrinsics as an OpenGL-style projection (view space looking down -z, y up) for an
// image of cam.width x cam.height, so that after the viewport transform (window y up, lower-left
// pixel centre at (0.5, 0.5)) a point lands at window (u + 0.5, height - (v + 0.5)) for
// OpenCV's pixel (u, v). Depth maps near..far to [-1, 1] as perspective() does.
Mat4 opencv_projection(const OpenCvCamera& cam, float near, float far);
// view_from_world from OpenCV extrinsics: diag(1, -1, -1, 1) * camera_from_world.
Mat4 opencv_view_from_world(const OpenCvCamera& cam);
// Sets camera.opencv and makes eye, target, up and fov_y_deg describe the same pinhole (target
// one unit ahead; fov_y from fy and the image height), for code that reads those fields.
// Errors: non-positive or non-finite intrinsics, image size out of range, extrinsics that are
// not finite or whose last row is not (0, 0, 0, 1), or whose rotation part is singular.
Status set_opencv(Camera& camera, const OpenCvCamera& cv);

Mat4 orthographic(const OrthoWindow& window, float near, float far);  // glOrtho

struct CameraMatrices {
  Mat4 view_from_world;
  Mat4 clip_from_view;
  Mat4 clip_from_world;
};
// Checks the camera (finite values, 0 < near < far, 0 < fov < 180, up not parallel) and builds
// its matrices for an image of the given aspect ratio (width / height). With camera.opencv set,
// the OpenCV intrinsics and extrinsics give the matrices (aspect is then width / height of the
// OpenCV image; rendering at another size scales the picture).
Result<CameraMatrices> camera_matrices(const Camera& camera, float aspect);

// Rays through window positions: the inverse of a projection's x and y rows, the one rule by
// which every renderer turns a pixel into a view-space ray (the ray tracers' camera rays, the
// rasterizer's exact AOV depths), so that off-centre principal points, skew and off-centre
// orthographic windows mean the same everywhere. For NDC (x, y): a perspective ray leaves the
// eye (origin 0) along (X, Y, -1); an orthographic ray leaves the plane z = 0 at (X, Y, 0)
// along (0, 0, -1), where clip_from_view maps the point (X, Y, z0) (z0 = -1, resp. 0) to (x, y).
struct ViewRays {
  float inv_p00 = 1, inv_p11 = 1;   // reciprocals of the diagonal
  float p01 = 0, p02 = 0, p03 = 0;  // the x row's skew, centre offset, translation
  float p12 = 0, p13 = 0;           // the y row's
  bool orthographic = false;
};
ViewRays make_view_rays(const Mat4& clip_from_view, bool orthographic);

inline void view_ray(const ViewRays& r, float ndc_x, float ndc_y, Vec3& origin, Vec3& direction) {
  const float z0 = r.orthographic ? 0.0f : -1.0f;
  const float y = (ndc_y - r.p12 * z0 - r.p13) * r.inv_p11;
  const float x = (ndc_x - r.p01 * y - r.p02 * z0 - r.p03) * r.inv_p00;
  if (r.orthographic) {
    origin = {x, y, 0};
    direction = {0, 0, -1};
  } else {
    origin = {0, 0, 0};
    direction = {x, y, -1};
  }
}

}  // namespace candela::scene
