// The scene file's "nodes": the node tree in, scene.nodes and scene.roots out. A node's
// transform is `matrix` alone, else translate * rotate * scale. A node's "mesh" file (OBJ or
// glTF) hangs under it as a child. The tree is walked with an explicit stack, and node paths are
// rebuilt from parent links only when an error is reported, so nesting depth costs neither call
// stack nor quadratic time. nlohmann 3.11 parses and destroys values iteratively too; nothing here
// copies, compares or dumps a whole subtree (those would recurse).
#include <cctype>
#include <filesystem>

#include "io/gltf.h"
#include "io/obj.h"
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

Result<Mat4> parse_transform(const Json& j, const std::string& path) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  const Json* matrix = member(*o, "matrix");
  const Json* rot = member(*o, "rotate");
  const Json* euler = member(*o, "rotate_euler");
  if (matrix) {
    if (o->size() != 1)
      return fail(path, "\"matrix\" cannot be combined with translate, rotate or scale");
    const std::string mp = join(path, "matrix");
    if (!matrix->is_array() || matrix->size() != 16)
      return fail(mp, "expected 16 numbers (row-major)");
    Mat4 m;
    for (size_t i = 0; i < 16; ++i) {
      if (!(*matrix)[i].is_number()) return fail(mp, "expected 16 numbers (row-major)");
      CANDELA_TRY(m.m[i / 4][i % 4], number((*matrix)[i], mp + "[" + std::to_string(i) + "]"));
    }
    return m;
  }
  if (rot && euler) return fail(path, "give either \"rotate\" or \"rotate_euler\", not both");
  Vec3 t;
  CANDELA_CHECK(read_key(*o, path, "translate", t, vec3));
  Mat4 r;
  if (rot) {
    const std::string rp = join(path, "rotate");
    CANDELA_TRY(const Json* ro, object_at(*rot, rp));
    const Json* axis = member(*ro, "axis");
    const Json* angle = member(*ro, "angle");
    if (!axis || !angle || ro->size() != 2)
      return fail(rp, "expected {\"axis\": [x, y, z], \"angle\": degrees}");
    CANDELA_TRY(const Vec3 a, nonzero_vec3(*axis, join(rp, "axis")));
    CANDELA_TRY(const float deg, number(*angle, join(rp, "angle")));
    r = rotate_axis_angle(a, deg);
  } else if (euler) {
    CANDELA_TRY(const Vec3 e, vec3(*euler, join(path, "rotate_euler")));
    r = rotate_euler_xyz(e);
  }
  Vec3 s{1, 1, 1};
  if (const Json* sc = member(*o, "scale")) {
    const std::string sp = join(path, "scale");
    if (sc->is_number()) {
      CANDELA_TRY(const float k, number(*sc, sp));
      s = {k, k, k};
    } else if (sc->is_array()) {
      CANDELA_TRY(s, vec3(*sc, sp));
    } else {
      return fail(sp, "expected a number or 3 numbers");
    }
  }
  for (auto it = o->begin(); it != o->end(); ++it)
    if (it.key() != "translate" && it.key() != "rotate" && it.key() != "rotate_euler" &&
        it.key() != "scale")
      return fail(join(path, it.key()),
                  "unknown transform key (translate, rotate, rotate_euler, scale, matrix)");
  return translate(t) * r * scale(s);
}

// Fills node `id` from JSON object `j`. Messages are relative to the node ("transform.scale:
// ..."); the caller prefixes the node's path. Children are returned for the caller's stack.
// Messages about the node itself start with ": ".
Result<const Json*> parse_node(Context& c, const Json& j, NodeId id) {
  if (!j.is_object()) return fail("", std::string("expected an object, got ") + type_name(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k != "name" && k != "transform" && k != "shape" && k != "mesh" && k != "material" &&
        k != "children" && k != "clip_planes")
      c.warn(k + ": unknown key ignored");
  }
  scene::Node node;
  if (const Json* n = member(j, "name")) {
    CANDELA_TRY(node.name, string_value(*n, "name"));
  }
  if (const Json* t = member(j, "transform")) {
    CANDELA_TRY(node.local, parse_transform(*t, "transform"));
  }
  if (const Json* m = member(j, "material")) {
    CANDELA_TRY(const std::string name, string_value(*m, "material"));
    if (name == "default") {
      node.material = 0;
    } else {
      const auto it = c.material_ids.find(name);
      if (it == c.material_ids.end()) return fail("material", "unknown material \"" + name + "\"");
      node.material = it->second;
    }
  }
  if (const Json* planes = member(j, "clip_planes")) {
    CANDELA_TRY(const std::vector<scene::ClipPlane> cut,
                parse_clip_planes(c, *planes, "clip_planes"));
    for (const scene::ClipPlane& p : cut) c.scene.node_clip_planes.push_back({id, p});
  }
  const Json* shape = member(j, "shape");
  const Json* mesh = member(j, "mesh");
  if (shape && mesh) return fail("", "give either \"shape\" or \"mesh\", not both");
  if (shape) {
    CANDELA_TRY(node.mesh, parse_shape(c, *shape, "shape"));
  }
  if (mesh) {
    CANDELA_TRY(const std::string name, string_value(*mesh, "mesh"));
    CANDELA_TRY(const std::string file, resolve(c, name, "mesh"));
    // The model's meshes hang under a child node, so this node's transform applies to them. A
    // file named again (with the same material) is instanced, not loaded again.
    const auto key = std::make_pair(file, node.material);
    auto it = c.model_files.find(key);
    if (it == c.model_files.end()) {
      std::string ext = std::filesystem::path(file).extension().string();
      for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
      auto child = ext == ".gltf" || ext == ".glb"
                       ? add_gltf(c.scene, file, node.material, *c.options, c.stats, c.budget)
                       : add_obj(c.scene, file, node.material, *c.options, c.stats, c.budget);
      if (!child) {
        Error e = child.error();
        e.message = "mesh: " + e.to_string();
        e.file.clear();
        e.line = 0;
        return e;
      }
      it = c.model_files.emplace(key, *child).first;
    }
    node.children.push_back(it->second);
  }
  if (!shape && !mesh && node.material != scene::kNone)
    c.warn("material: has no effect on a node without a shape or mesh");
  const Json* children = member(j, "children");
  if (children && !children->is_array())
    return fail("children", std::string("expected an array, got ") + type_name(*children));
  c.scene.nodes[id] = std::move(node);
  return children;
}

Status parse_nodes(Context& c, const Json& j) {
  if (!j.is_array()) return fail("nodes", std::string("expected an array, got ") + type_name(j));
  // Every node's frame: where it sits under its parent, for rebuilding its path on demand.
  struct Frame {
    uint32_t parent_frame;  // kNone for a root
    uint32_t index;         // position in the parent's array
  };
  std::vector<Frame> frames;
  struct Pending {
    const Json* json;
    NodeId parent;  // kNone for a root
    uint32_t frame;
  };
  std::vector<Pending> stack;
  const auto path_of = [&](uint32_t f) {
    std::vector<uint32_t> chain;
    for (; f != scene::kNone; f = frames[f].parent_frame) chain.push_back(f);
    std::string p = "nodes[" + std::to_string(frames[chain.back()].index) + "]";
    constexpr size_t kShown = 4;  // deep paths keep their first and last levels
    for (size_t k = chain.size() - 1; k-- > 0;) {
      const size_t depth = chain.size() - 1 - k;
      if (chain.size() > 2 * kShown + 1 && depth == kShown + 1)
        p += ".(" + std::to_string(chain.size() - 2 * kShown - 1) + " more levels)";
      if (chain.size() > 2 * kShown + 1 && depth > kShown && k >= kShown) continue;
      p += ".children[" + std::to_string(frames[chain[k]].index) + "]";
    }
    return p;
  };
  const auto push_children = [&](const Json& arr, NodeId parent, uint32_t parent_frame) {
    for (size_t i = arr.size(); i-- > 0;) {
      frames.push_back({parent_frame, static_cast<uint32_t>(i)});
      stack.push_back({&arr[i], parent, static_cast<uint32_t>(frames.size() - 1)});
    }
  };
  push_children(j, scene::kNone, scene::kNone);
  while (!stack.empty()) {
    if (c.scene.nodes.size() % 65536 == 0)
      CANDELA_CHECK(report_progress(*c.options, c.source, "scene nodes", c.scene.nodes.size(),
                                    c.scene.nodes.size() + stack.size()));
    const Pending p = stack.back();
    stack.pop_back();
    const NodeId id = static_cast<NodeId>(c.scene.nodes.size());
    c.scene.nodes.emplace_back();
    if (p.parent == scene::kNone)
      c.scene.roots.push_back(id);
    else
      c.scene.nodes[p.parent].children.push_back(id);
    c.node_path = [&] { return path_of(p.frame); };
    auto children = parse_node(c, *p.json, id);
    c.node_path = nullptr;
    if (!children) {
      Error e = children.error();
      e.message = path_of(p.frame) + (e.message.starts_with(": ") ? "" : ".") + e.message;
      return e;
    }
    if (*children) push_children(**children, id, p.frame);
  }
  return {};
}

}  // namespace candela::io::scene_json
