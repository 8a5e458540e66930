// Stage 1's share of the additional clipping planes: one draw's planes from world space to clip
// space, where the clipper (clip.h) cuts by them exactly as by the frustum's.
// In: the world-space planes of the draw's node (scene/clip_planes.h) and the camera's
// clip_from_world. Out: plane_clip = plane_world * world_from_clip: for p_clip = M p_world,
// plane_world . p_world = (plane_world M^-1) . p_clip, so the plane goes through the inverse
// (the transpose of the inverse transpose, as normals do) and the kept side stays the same.
#pragma once
#include "core/mat4.h"
#include "raster/geometry/clip.h"
#include "scene/clip_planes.h"

namespace candela::raster {

static_assert(kMaxUserClipPlanes == scene::kMaxClipPlanes);

// world_from_clip: the inverse of the camera's clip_from_world (invertible for any valid camera).
UserClipPlanes clip_space_planes(const scene::WorldClipPlanes& world, const Mat4& world_from_clip);

}  // namespace candela::raster
