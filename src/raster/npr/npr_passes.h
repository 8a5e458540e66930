// The non-photorealistic passes of the rasterizer, after the surfaces are resolved and in this
// order (docs/npr.md): hatching replaces the shaded tones (hatching.h), image-space edges are
// painted from the depth and normal planes (image_edges.h), object-space feature lines are drawn
// over both (feature_lines.h). In: the scene, camera, settings and the resolved framebuffer;
// out: its pixels changed and the passes' counts in stats.
#pragma once
#include <cstdint>

#include "core/mat4.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace candela::raster {

// Image-space edges read the view normals: when the caller did not ask for them they are added
// for the frame (the returned bits say which) and dropped after by drop_planes.
uint32_t add_edge_planes(Framebuffer& fb);
void drop_planes(Framebuffer& fb, uint32_t added);

// planes_eye_from_world: the eye of the scene's eye-space clip planes (feature lines are cut by
// the clip planes as the surfaces are).
void npr_passes(const scene::Scene& scene, const scene::CameraMatrices& cam, bool ortho,
                const RasterSettings& settings, const Mat4& planes_eye_from_world, Framebuffer& fb,
                RasterStats& stats);

}  // namespace candela::raster
