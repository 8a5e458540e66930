// Primary rays from the scene's camera, the same camera model the rasterizer projects with
// (scene::camera_matrices): in a window position (x right, y up, pixel (i, j)'s centre at
// (i + 1/2, j + 1/2), row 0 at the bottom), out a world-space ray whose points project to that
// window position. The ray starts on the near plane and ends on the far plane, so exactly what
// the rasterizer's clipper keeps is visible. Perspective rays leave the eye; orthographic rays
// are parallel to the view direction.
#pragma once
#include "core/mat4.h"
#include "core/result.h"
#include "scene/scene.h"
#include "trace/ray.h"

namespace candela::trace {

struct CameraRays {
  Mat4 world_from_view;
  float x_scale = 1, y_scale = 1;  // 1 / P[0][0], 1 / P[1][1] of the projection matrix
  float near = 0.1f, far = 100;
  bool orthographic = false;
  float width = 1, height = 1;
};

// Errors are those of scene::camera_matrices (bad camera or aspect).
Result<CameraRays> make_camera_rays(const scene::Camera& camera, int width, int height);

// The ray through window position (wx, wy); d is unit length, t_max reaches the far plane.
Ray camera_ray(const CameraRays& c, float wx, float wy);

}  // namespace candela::trace
