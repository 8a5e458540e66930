// Wavefront OBJ/MTL: a file path in, meshes, materials and one parent node appended to a Scene.
// Rules (docs/scene-format.md, "OBJ meshes"):
// - A pre-pass over the text removes what tinyobjloader would refuse or mis-store, so that one
//   bad face never costs the whole file: faces with an index of 0, a non-number or one outside
//   int range, faces with fewer than 3 or more than 255 corners (tinyobjloader stores the
//   corner count in a byte), lines (l), points (p) and subdivision tags (t). Removed faces are
//   counted in LoadStats::faces_dropped; removed lines are replaced by comments, so the line
//   numbers in tinyobjloader's messages stay right.
// - tinyobjloader parses with triangulate = false and the MTL search path = the OBJ's folder.
//   Every corner's indices are checked against the attribute arrays. A bad position index
//   (out of range, or a relative index before the first vertex) drops the face, counted; a
//   bad normal or texcoord index drops only that attribute (normals are then computed). Then
//   polygons are fan-triangulated here (corners - 2 triangles each, exact counts; correct for
//   the convex polygons exporters write), counted in polygons_triangulated.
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
// Error{path, line, message}. A missing MTL file is a warning and the default material.
#include "io/obj.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "io/texture_file.h"
#include "scene/shapes.h"

namespace candela::io {
namespace {

constexpr size_t kMaxFaceCorners = 255;  // tinyobjloader's num_face_vertices is a byte

// What the pre-pass removed.
struct Sanitized {
  std::string text;
  size_t faces_dropped = 0;
  size_t primitives_ignored = 0;  // l, p and t lines
  size_t oversized_faces = 0;
};

bool is_space(char c) {
  return c == ' ' || c == '\t';
}
bool is_line_end(char c) {
  return c == '\r' || c == '\n' || c == '\0';
}

// Reads an OBJ index as tinyobjloader's atoi would, at s[i]; false when it would be 0
// (missing, not a number, literally 0) or outside int range (undefined behaviour in atoi).
bool read_index(const std::string& s, size_t& i) {
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;  // negative: relative to the end
  long long v = 0;
  size_t digits = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    v = v * 10 + (s[i++] - '0');
    if (v > INT_MAX) return false;
    ++digits;
  }
  // tinyobjloader then skips to the next '/', space or line end.
  while (i < s.size() && s[i] != '/' && !is_space(s[i]) && !is_line_end(s[i])) ++i;
  return digits > 0 && v != 0;
}

// Mirrors tinyobjloader's parseTriple: v, v/t, v//n, v/t/n. False when any present index is 0.
bool corner_ok(const std::string& s, size_t& i) {
  if (!read_index(s, i)) return false;
  if (i >= s.size() || s[i] != '/') return true;
  ++i;
  if (i < s.size() && s[i] == '/') {
    ++i;
    return read_index(s, i);
  }
  if (!read_index(s, i)) return false;
  if (i >= s.size() || s[i] != '/') return true;
  ++i;
  return read_index(s, i);
}

// Checks one line (without its '\n'); returns true when it is to be kept.
bool keep_line(const std::string& line, Sanitized& out) {
  size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  if (i + 1 >= line.size() || !is_space(line[i + 1])) return true;
  const char kind = line[i];
  if (kind == 'l' || kind == 'p' || kind == 't') {
    ++out.primitives_ignored;
    return false;
  }
  if (kind != 'f') return true;
  i += 2;
  while (i < line.size() && is_space(line[i])) ++i;
  size_t corners = 0;
  bool ok = true;
  while (i < line.size() && !is_line_end(line[i])) {
    if (!corner_ok(line, i)) ok = false;
    ++corners;
    while (i < line.size() && (is_space(line[i]) || line[i] == '\r')) ++i;
    if (!ok) break;
  }
  if (ok && corners > kMaxFaceCorners) {
    ++out.oversized_faces;
    ok = false;
  }
  if (!ok || corners < 3) {
    ++out.faces_dropped;
    return false;
  }
  return true;
}

Sanitized sanitize(const std::string& text) {
  Sanitized out;
  out.text.reserve(text.size());
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    out.text += keep_line(line, out) ? line : std::string("#");
    out.text += '\n';
    start = end + 1;
  }
  return out;
}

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

float finite_or(double v, float fallback) {
  return std::isfinite(v) && std::fabs(v) < 1e30 ? static_cast<float>(v) : fallback;
}

scene::Material to_material(const tinyobj::material_t& t) {
  scene::Material m;
  scene::PhongModel& p = m.model.emplace<scene::PhongModel>();
  m.name = t.name.empty() ? "obj_material" : t.name;
  m.color = {std::max(0.0f, finite_or(t.diffuse[0], 0.8f)),
             std::max(0.0f, finite_or(t.diffuse[1], 0.8f)),
             std::max(0.0f, finite_or(t.diffuse[2], 0.8f))};
  const Vec3 ks{std::max(0.0f, finite_or(t.specular[0], 0)),
                std::max(0.0f, finite_or(t.specular[1], 0)),
                std::max(0.0f, finite_or(t.specular[2], 0))};
  p.ks = std::max({ks.x, ks.y, ks.z});
  p.specular_color = p.ks > 0 ? ks / p.ks : Color{1, 1, 1};
  const float ka = std::max(
      {finite_or(t.ambient[0], 0), finite_or(t.ambient[1], 0), finite_or(t.ambient[2], 0)});
  p.ka = ka > 0 ? ka : 1.0f;
  p.kd = 1;
  p.shininess = std::clamp(finite_or(t.shininess, 32), 0.0f, 1e4f);
  p.transparency = std::clamp(1.0f - finite_or(t.dissolve, 1), 0.0f, 1.0f);
  const float ior = finite_or(t.ior, 1.5f);
  p.ior = ior > 0 ? ior : 1.5f;
  if (t.illum == 0) m.shading = scene::ShadingMode::Unlit;
  if (t.illum == 1) p.ks = 0;
  if (t.illum >= 3 && t.illum <= 7) p.reflectivity = std::min(p.ks, 1.0f);
  return m;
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

scene::Mesh build_mesh(const tinyobj::attrib_t& attrib, const Group& g, bool has_colors) {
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
  for (const tinyobj::index_t& c : g.corners) {
    const CornerKey key{c.vertex_index, use_normals ? c.normal_index : -1,
                        g.all_uvs ? c.texcoord_index : -1};
    auto [it, inserted] = seen.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (inserted) {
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

// The sRGB colour texture at `path`, appended to scene.textures once per path; a missing or
// undecodable file is a warning and a magenta texture.
scene::TextureRef color_texture(scene::Scene& scene, std::map<std::string, scene::TextureId>& cache,
                                const std::string& path, LoadStats& stats) {
  scene::TextureRef ref;
  auto it = cache.find(path);
  if (it != cache.end()) {
    ref.texture = it->second;
    return ref;
  }
  Result<scene::Texture> tex = load_texture(path, /*srgb=*/true);
  if (!tex) stats.warnings.push_back(tex.error().to_string() + " (using a magenta texture)");
  scene.textures.push_back(tex ? std::move(*tex) : missing_texture(path));
  ref.texture = static_cast<scene::TextureId>(scene.textures.size() - 1);
  cache.emplace(path, ref.texture);
  return ref;
}

Result<scene::NodeId> load(scene::Scene& scene, const std::string& path,
                           scene::MaterialId material_override, LoadStats& stats) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return Error{path, 0, "cannot open OBJ file (missing or not a file)"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, "cannot open OBJ file"};
  std::ostringstream raw;
  raw << in.rdbuf();
  if (in.bad()) return Error{path, 0, "cannot read OBJ file"};

  Sanitized clean = sanitize(raw.str());
  std::istringstream text(std::move(clean.text));
  const std::string folder = fs::path(path).parent_path().string();
  tinyobj::MaterialFileReader mtl_reader(folder.empty() ? std::string(".") : folder);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &text, &mtl_reader,
                        /*triangulate=*/false, /*default_vcols_fallback=*/false)) {
    const std::string msg = trim(err.empty() ? std::string("cannot parse OBJ file") : err);
    return Error{path, line_of(msg), msg};
  }
  std::istringstream warnings(warn);
  for (std::string w; std::getline(warnings, w);)
    if (!trim(w).empty()) stats.warnings.push_back(path + ": " + trim(w));
  if (clean.primitives_ignored)
    stats.warnings.push_back(path + ": " + std::to_string(clean.primitives_ignored) +
                             " line, point or tag statements ignored");
  if (clean.oversized_faces)
    stats.warnings.push_back(path + ": " + std::to_string(clean.oversized_faces) +
                             " faces with more than 255 corners dropped");
  stats.faces_dropped += clean.faces_dropped;

  const int nv = static_cast<int>(attrib.vertices.size() / 3);
  const int nn = static_cast<int>(attrib.normals.size() / 3);
  const int nt = static_cast<int>(attrib.texcoords.size() / 2);
  const bool has_colors = !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();
  const auto valid = [](int i, int n, bool optional) {
    return (optional && i == -1) || (i >= 0 && i < n);
  };

  size_t bad_attributes = 0;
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
        continue;
      }
      int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
      if (mat < 0 || static_cast<size_t>(mat) >= materials.size()) mat = -1;
      Group& g = groups[mat];
      if (count > 3) ++stats.polygons_triangulated;
      for (size_t k = 1; k + 1 < count; ++k)
        g.corners.insert(g.corners.end(), {c[0], c[k], c[k + 1]});
      for (size_t k = 0; k < count; ++k) {
        g.all_normals &= c[k].normal_index >= 0;
        g.all_uvs &= c[k].texcoord_index >= 0;
      }
    }
  }

  if (bad_attributes)
    stats.warnings.push_back(path + ": " + std::to_string(bad_attributes) +
                             " out-of-range normal or texcoord indices ignored");
  const std::string stem = fs::path(path).stem().string();
  // A texture beside an OBJ without materials: <stem>_texture.png or <stem>.png (how spot.obj
  // ships its spot_texture.png).
  std::string sidecar;
  if (materials.empty() && material_override == scene::kNone)
    for (const char* suffix : {"_texture.png", ".png"}) {
      const fs::path candidate = fs::path(folder.empty() ? "." : folder) / (stem + suffix);
      if (sidecar.empty() && fs::is_regular_file(candidate, ec)) sidecar = candidate.string();
    }
  std::map<std::string, scene::TextureId> textures;  // by path, so each file is decoded once
  const scene::NodeId parent = static_cast<scene::NodeId>(scene.nodes.size());
  scene.nodes.push_back(scene::Node{stem, Mat4::identity(), scene::kNone, scene::kNone, {}});
  if (groups.empty()) stats.warnings.push_back(path + ": no triangles");
  for (const auto& [mat, group] : groups) {
    if (group.corners.empty()) continue;
    scene::Mesh mesh = build_mesh(attrib, group, has_colors);
    scene::MaterialId material = material_override;
    if (material == scene::kNone && mat >= 0) {
      scene::Material m = to_material(materials[static_cast<size_t>(mat)]);
      const std::string& texname = materials[static_cast<size_t>(mat)].diffuse_texname;
      if (!texname.empty())
        m.color_texture =
            color_texture(scene, textures, (fs::path(folder) / texname).string(), stats);
      scene.materials.push_back(std::move(m));
      material = static_cast<scene::MaterialId>(scene.materials.size() - 1);
    } else if (material == scene::kNone && !sidecar.empty() && !mesh.uvs.empty()) {
      scene::Material m;
      m.name = stem + "/texture";
      m.color = {1, 1, 1};
      m.color_texture = color_texture(scene, textures, sidecar, stats);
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
  LoadStats local;
  LoadStats& s = stats ? *stats : local;
  if (scene.materials.empty()) scene.materials.push_back(scene::Material{});  // index 0: default
  // Nothing may escape an io function: allocation failures and anything tinyobjloader throws
  // become an Error naming the file.
  try {
    return load(scene, path, material_override, s);
  } catch (const std::exception& e) {
    return Error{path, 0, std::string("cannot load OBJ file: ") + e.what()};
  }
}

}  // namespace candela::io
