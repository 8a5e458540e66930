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

struct CameraMatrices {
  Mat4 view_from_world;
  Mat4 clip_from_view;
  Mat4 clip_from_world;
};
// Checks the camera (finite values, 0 < near < far, 0 < fov < 180, up not parallel) and builds
// its matrices for an image of the given aspect ratio (width / height).
Result<CameraMatrices> camera_matrices(const Camera& camera, float aspect);

}  // namespace candela::scene
