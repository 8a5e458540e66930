// The scene file's "clip_planes", at the top level (cutting every mesh) and in a node (cutting
// the meshes of the node's subtree, a model file's included): an array of at most 8 objects
// {"plane": [a, b, c, d], "space": "world" | "eye"}, keeping a x + b y + c z + d >= 0
// (docs/scene-format.md). In the scene model a node's planes are listed for every node of its
// subtree that the planes reach (scene.h NodeClipPlane), so renderers look at one node only.
#include <algorithm>
#include <string>
#include <vector>

#include "io/scene_json.h"
#include "scene/clip_planes.h"

namespace candela::io::scene_json {

Result<std::vector<scene::ClipPlane>> parse_clip_planes(Context& c, const Json& j,
                                                        const std::string& path) {
  if (!j.is_array()) return fail(path, std::string("expected an array, got ") + type_name(j));
  if (j.size() > size_t(scene::kMaxClipPlanes))
    return fail(path, std::to_string(j.size()) + " planes, at most " +
                          std::to_string(scene::kMaxClipPlanes));
  std::vector<scene::ClipPlane> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    CANDELA_TRY(const Json* o, object_at(j[i], p));
    c.check_keys(*o, p, {"plane", "space"});
    const Json* plane = member(*o, "plane");
    const std::string pp = join(p, "plane");
    if (!plane) return fail(p, "missing \"plane\": [a, b, c, d]");
    if (!plane->is_array() || plane->size() != 4)
      return fail(pp, "expected 4 numbers [a, b, c, d] (a x + b y + c z + d >= 0 is kept)");
    scene::ClipPlane cp;
    float v[4];
    for (int k = 0; k < 4; ++k) {
      CANDELA_TRY(v[k], number((*plane)[size_t(k)], pp + "[" + std::to_string(k) + "]"));
    }
    cp.plane = {v[0], v[1], v[2], v[3]};
    if (const auto problem = scene::clip_plane_problem(cp)) return fail(pp, *problem);
    if (const Json* s = member(*o, "space")) {
      CANDELA_TRY(const std::string space, string_value(*s, join(p, "space")));
      if (space == "world")
        cp.space = scene::ClipSpace::World;
      else if (space == "eye")
        cp.space = scene::ClipSpace::Eye;
      else
        return fail(join(p, "space"), "expected \"world\" or \"eye\", got \"" + space + "\"");
    }
    out.push_back(cp);
  }
  return out;
}

Status spread_node_clip_planes(Context& c) {
  scene::Scene& s = c.scene;
  if (s.node_clip_planes.empty()) return {};
  std::vector<std::vector<scene::ClipPlane>> own(s.nodes.size()), got(s.nodes.size());
  for (const scene::NodeClipPlane& n : s.node_clip_planes) own[n.node].push_back(n.plane);
  // Each node's planes go to every node of its subtree once (a visited mark cuts cycles and
  // shared children); a node below two cutting nodes gets the planes of both.
  std::vector<uint8_t> seen(s.nodes.size());
  std::vector<scene::NodeId> stack;
  for (size_t top = 0; top < s.nodes.size(); ++top) {
    if (own[top].empty()) continue;
    std::fill(seen.begin(), seen.end(), 0);
    stack.assign(1, scene::NodeId(top));
    while (!stack.empty()) {
      const scene::NodeId n = stack.back();
      stack.pop_back();
      if (n >= s.nodes.size() || seen[n]) continue;
      seen[n] = 1;
      got[n].insert(got[n].end(), own[top].begin(), own[top].end());
      if (got[n].size() + s.clip_planes.size() > size_t(scene::kMaxClipPlanes))
        return fail("nodes", "node '" + s.nodes[n].name + "': its and its parents' " +
                                 std::to_string(got[n].size()) + " clip_planes and the scene's " +
                                 std::to_string(s.clip_planes.size()) + " make more than " +
                                 std::to_string(scene::kMaxClipPlanes));
      for (scene::NodeId child : s.nodes[n].children) stack.push_back(child);
    }
  }
  s.node_clip_planes.clear();
  for (size_t n = 0; n < s.nodes.size(); ++n)
    for (const scene::ClipPlane& p : got[n]) s.node_clip_planes.push_back({scene::NodeId(n), p});
  return {};
}

}  // namespace candela::io::scene_json
