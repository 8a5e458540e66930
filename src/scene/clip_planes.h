// Additional clipping planes (glClipPlane): the rules every renderer shares.
// In: the scene's planes and its nodes' planes (scene.h: a x + b y + c z + d >= 0 is kept, in
// world space or in the eye space of the scene's camera). Out: the planes that cut one node's
// mesh, in world space, the scene's first, then the node's, in file order; a plane's kept side
// is the same in every space (planes transform as row vectors: plane_world = plane_eye *
// view_from_world). The rasterizer takes them on to clip space (raster/geometry/clip.h), the ray
// tracers cut each ray's interval by them (trace/clip_interval.h).
#pragma once
#include <optional>
#include <string>

#include "core/result.h"
#include "scene/scene.h"

namespace candela::scene {

struct WorldClipPlanes {
  int count = 0;
  Vec4 plane[kMaxClipPlanes];
};

// What is wrong with one plane, if anything: a coefficient that is not finite, or a zero normal
// (a, b, c), which keeps everything or nothing and has no orientation.
std::optional<std::string> clip_plane_problem(const ClipPlane& p);

// Every plane well formed, nodes named by node_clip_planes existing, and at most kMaxClipPlanes
// cutting any one node's mesh. The message names the plane ("clip_planes[2]: ..." or
// "node 'lid' clip_planes: ...").
Status check_clip_planes(const Scene& scene);

// The world-space planes that cut `node`'s mesh (scene's first). view_from_world is the scene
// camera's; eye-space planes go through it. Assumes check_clip_planes passed (asserts the count).
WorldClipPlanes world_clip_planes(const Scene& scene, NodeId node, const Mat4& view_from_world);

// plane * m as a row vector (double sums, rounded once): a plane given for points p takes the
// points q = m^-1 p, i.e. plane_a = plane_b * b_from_a.
Vec4 plane_times(const Vec4& plane, const Mat4& m);

}  // namespace candela::scene
