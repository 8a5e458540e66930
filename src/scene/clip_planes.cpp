// Clip-plane checks and the world-space planes of a node (see clip_planes.h).
#include "scene/clip_planes.h"

#include <cassert>
#include <cmath>

namespace candela::scene {

std::optional<std::string> clip_plane_problem(const ClipPlane& p) {
  const Vec4& v = p.plane;
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w))
    return "plane coefficients must be finite";
  if (v.x == 0 && v.y == 0 && v.z == 0) return "plane normal (a, b, c) must not be zero";
  return std::nullopt;
}

Status check_clip_planes(const Scene& scene) {
  if (scene.clip_planes.size() > size_t(kMaxClipPlanes))
    return Error{"", 0,
                 "clip_planes: " + std::to_string(scene.clip_planes.size()) + " planes, at most " +
                     std::to_string(kMaxClipPlanes)};
  for (size_t i = 0; i < scene.clip_planes.size(); ++i)
    if (const auto problem = clip_plane_problem(scene.clip_planes[i]))
      return Error{"", 0, "clip_planes[" + std::to_string(i) + "]: " + *problem};
  std::vector<int> per_node(scene.nodes.size(), int(scene.clip_planes.size()));
  for (const NodeClipPlane& n : scene.node_clip_planes) {
    if (n.node >= scene.nodes.size())
      return Error{"", 0, "clip plane of node " + std::to_string(n.node) + ": no such node"};
    const std::string where = "node '" + scene.nodes[n.node].name + "' clip_planes: ";
    if (const auto problem = clip_plane_problem(n.plane)) return Error{"", 0, where + *problem};
    if (++per_node[n.node] > kMaxClipPlanes)
      return Error{"", 0,
                   where + "more than " + std::to_string(kMaxClipPlanes) +
                       " planes with the scene's " + std::to_string(scene.clip_planes.size())};
  }
  return {};
}

Vec4 plane_times(const Vec4& plane, const Mat4& m) {
  double r[4];
  for (int j = 0; j < 4; ++j)
    r[j] = double{plane.x} * m.m[0][j] + double{plane.y} * m.m[1][j] + double{plane.z} * m.m[2][j] +
           double{plane.w} * m.m[3][j];
  return {float(r[0]), float(r[1]), float(r[2]), float(r[3])};
}

WorldClipPlanes world_clip_planes(const Scene& scene, NodeId node, const Mat4& view_from_world) {
  WorldClipPlanes out;
  const auto add = [&](const ClipPlane& p) {
    assert(out.count < kMaxClipPlanes);
    if (out.count == kMaxClipPlanes) return;
    out.plane[out.count++] =
        p.space == ClipSpace::Eye ? plane_times(p.plane, view_from_world) : p.plane;
  };
  for (const ClipPlane& p : scene.clip_planes) add(p);
  for (const NodeClipPlane& n : scene.node_clip_planes)
    if (n.node == node) add(n.plane);
  return out;
}

}  // namespace candela::scene
