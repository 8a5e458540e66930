// Wavefront OBJ/MTL: a file path in, meshes, materials and one parent node appended to a Scene.
// Rules (docs/scene-format.md, "OBJ meshes"):
// - The file is read by the checked reader (io/file_access.h: regular files only, size limit)
//   and cleaned by the pre-pass (obj_prepass.h: byte-order mark, faces tinyobjloader would
//   refuse or mis-store, lines, points and tags), whose statement counts give the memory that
//   tinyobjloader and the meshes will take; it is charged to the budget before they take it.
// - tinyobjloader parses with triangulate = false; MTL files come through obj_material.h's
//   reader (the folder rule, checked reading). Every corner's indices are checked against the
//   attribute arrays. A bad position index (out of range, or a relative index before the first
//   vertex) drops the face, counted; a bad normal or texcoord index drops only that attribute
//   (normals are then computed). Then polygons are triangulated (obj_polygon.h: convex ones
//   fanned, corners - 2 triangles; concave ones tessellated in their plane with the file's
//   vertices only; self-intersecting ones dropped, counted in faces_self_intersecting),
//   counted in polygons_triangulated.
// - Non-finite coordinates are kept: the pipeline drops and counts such triangles, and
//   compute_vertex_normals ignores them.
// - One Mesh per material used. Vertices are de-duplicated by (position, normal, texcoord)
//   index, so an indexed file stays indexed. Normals come from the file when every corner of
//   the mesh has a finite, non-zero one, otherwise they are computed (area-weighted).
// - MTL: Kd -> color, Ks -> ks = max component and specular_color = Ks / ks, Ka -> ka = max
//   component (all-zero Ka, the tinyobjloader default, -> 1 so the scene's ambient light still
//   applies), Ns -> shininess, d (or 1 - Tr) -> transparency = 1 - d, Ni -> ior, illum 0 ->
//   unlit, illum 1 -> no specular, illum 3..7 (ray-traced reflection) -> reflectivity = ks.
//   map_Kd (relative to the OBJ's folder) -> color_texture, decoded sRGB -> linear; an OBJ
//   without materials whose folder holds <stem>_texture.png (or <stem>.png) and that has uvs
//   gets a white material with that texture. A missing or undecodable texture is a warning
//   and a magenta texture.
// Errors: a missing or unreadable OBJ is Error{path, 0, "cannot open ..."}; a parse failure is
// Error{path, line, message}; a reference outside the folder, a special file or a limit is an
// Error naming the file. A missing MTL file is a warning and the default material.
#include "io/obj.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <unordered_map>

#include "io/file_access.h"
#include "io/obj_material.h"
#include "io/obj_polygon.h"
#include "io/obj_prepass.h"
#include "io/scene_checks.h"
#include "scene/shapes.h"

namespace candela::io {
namespace {

constexpr size_t kMaxFaceCorners = 255;  // tinyobjloader's num_face_vertices is a byte

// The first "line N" in a tinyobjloader message, or 0.
int line_of(const std::string& msg) {
  const size_t at = msg.find("line ");
  if (at == std::string::npos) return 0;
  int line = 0;
  for (size_t i = at + 5; i < msg.size() && msg[i] >= '0' && msg[i] <= '9' && line < 100000000; ++i)
    line = line * 10 + (msg[i] - '0');
  return line;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '.'))
    s.pop_back();
  return s;
}

// De-duplication key: one output vertex per distinct (position, normal, texcoord) triple.
struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = static_cast<uint32_t>(k.v);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<uint32_t>(k.n);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<uint32_t>(k.t);
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

// Triangle corners of one material, before de-duplication.
struct Group {
  std::vector<tinyobj::index_t> corners;  // three per triangle
  bool all_normals = true, all_uvs = true;
};

Vec3 attr3(const std::vector<tinyobj::real_t>& a, int i) {
  const size_t k = static_cast<size_t>(i) * 3;
  return {static_cast<float>(a[k]), static_cast<float>(a[k + 1]), static_cast<float>(a[k + 2])};
}

// Each de-duplicated vertex: at most 44 bytes of attributes and its entry in `seen`. They are
// charged to the budget a block at a time as they appear.
constexpr uint64_t kVertexBytes = 44 + 48;
constexpr uint32_t kVertexBlock = 1u << 20;

Result<scene::Mesh> build_mesh(const tinyobj::attrib_t& attrib, const Group& g, bool has_colors,
                               const std::string& path, Budget& budget) {
  // File normals only if all of them are usable; otherwise computed ones for the whole mesh.
  bool use_normals = g.all_normals;
  for (size_t i = 0; use_normals && i < g.corners.size(); ++i) {
    const Vec3 n = attr3(attrib.normals, g.corners[i].normal_index);
    if (!is_finite(n) || length(n) == 0) use_normals = false;
  }
  scene::Mesh mesh;
  std::unordered_map<CornerKey, uint32_t, CornerHash> seen;
  seen.reserve(g.corners.size() / 3);
  mesh.indices.reserve(g.corners.size());
  for (size_t ci = 0; ci < g.corners.size(); ++ci) {
    const tinyobj::index_t& c = g.corners[ci];
    const CornerKey key{c.vertex_index, use_normals ? c.normal_index : -1,
                        g.all_uvs ? c.texcoord_index : -1};
    auto [it, inserted] = seen.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (inserted) {
      // A block of vertices, or as many as the corners left can still make.
      if (mesh.positions.size() % kVertexBlock == 0) {
        const uint64_t block = std::min<uint64_t>(kVertexBlock, g.corners.size() - ci);
        if (auto ok = budget.charge(block * kVertexBytes, path, "mesh vertices"); !ok)
          return ok.error();
      }
      mesh.positions.push_back(attr3(attrib.vertices, c.vertex_index));
      if (use_normals) mesh.normals.push_back(normalize(attr3(attrib.normals, c.normal_index)));
      if (g.all_uvs) {
        const size_t k = static_cast<size_t>(c.texcoord_index) * 2;
        mesh.uvs.push_back(
            {static_cast<float>(attrib.texcoords[k]), static_cast<float>(attrib.texcoords[k + 1])});
      }
      if (has_colors) mesh.colors.push_back(attr3(attrib.colors, c.vertex_index));
    }
    mesh.indices.push_back(it->second);
  }
  if (!use_normals) scene::compute_vertex_normals(mesh);
  return mesh;
}

// The memory tinyobjloader and the meshes' triangles take for what the pre-pass counted (an
// estimate from their element sizes: tinyobjloader keeps a vertex as 4 floats and a colour, a
// texcoord as 3, a face as a vector of 12-byte corners in a group and again in its shape; a
// triangle takes 36 bytes of corners while its group is gathered and 12 of indices). Mesh
// vertices are charged by build_mesh as they are de-duplicated.
uint64_t estimated_bytes(const obj_detail::Prepass& p) {
  return p.vertices * 28 + p.normals * 12 + p.texcoords * 12 + p.faces * 64 + p.corners * 24 +
         p.triangles * (36 + 12);
}

Result<scene::NodeId> load(scene::Scene& scene, const std::string& path,
                           scene::MaterialId material_override, const LoadOptions& options,
                           LoadStats& stats, Budget& budget) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto raw = read_file(path, "OBJ file", budget);
  if (!raw) return raw.error();
  if (auto ok = budget.charge(raw->size(), path, "OBJ text after the pre-pass"); !ok)
    return ok.error();
  if (auto ok = report_progress(options, path, "OBJ pre-pass", 0, 3); !ok) return ok.error();
  obj_detail::Prepass clean = obj_detail::prepass(*raw);
  if (auto ok = report_progress(options, path, "OBJ parse", 1, 3); !ok) return ok.error();
  *raw = std::string();
  if (auto ok = budget.charge(estimated_bytes(clean), path,
                              std::to_string(clean.vertices) + " vertices and " +
                                  std::to_string(clean.faces) + " faces");
      !ok)
    return ok.error();
  std::istringstream text(std::move(clean.text));
  const std::string folder = folder_of(path);
  obj_detail::MtlReader mtl_reader(path, options, budget);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  const bool parsed = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &text,
                                       &mtl_reader, /*triangulate=*/false,
                                       /*default_vcols_fallback=*/false);
  if (mtl_reader.refused()) return *mtl_reader.refused();
  if (!parsed) {
    const std::string msg = trim(err.empty() ? std::string("cannot parse OBJ file") : err);
    return Error{path, line_of(msg), msg};
  }
  std::istringstream warnings(warn);
  for (std::string w; std::getline(warnings, w);)
    if (!trim(w).empty()) stats.warnings.push_back(path + ": " + trim(w));
  if (clean.had_bom)
    stats.warnings.push_back(path + ": UTF-8 byte-order mark at the start removed");
  if (clean.points_lines + clean.tags)
    stats.warnings.push_back(path + ": " + std::to_string(clean.points_lines + clean.tags) +
                             " line, point or tag statements ignored");
  if (clean.faces_too_many_corners)
    stats.warnings.push_back(path + ": " + std::to_string(clean.faces_too_many_corners) +
                             " faces with more than 255 corners dropped");
  stats.faces_dropped += clean.faces_dropped();
  stats.faces_bad_index += clean.faces_bad_index;
  stats.faces_too_few_corners += clean.faces_too_few_corners;
  stats.faces_too_many_corners += clean.faces_too_many_corners;
  stats.points_lines_dropped += clean.points_lines;

  const int nv = static_cast<int>(attrib.vertices.size() / 3);
  const int nn = static_cast<int>(attrib.normals.size() / 3);
  const int nt = static_cast<int>(attrib.texcoords.size() / 2);
  const bool has_colors = !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();
  const auto valid = [](int i, int n, bool optional) {
    return (optional && i == -1) || (i >= 0 && i < n);
  };

  size_t bad_attributes = 0, self_intersecting = 0;
  std::map<int, Group> groups;  // by tinyobjloader material id (-1: none), in id order
  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      const size_t count = m.num_face_vertices[f];
      if (offset + count > m.indices.size()) break;  // inconsistent shape: stop reading it
      tinyobj::index_t c[kMaxFaceCorners];
      std::copy_n(m.indices.begin() + static_cast<long>(offset), count, c);
      offset += count;
      bool ok = count >= 3;
      for (size_t k = 0; ok && k < count; ++k) {
        ok = valid(c[k].vertex_index, nv, false);
        // A bad normal or texcoord index loses only that attribute: the mesh then computes
        // its normals (or goes without uvs) instead of losing the face.
        if (!valid(c[k].normal_index, nn, true)) c[k].normal_index = -1, ++bad_attributes;
        if (!valid(c[k].texcoord_index, nt, true)) c[k].texcoord_index = -1, ++bad_attributes;
      }
      if (!ok) {
        ++stats.faces_dropped;
        ++(count < 3 ? stats.faces_too_few_corners : stats.faces_bad_index);
        continue;
      }
      int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
      if (mat < 0 || static_cast<size_t>(mat) >= materials.size()) mat = -1;
      Group& g = groups[mat];
      const auto how = obj_detail::triangulate_polygon(attrib.vertices, c, count, g.corners);
      if (how == obj_detail::PolygonResult::SelfIntersecting) {
        ++stats.faces_dropped;
        ++stats.faces_self_intersecting;
        ++self_intersecting;
        continue;
      }
      if (count > 3) ++stats.polygons_triangulated;
      for (size_t k = 0; k < count; ++k) {
        g.all_normals &= c[k].normal_index >= 0;
        g.all_uvs &= c[k].texcoord_index >= 0;
      }
    }
  }

  if (self_intersecting)
    stats.warnings.push_back(path + ": " + std::to_string(self_intersecting) +
                             " polygons crossing themselves dropped");
  if (bad_attributes)
    stats.warnings.push_back(path + ": " + std::to_string(bad_attributes) +
                             " out-of-range normal or texcoord indices ignored");
  const std::string stem = fs::path(path).stem().string();
  // A texture beside an OBJ without materials: <stem>_texture.png or <stem>.png (how spot.obj
  // ships its spot_texture.png).
  std::string sidecar;
  if (materials.empty() && material_override == scene::kNone)
    for (const char* suffix : {"_texture.png", ".png"}) {
      const fs::path candidate = fs::path(folder) / (stem + suffix);
      if (sidecar.empty() && fs::is_regular_file(candidate, ec)) sidecar = candidate.string();
    }
  std::map<std::string, scene::TextureId> textures;  // by path, so each file is decoded once
  const scene::NodeId parent = static_cast<scene::NodeId>(scene.nodes.size());
  scene.nodes.push_back(scene::Node{stem, Mat4::identity(), scene::kNone, scene::kNone, {}});
  if (auto ok = report_progress(options, path, "OBJ meshes", 2, 3); !ok) return ok.error();
  for (const auto& [mat, group] : groups) {
    if (group.corners.empty()) continue;
    auto built = build_mesh(attrib, group, has_colors, path, budget);
    if (!built) return built.error();
    scene::Mesh mesh = std::move(*built);
    scene::MaterialId material = material_override;
    if (material == scene::kNone && mat >= 0) {
      scene::Material m = obj_detail::to_material(materials[static_cast<size_t>(mat)]);
      const std::string& texname = materials[static_cast<size_t>(mat)].diffuse_texname;
      if (!texname.empty()) {
        auto tex = obj_detail::color_texture(scene, textures, path, texname, "map_Kd", options,
                                             stats, budget);
        if (!tex) return tex.error();
        m.color_texture = *tex;
      }
      scene.materials.push_back(std::move(m));
      material = static_cast<scene::MaterialId>(scene.materials.size() - 1);
    } else if (material == scene::kNone && !sidecar.empty() && !mesh.uvs.empty()) {
      scene::Material m;
      m.name = stem + "/texture";
      m.color = {1, 1, 1};
      auto tex = obj_detail::color_texture(scene, textures, path, fs::path(sidecar).filename(),
                                           "texture beside the model", options, stats, budget);
      if (!tex) return tex.error();
      m.color_texture = *tex;
      scene.materials.push_back(std::move(m));
      material = static_cast<scene::MaterialId>(scene.materials.size() - 1);
    }
    const std::string mat_name = mat >= 0 ? materials[static_cast<size_t>(mat)].name : "default";
    mesh.name = stem + "/" + mat_name;
    stats.meshes_loaded += 1;
    stats.triangles_loaded += mesh.triangle_count();
    scene.meshes.push_back(std::move(mesh));
    const scene::NodeId child = static_cast<scene::NodeId>(scene.nodes.size());
    scene.nodes.push_back(scene::Node{stem + "/" + mat_name,
                                      Mat4::identity(),
                                      static_cast<scene::MeshId>(scene.meshes.size() - 1),
                                      material,
                                      {}});
    scene.nodes[parent].children.push_back(child);
  }
  return parent;
}

}  // namespace

Result<scene::NodeId> add_obj(scene::Scene& scene, const std::string& path,
                              scene::MaterialId material_override, LoadStats* stats) {
  return add_obj(scene, path, material_override, LoadOptions{}, stats);
}

Result<scene::NodeId> add_obj(scene::Scene& scene, const std::string& path,
                              scene::MaterialId material_override, const LoadOptions& options,
                              LoadStats* stats, Budget* budget) {
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  Budget local_budget(options.limits);
  if (scene.materials.empty()) scene.materials.push_back(scene::Material{});  // index 0: default
  // Nothing may escape an io function: allocation failures and anything tinyobjloader throws
  // become an Error naming the file.
  try {
    const LoadStats before = s;
    auto node = load(scene, path, material_override, options, s, budget ? *budget : local_budget);
    if (!node) return node;
    if (auto ok = report_model_drops(path, before, s, options.strict); !ok) return ok.error();
    return node;
  } catch (const std::exception& e) {
    return Error{path, 0, std::string("cannot load OBJ file: ") + e.what()};
  }
}

}  // namespace candela::io
