// Primary rays from the scene's camera, the same camera model the rasterizer projects with
// (scene::camera_matrices, inverted by scene::view_ray, the one rule for both): in a window
// position (x right, y up, pixel (i, j)'s centre at (i + 1/2, j + 1/2), row 0 at the bottom),
// out a world-space ray whose points project to that window position, whatever the principal
// point, skew or orthographic window. Perspective rays leave the eye; orthographic rays leave the
// plane through the eye, parallel to the view direction. Rays are not clipped by near and far:
// those planes only set the rasterizer's depth range (docs/cameras.md), so t is the distance
// from the eye (perspective) or from the eye's plane (orthographic).
#pragma once
#include "core/mat4.h"
#include "core/result.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "trace/ray.h"

namespace candela::trace {

struct CameraRays {
  Mat4 world_from_view;
  Mat4 view_from_world;
  scene::ViewRays rays;
  bool orthographic = false;
  float width = 1, height = 1;
};

// Errors are those of scene::camera_matrices (bad camera or aspect).
Result<CameraRays> make_camera_rays(const scene::Camera& camera, int width, int height);

// The ray through window position (wx, wy); d is unit length, t_max infinite.
Ray camera_ray(const CameraRays& c, float wx, float wy);

}  // namespace candela::trace
