// Wireframes: every triangle edge of every drawn instance as a 3D line, clipped against the
// view volume in homogeneous coordinates (line_3d.h: Liang-Barsky or Cohen-Sutherland before the
// divide), rasterized by the sub-pixel line rule. Without a depth test the lines show every edge
// (--wireframe); with one they are tested against the shaded surfaces' depth buffer with a
// small bias, so only the edges of visible faces show (--edges).
// In: scene, camera matrices, framebuffer (with its depth when testing). Out: line pixels
// written into the framebuffer's colour; edges drawn and pixels written counted.
#pragma once
#include "raster/framebuffer.h"
#include "raster/geometry/clip_line.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace candela::raster {

struct WireframeStats {
  size_t edges = 0, pixels = 0;
};

// Window-depth bias of the depth-tested edges: a line on a face's edge interpolates nearly the
// face's own depth, so it wins by this margin against round-off but loses against surfaces
// really in front.
constexpr float kEdgeDepthBias = 2e-5f;

// The scene's additional clip planes cut the lines as they cut the triangles; eye-space ones
// are in the eye space of planes_eye_from_world (null: camera.view_from_world).
WireframeStats draw_wireframe(const scene::Scene& scene, const scene::CameraMatrices& camera,
                              Framebuffer& fb, bool depth_test, Color color,
                              LineClip clip = LineClip::LiangBarsky,
                              const Mat4* planes_eye_from_world = nullptr);

}  // namespace candela::raster
