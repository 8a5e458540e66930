// glTF 2.0 files in, the scene model out: the file's default scene (or, without scenes, every
// node that is no one's child) under one node named after the file. The model comes parsed and
// checked from gltf_model.cpp; here:
// 1. Materials (gltf_material.cpp), primitives (gltf_mesh.cpp, one scene Mesh per primitive,
//    converted once per glTF mesh and shared by the nodes that instance it), nodes (matrix, or
//    T * R * S; a node with one primitive draws it, with several gets one child per primitive).
// 2. Cameras and KHR_lights_punctual placed by their node's world matrix (first path from the
//    roots; cycles are cut): a camera looks down its node's -z with +y up; a light shines down
//    -z. Perspective yfov -> fov_y, znear/zfar -> near/far (no zfar: twice the distance to the
//    far side of the scene's bounds); orthographic ymag -> ortho_height = 2 ymag; aspectRatio
//    (or xmag / ymag) sets the image height for the default width. Light intensities are used
//    as given (candela or lux taken as our unit intensity), point and spot lights fall off as
//    1 / d^2, cone angles are half-angles as in our SpotLight.
#include "io/gltf.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/fixed.h"
#include "io/gltf_material.h"
#include "io/gltf_mesh.h"
#include "io/gltf_model.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;
using namespace gltf_detail;

Mat4 node_matrix(const tinygltf::Node& n, bool& bad) {
  Mat4 m;
  if (n.matrix.size() == 16) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.m[r][c] = static_cast<float>(n.matrix[size_t(c * 4 + r)]);
  } else {
    Vec3 t{0, 0, 0}, s{1, 1, 1};
    double q[4] = {0, 0, 0, 1};
    if (n.translation.size() == 3)
      t = {float(n.translation[0]), float(n.translation[1]), float(n.translation[2])};
    if (n.scale.size() == 3) s = {float(n.scale[0]), float(n.scale[1]), float(n.scale[2])};
    if (n.rotation.size() == 4) std::copy(n.rotation.begin(), n.rotation.end(), q);
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len > 0 && std::isfinite(len))
      for (double& v : q) v /= len;
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m.m[i][j] = static_cast<float>(r[i][j]) * s[j];
      m.m[i][3] = t[i];
    }
  }
  bad = false;
  for (auto& row : m.m)
    for (float v : row) bad |= !std::isfinite(v);
  if (bad) m = Mat4::identity();
  return m;
}

// What a file adds, with the glTF node of each scene node for cameras and lights.
struct Added {
  scene::NodeId root = scene::kNone;
  std::vector<scene::NodeId> node_of;  // glTF node -> scene node
  std::vector<int> roots;              // glTF root nodes
};

Result<Added> build(scene::Scene& scene, const tinygltf::Model& model, const std::string& path,
                    scene::MaterialId material_override, LoadStats& stats) {
  if (scene.materials.empty()) scene.materials.push_back(scene::Material{});
  Added added;
  // Materials.
  MaterialContext ctx{model, scene, stats, path, {}};
  std::vector<scene::MaterialId> material_of(model.materials.size(), material_override);
  if (material_override == scene::kNone)
    for (size_t i = 0; i < model.materials.size(); ++i) {
      scene.materials.push_back(convert_material(ctx, model.materials[i]));
      material_of[i] = static_cast<scene::MaterialId>(scene.materials.size() - 1);
    }
  // Meshes: one scene Mesh per primitive.
  PrimitiveCounts counts;
  std::vector<std::vector<std::pair<scene::MeshId, scene::MaterialId>>> prims(model.meshes.size());
  for (size_t mi = 0; mi < model.meshes.size(); ++mi) {
    const tinygltf::Mesh& gm = model.meshes[mi];
    for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const std::string what =
          "meshes[" + std::to_string(mi) + "].primitives[" + std::to_string(pi) + "]";
      auto mesh = convert_primitive(model, gm.primitives[pi], what, stats, counts);
      if (!mesh) return Error{path, 0, mesh.error().message};
      if (!mesh->has_value()) continue;
      scene::Mesh m = std::move(**mesh);
      m.name = gm.name.empty() ? std::string("mesh").append(std::to_string(mi)) : gm.name;
      if (gm.primitives.size() > 1) m.name.append("/").append(std::to_string(pi));
      stats.meshes_loaded += 1;
      stats.triangles_loaded += m.triangle_count();
      scene.meshes.push_back(std::move(m));
      const int mat = gm.primitives[pi].material;
      scene::MaterialId sm = material_override;
      if (mat >= 0 && static_cast<size_t>(mat) < material_of.size())
        sm = material_of[size_t(mat)];
      else if (mat >= 0)
        return Error{path, 0, what + ": material " + std::to_string(mat) + " does not exist"};
      prims[mi].push_back({static_cast<scene::MeshId>(scene.meshes.size() - 1), sm});
    }
  }
  const auto warn_count = [&](size_t n, const std::string& text) {
    if (n) stats.warnings.push_back(path + ": " + std::to_string(n) + " " + text);
  };
  warn_count(counts.lines_points, "point or line primitives skipped (not drawn yet)");
  warn_count(counts.no_position, "primitives without POSITION skipped");
  warn_count(counts.morph_targets, "primitives with morph targets drawn without them");
  warn_count(counts.non_finite,
             "primitives with non-finite positions (those triangles are dropped)");
  if (!model.skins.empty()) stats.warnings.push_back(path + ": skins are ignored");
  if (!model.animations.empty()) stats.warnings.push_back(path + ": animations are ignored");

  // Nodes.
  const std::string stem = fs::path(path).stem().string();
  added.root = static_cast<scene::NodeId>(scene.nodes.size());
  scene.nodes.push_back(scene::Node{stem, Mat4::identity(), scene::kNone, scene::kNone, {}});
  const auto first = static_cast<scene::NodeId>(scene.nodes.size());
  added.node_of.resize(model.nodes.size());
  size_t bad_matrices = 0, bad_children = 0;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    added.node_of[i] = first + static_cast<scene::NodeId>(i);
    bool bad = false;
    const Mat4 local = node_matrix(model.nodes[i], bad);
    bad_matrices += bad;
    scene.nodes.push_back(scene::Node{
        model.nodes[i].name.empty() ? stem + "/node" + std::to_string(i) : model.nodes[i].name,
        local,
        scene::kNone,
        scene::kNone,
        {}});
  }
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& gn = model.nodes[i];
    for (int c : gn.children) {
      if (c < 0 || static_cast<size_t>(c) >= model.nodes.size()) {
        ++bad_children;
        continue;
      }
      scene.nodes[first + i].children.push_back(added.node_of[size_t(c)]);
    }
    if (gn.mesh >= 0 && static_cast<size_t>(gn.mesh) >= model.meshes.size())
      return Error{
          path, 0,
          "nodes[" + std::to_string(i) + "]: mesh " + std::to_string(gn.mesh) + " does not exist"};
    if (gn.mesh < 0) continue;
    const auto& p = prims[size_t(gn.mesh)];
    if (p.size() == 1) {
      scene.nodes[first + i].mesh = p[0].first;
      scene.nodes[first + i].material = p[0].second;
    } else {
      for (const auto& [mesh, mat] : p) {
        const auto child = static_cast<scene::NodeId>(scene.nodes.size());
        scene.nodes.push_back(
            scene::Node{scene.meshes[mesh].name, Mat4::identity(), mesh, mat, {}});
        scene.nodes[first + i].children.push_back(child);
      }
    }
  }
  warn_count(bad_matrices, "nodes with non-finite transforms (identity used)");
  warn_count(bad_children, "references to child nodes that do not exist ignored");
  // Roots: the default scene's nodes, or every node that is no one's child.
  if (!model.scenes.empty()) {
    int si = model.defaultScene;
    if (si < 0 || static_cast<size_t>(si) >= model.scenes.size()) si = 0;
    for (int n : model.scenes[size_t(si)].nodes)
      if (n >= 0 && static_cast<size_t>(n) < model.nodes.size()) added.roots.push_back(n);
  } else {
    std::vector<bool> child(model.nodes.size(), false);
    for (const tinygltf::Node& gn : model.nodes)
      for (int c : gn.children)
        if (c >= 0 && static_cast<size_t>(c) < child.size()) child[size_t(c)] = true;
    for (size_t i = 0; i < child.size(); ++i)
      if (!child[i]) added.roots.push_back(int(i));
  }
  for (int r : added.roots) scene.nodes[added.root].children.push_back(added.node_of[size_t(r)]);
  return added;
}

// World matrices of the glTF nodes reachable from the roots (first path; cycles cut).
std::vector<std::optional<Mat4>> world_matrices(const scene::Scene& scene, const Added& added) {
  std::vector<std::optional<Mat4>> world(added.node_of.size());
  std::vector<std::pair<int, Mat4>> stack;
  for (auto it = added.roots.rbegin(); it != added.roots.rend(); ++it)
    stack.push_back({*it, Mat4::identity()});
  const scene::NodeId first = added.node_of.empty() ? 0 : added.node_of[0];
  while (!stack.empty()) {
    auto [n, parent] = stack.back();
    stack.pop_back();
    if (world[size_t(n)]) continue;
    const scene::Node& node = scene.nodes[added.node_of[size_t(n)]];
    const Mat4 w = parent * node.local;
    world[size_t(n)] = w;
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
      if (*c >= first && *c < first + added.node_of.size()) stack.push_back({int(*c - first), w});
  }
  return world;
}

// The camera chosen by options.camera (by name or index; "": the first a node uses), placed by
// its node; nullopt when the file has none (or its node's transform is degenerate). Sets the
// image height from the camera's aspect ratio.
Result<std::optional<scene::Camera>> place_camera(scene::Scene& scene, const tinygltf::Model& model,
                                                  const std::vector<std::optional<Mat4>>& world,
                                                  const std::string& path,
                                                  const LoadOptions& options, LoadStats& stats) {
  int wanted = -1;
  if (!options.camera.empty()) {
    const bool numeric = std::all_of(options.camera.begin(), options.camera.end(),
                                     [](unsigned char ch) { return ch >= '0' && ch <= '9'; }) &&
                         options.camera.size() < 9;
    for (size_t i = 0; i < model.cameras.size() && wanted < 0; ++i)
      if (model.cameras[i].name == options.camera) wanted = int(i);
    if (wanted < 0 && numeric && std::stoi(options.camera) < int(model.cameras.size()))
      wanted = std::stoi(options.camera);
    if (wanted < 0) {
      std::string names;
      for (size_t i = 0; i < model.cameras.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) +
                 (model.cameras[i].name.empty() ? "" : " \"" + model.cameras[i].name + "\"");
      return Error{path, 0,
                   "no camera \"" + options.camera + "\" (the file has " +
                       std::to_string(model.cameras.size()) + " cameras" +
                       (names.empty() ? "" : ": " + names) + ")"};
    }
  }
  int node = -1;
  for (size_t i = 0; i < model.nodes.size() && node < 0; ++i) {
    const int c = model.nodes[i].camera;
    if (c >= 0 && static_cast<size_t>(c) < model.cameras.size() && world[i] &&
        (wanted < 0 || c == wanted))
      node = int(i);
  }
  if (node < 0) {
    if (wanted >= 0)
      return Error{path, 0, "camera " + options.camera + " is not used by any node of the scene"};
    return std::optional<scene::Camera>{};
  }
  const tinygltf::Camera& gc = model.cameras[size_t(model.nodes[size_t(node)].camera)];
  const Mat4& w = *world[size_t(node)];
  scene::Camera cam;
  cam.eye = transform_point(w, {0, 0, 0});
  const Vec3 forward = normalize(transform_vector(w, {0, 0, -1}));
  const Vec3 up = transform_vector(w, {0, 1, 0});
  if (!is_finite(cam.eye) || length(forward) == 0 || length(cross(forward, up)) == 0) {
    stats.warnings.push_back(path + ": camera node " + std::to_string(node) +
                             " has a degenerate transform; using a default camera");
    return std::optional<scene::Camera>{};
  }
  cam.target = cam.eye + forward;
  cam.up = normalize(up);
  const auto set_aspect = [&](double aspect) {
    if (std::isfinite(aspect) && aspect > 0)
      scene.image.height =
          std::clamp(int(std::lround(scene.image.width / aspect)), 1, kMaxImageSize);
  };
  // Far plane without zfar: beyond the far side of the scene's bounding sphere.
  // (Framed in place, camera and lights put back: a copy of the scene would double its memory.)
  const scene::Camera file_camera = scene.camera;
  const std::vector<scene::Light> file_lights = scene.lights;
  scene::frame_scene_default(scene, 1);
  const scene::Camera framed = scene.camera;
  scene.camera = file_camera;
  scene.lights = file_lights;
  const float reach = length(framed.target - cam.eye) + length(framed.eye - framed.target);
  if (gc.type == "orthographic") {
    const auto& o = gc.orthographic;
    cam.projection = scene::Projection::Orthographic;
    cam.ortho_height = std::isfinite(o.ymag) && o.ymag != 0 ? 2 * float(std::fabs(o.ymag)) : 2;
    cam.far = std::isfinite(o.zfar) && o.zfar > 0 ? float(o.zfar) : std::max(2 * reach, 1.0f);
    cam.near = std::isfinite(o.znear) && o.znear > 0 ? float(o.znear) : cam.far * 1e-5f;
    if (std::isfinite(o.xmag) && o.ymag != 0) set_aspect(std::fabs(o.xmag / o.ymag));
  } else {
    const auto& p = gc.perspective;
    cam.projection = scene::Projection::Perspective;
    if (std::isfinite(p.yfov) && p.yfov > 0 && p.yfov < kPi)
      cam.fov_y_deg = float(p.yfov * 180.0 / kPi);
    cam.near = std::isfinite(p.znear) && p.znear > 0 ? float(p.znear) : 0.01f;
    cam.far = std::isfinite(p.zfar) && p.zfar > cam.near ? float(p.zfar)
                                                         : std::max(2 * reach, cam.near * 1000);
    set_aspect(p.aspectRatio);
  }
  if (!(cam.far > cam.near)) cam.far = cam.near * 1000;
  return std::optional<scene::Camera>{cam};
}

void place_lights(scene::Scene& scene, const tinygltf::Model& model,
                  const std::vector<std::optional<Mat4>>& world) {
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    auto ext = model.nodes[i].extensions.find("KHR_lights_punctual");
    if (ext == model.nodes[i].extensions.end() || !world[i] || !ext->second.Has("light")) continue;
    const tinygltf::Value& v = ext->second.Get("light");
    if (!v.IsNumber()) continue;
    const double li = v.GetNumberAsDouble();
    if (!(li >= 0 && li < double(model.lights.size()))) continue;
    const tinygltf::Light& gl = model.lights[size_t(li)];
    Color color{1, 1, 1};
    if (gl.color.size() == 3) color = {float(gl.color[0]), float(gl.color[1]), float(gl.color[2])};
    const float intensity = std::isfinite(gl.intensity) ? float(gl.intensity) : 1;
    const Vec3 pos = transform_point(*world[i], {0, 0, 0});
    const Vec3 dir = normalize(transform_vector(*world[i], {0, 0, -1}));
    if (!is_finite(color) || !is_finite(pos) || length(dir) == 0) continue;
    const scene::Attenuation inverse_square{0, 0, 1};
    if (gl.type == "directional") {
      scene.lights.push_back(scene::DirectionalLight{dir, color, intensity});
    } else if (gl.type == "point") {
      scene.lights.push_back(scene::PointLight{pos, color, intensity, inverse_square});
    } else if (gl.type == "spot") {
      scene::SpotLight s{pos, dir, color, intensity, inverse_square, 0, 45};
      s.inner_angle_deg = float(gl.spot.innerConeAngle * 180.0 / kPi);
      s.outer_angle_deg = float(gl.spot.outerConeAngle * 180.0 / kPi);
      scene.lights.push_back(s);
    }
  }
}

Result<scene::NodeId> add_impl(scene::Scene& scene, const std::string& path,
                               scene::MaterialId material_override, const LoadOptions& options,
                               LoadStats& stats) {
  auto loaded = load_gltf_model(path, options, stats);
  if (!loaded) return loaded.error();
  auto added = build(scene, *loaded, path, material_override, stats);
  if (!added) return added.error();
  return added->root;
}

}  // namespace

Result<scene::NodeId> add_gltf(scene::Scene& scene, const std::string& path,
                               scene::MaterialId material_override, const LoadOptions& options,
                               LoadStats* stats) {
  LoadStats local;
  try {
    return add_impl(scene, path, material_override, options, stats ? *stats : local);
  } catch (const std::exception& e) {
    return Error{path, 0, std::string("cannot load glTF file: ") + e.what()};
  }
}

Result<scene::Scene> load_gltf(const std::string& path, const LoadOptions& options,
                               LoadStats* stats) {
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  try {
    auto loaded = load_gltf_model(path, options, s);
    if (!loaded) return loaded.error();
    scene::Scene scene;
    scene.materials.push_back(scene::Material{});
    auto added = build(scene, *loaded, path, scene::kNone, s);
    if (!added) return added.error();
    scene.roots = {added->root};
    const auto world = world_matrices(scene, *added);
    place_lights(scene, *loaded, world);
    auto camera = place_camera(scene, *loaded, world, path, options, s);
    if (!camera) return camera.error();
    const float aspect = float(scene.image.width) / float(scene.image.height);
    if (!*camera) {
      scene::frame_scene_default(scene, aspect);
    } else {
      if (scene.lights.empty()) scene::frame_scene_default(scene, aspect);  // for its light
      scene.camera = **camera;
    }
    return scene;
  } catch (const std::exception& e) {
    return Error{path, 0, std::string("cannot load glTF file: ") + e.what()};
  }
}

}  // namespace candela::io