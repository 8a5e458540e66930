// Scene-graph flattening: nodes in, instances (mesh, material, world_from_object) out.
// Matrix-stack semantics of the lecture notes: entering a node pushes parent * local, leaving it
// pops. An explicit stack replaces recursion, so a 10,000-level hierarchy cannot overflow.
#include <algorithm>

#include "scene/scene.h"

namespace candela::scene {

Bounds3 mesh_bounds(const Mesh& mesh) {
  Bounds3 b;
  for (const Vec3& p : mesh.positions)
    if (is_finite(p)) b.extend(p);
  return b;
}

FlattenResult flatten(const Scene& scene) {
  FlattenResult out;
  struct Frame {
    NodeId node;
    Mat4 world_from_node;
    size_t next_child;
  };
  std::vector<Frame> stack;
  std::vector<uint8_t> on_path(scene.nodes.size(), 0);

  const auto enter = [&](NodeId id, const Mat4& parent) {
    if (id >= scene.nodes.size() || on_path[id]) {
      ++out.edges_cut;
      return;
    }
    const Node& n = scene.nodes[id];
    Mat4 world = parent * n.local;
    if (n.mesh != kNone && n.mesh < scene.meshes.size()) {
      if (out.instances.size() < kMaxInstances) {
        const MaterialId mat = n.material < scene.materials.size() ? n.material : 0;
        out.instances.push_back({id, n.mesh, mat, world});
      } else {
        ++out.instances_dropped;
      }
    }
    on_path[id] = 1;
    stack.push_back({id, world, 0});
  };

  for (NodeId root : scene.roots) {
    enter(root, Mat4::identity());
    while (!stack.empty()) {
      Frame& top = stack.back();
      const Node& n = scene.nodes[top.node];
      if (top.next_child < n.children.size()) {
        const NodeId child = n.children[top.next_child++];
        const Mat4 parent = top.world_from_node;  // copy: enter() may reallocate the stack
        enter(child, parent);
      } else {
        on_path[top.node] = 0;
        stack.pop_back();
      }
    }
  }
  return out;
}

}  // namespace candela::scene
