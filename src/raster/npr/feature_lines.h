// Stage after the surfaces: the feature edges of every drawn instance (feature_edges.h) as 3D
// lines, clipped in homogeneous space and rasterized like the wireframe (line_3d.h), depth
// tested against the shaded surfaces. A line lies on its own faces, so it would lose the depth
// test to them about half the time: it is drawn nearer by an offset in window depth, as
// glPolygonOffset(factor, units) offsets polygons:
//   offset = min(kLineOffsetMax, kLineOffsetUnits + (width / 2 + 1) * slope),
// slope the larger window-depth change per pixel, |dz/dx| + |dz/dy|, of its adjacent faces.
// A face seen edge-on (a silhouette's) has a steep slope and so a large offset, but only there;
// surfaces really in front stay in front. Lines wider than one pixel stamp a width x width
// square at every pixel of the one-pixel line, each tested alone.
// Lines are cut by the scene's and nodes' additional clipping planes as the surfaces are
// (eye-space planes in planes_eye_from_world's eye, the scene camera's; null: the drawn one's).
// In: scene, camera matrices, settings (width, crease angle, colour, front-face winding), the
// framebuffer with the surfaces' depth. Out: line pixels in its colour; counts.
#pragma once
#include "raster/framebuffer.h"
#include "raster/geometry/clip_line.h"
#include "raster/geometry/cull.h"
#include "raster/npr/npr_settings.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace candela::raster::npr {

// Window-depth offset of a line over its faces: a constant floor against round-off (the
// wireframe's kEdgeDepthBias) and a ceiling, so that a face seen exactly edge-on cannot pull
// its lines through the surfaces in front of it.
constexpr float kLineOffsetUnits = 2e-5f;
constexpr float kLineOffsetMax = 1e-3f;

struct FeatureLineStats {
  size_t silhouettes = 0, creases = 0, boundaries = 0, pixels = 0;
};

FeatureLineStats draw_feature_lines(const scene::Scene& scene, const scene::CameraMatrices& camera,
                                    bool orthographic, FrontFace front_face,
                                    const NprSettings& settings, LineClip clip, Framebuffer& fb,
                                    const Mat4* planes_eye_from_world = nullptr);

}  // namespace candela::raster::npr
