// Scene-graph flattening: nodes in, instances (mesh, material, world_from_object) out.
// Matrix-stack semantics of the lecture notes: entering a node pushes parent * local, leaving it
// pops. An explicit stack replaces recursion, so a 10,000-level hierarchy cannot overflow.
// count_instances counts the same expansion in one post-order pass (a node's count is its own
// mesh plus its children's counts), so that flatten can skip subtrees without meshes and stop at
// kMaxInstances, and a loader can refuse a graph whose expansion explodes before anyone walks it.
#include <algorithm>

#include "scene/scene.h"

namespace candela::scene {
namespace {

struct NodeCount {
  uint64_t instances = 0, triangles = 0;
};

// Per-node counts (post-order, iterative), and whether an edge led back into the current path.
std::vector<NodeCount> node_counts(const Scene& scene, bool& cyclic) {
  const size_t n = scene.nodes.size();
  std::vector<NodeCount> count(n);
  std::vector<uint8_t> state(n, 0);  // 0 unseen, 1 on the current path, 2 counted
  struct Frame {
    NodeId node;
    size_t next_child;
  };
  std::vector<Frame> stack;
  const auto enter = [&](NodeId id) {
    const Node& node = scene.nodes[id];
    state[id] = 1;
    if (node.mesh != kNone && node.mesh < scene.meshes.size())
      count[id] = {1, scene.meshes[node.mesh].triangle_count()};
    stack.push_back({id, 0});
  };
  cyclic = false;
  for (NodeId root : scene.roots) {
    if (root >= n || state[root] != 0) continue;
    enter(root);
    while (!stack.empty()) {
      Frame& top = stack.back();
      const Node& node = scene.nodes[top.node];
      if (top.next_child < node.children.size()) {
        const NodeId child = node.children[top.next_child++];
        if (child >= n) continue;
        if (state[child] == 1) {
          cyclic = true;  // cut, as flatten cuts it
        } else if (state[child] == 0) {
          enter(child);
        } else {
          NodeCount& c = count[top.node];
          c.instances = saturating_add(c.instances, count[child].instances);
          c.triangles = saturating_add(c.triangles, count[child].triangles);
        }
        continue;
      }
      const NodeId done = top.node;
      state[done] = 2;
      stack.pop_back();
      if (!stack.empty()) {
        NodeCount& parent = count[stack.back().node];
        parent.instances = saturating_add(parent.instances, count[done].instances);
        parent.triangles = saturating_add(parent.triangles, count[done].triangles);
      }
    }
  }
  return count;
}

}  // namespace

Bounds3 mesh_bounds(const Mesh& mesh) {
  Bounds3 b;
  for (const Vec3& p : mesh.positions)
    if (is_finite(p)) b.extend(p);
  return b;
}

GraphCounts count_instances(const Scene& scene) {
  GraphCounts out;
  const std::vector<NodeCount> count = node_counts(scene, out.cyclic);
  for (NodeId root : scene.roots) {
    if (root >= scene.nodes.size()) continue;
    out.instances = saturating_add(out.instances, count[root].instances);
    out.triangles = saturating_add(out.triangles, count[root].triangles);
  }
  return out;
}

FlattenResult flatten(const Scene& scene) {
  FlattenResult out;
  bool cyclic = false;
  const std::vector<NodeCount> count = node_counts(scene, cyclic);
  uint64_t total = 0;
  for (NodeId root : scene.roots)
    if (root < scene.nodes.size()) total = saturating_add(total, count[root].instances);
  // Without cycles the counts are exact, so a subtree counted empty holds no mesh on any path.
  // With cycles they may not be; the walk then visits at most kMaxVisits nodes.
  constexpr size_t kMaxVisits = 16 * kMaxInstances;
  size_t visits = 0;
  struct Frame {
    NodeId node;
    Mat4 world_from_node;
    size_t next_child;
  };
  std::vector<Frame> stack;
  std::vector<uint8_t> on_path(scene.nodes.size(), 0);
  bool full = false;

  const auto enter = [&](NodeId id, const Mat4& parent) {
    if (id >= scene.nodes.size() || on_path[id]) {
      ++out.edges_cut;
      return;
    }
    if (!cyclic && count[id].instances == 0) return;
    if (out.instances.size() >= kMaxInstances || (cyclic && ++visits > kMaxVisits)) {
      full = true;
      return;
    }
    const Node& n = scene.nodes[id];
    Mat4 world = parent * n.local;
    if (n.mesh != kNone && n.mesh < scene.meshes.size()) {
      const MaterialId mat = n.material < scene.materials.size() ? n.material : 0;
      out.instances.push_back({id, n.mesh, mat, world});
    }
    on_path[id] = 1;
    stack.push_back({id, world, 0});
  };

  for (NodeId root : scene.roots) {
    enter(root, Mat4::identity());
    while (!stack.empty() && !full) {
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
    if (full) break;
  }
  if (full && total > out.instances.size())
    out.instances_dropped =
        static_cast<size_t>(std::min<uint64_t>(total - out.instances.size(), uint64_t(SIZE_MAX)));
  return out;
}

}  // namespace candela::scene
