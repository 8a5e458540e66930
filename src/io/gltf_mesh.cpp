// glTF primitives (glTF 2.0 section 3.7.2) in, indexed triangle Meshes out:
// - POSITION (VEC3) is required; NORMAL (VEC3), TEXCOORD_0 (VEC2) and COLOR_0 (VEC3 or VEC4, the
//   alpha ignored) are read when present, each through the bounds-checked accessor reader
//   (normalized integers allowed, as KHR_mesh_quantization and the spec permit). Every attribute
//   must have as many elements as POSITION.
// - uv: v' = 1 - v (glTF's v runs down the image; ours runs up, shading/texture.h).
// - TRIANGLES as they are (a trailing partial triangle is dropped and counted), TRIANGLE_STRIP
//   triangle i = (i, i + 1 + i % 2, i + 2 - i % 2), TRIANGLE_FAN triangle i = (i + 1, i + 2, 0),
//   as the spec orders them, so front faces stay counter-clockwise. Non-indexed primitives use
//   0..n-1. An index >= the vertex count refuses the primitive (and so the file).
// - Normals: from the file when all are finite and non-zero, otherwise computed (area-weighted).
#include "io/gltf_mesh.h"

#include <cmath>

#include "io/gltf_accessor.h"
#include "scene/shapes.h"

namespace candela::io::gltf_detail {
namespace {

int attribute(const tinygltf::Primitive& p, const char* name) {
  auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

}  // namespace

Result<std::optional<scene::Mesh>> convert_primitive(const tinygltf::Model& model,
                                                     const tinygltf::Primitive& prim,
                                                     const std::string& what, LoadStats& stats,
                                                     PrimitiveCounts& counts, Budget& budget) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
      mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP) {
    ++counts.lines_points;
    return std::optional<scene::Mesh>{};
  }
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN)
    return Error{"", 0, what + ": unknown primitive mode " + std::to_string(mode)};
  const int pos_acc = attribute(prim, "POSITION");
  if (pos_acc < 0) {
    ++counts.no_position;
    return std::optional<scene::Mesh>{};
  }
  if (!prim.targets.empty()) ++counts.morph_targets;

  auto pos = read_floats(model, pos_acc, 3, what + " POSITION", budget);
  if (!pos) return pos.error();
  const size_t n = pos->size() / 3;
  if (n > UINT32_MAX / 2) return Error{"", 0, what + ": too many vertices"};
  // The mesh's vertices (at most 44 bytes each) before they are copied out of the accessors.
  if (auto ok = budget.charge(uint64_t(n) * 44, "", what + ": " + std::to_string(n) + " vertices");
      !ok)
    return ok.error();
  scene::Mesh mesh;
  mesh.positions.resize(n);
  bool finite = true;
  for (size_t i = 0; i < n; ++i) {
    mesh.positions[i] = {(*pos)[3 * i], (*pos)[3 * i + 1], (*pos)[3 * i + 2]};
    finite &= is_finite(mesh.positions[i]);
  }
  if (!finite) ++counts.non_finite;
  const auto same_count = [&](const std::vector<float>& v, size_t comps,
                              const char* name) -> Status {
    if (v.size() / comps != n)
      return Error{"", 0,
                   what + ": " + name + " has " + std::to_string(v.size() / comps) +
                       " elements but POSITION has " + std::to_string(n)};
    return {};
  };

  bool normals_ok = false;
  if (const int acc = attribute(prim, "NORMAL"); acc >= 0) {
    auto nrm = read_floats(model, acc, 3, what + " NORMAL", budget);
    if (!nrm) return nrm.error();
    if (auto ok = same_count(*nrm, 3, "NORMAL"); !ok) return ok.error();
    mesh.normals.resize(n);
    normals_ok = true;
    for (size_t i = 0; i < n; ++i) {
      const Vec3 v{(*nrm)[3 * i], (*nrm)[3 * i + 1], (*nrm)[3 * i + 2]};
      normals_ok &= is_finite(v) && length(v) > 0;
      mesh.normals[i] = normalize(v);
    }
  }
  if (const int acc = attribute(prim, "TEXCOORD_0"); acc >= 0) {
    auto uv = read_floats(model, acc, 2, what + " TEXCOORD_0", budget);
    if (!uv) return uv.error();
    if (auto ok = same_count(*uv, 2, "TEXCOORD_0"); !ok) return ok.error();
    mesh.uvs.resize(n);
    for (size_t i = 0; i < n; ++i) mesh.uvs[i] = {(*uv)[2 * i], 1.0f - (*uv)[2 * i + 1]};
  }
  if (const int acc = attribute(prim, "COLOR_0"); acc >= 0) {
    const bool rgba = acc < int(model.accessors.size()) &&
                      model.accessors[size_t(acc)].type == TINYGLTF_TYPE_VEC4;
    const size_t comps = rgba ? 4 : 3;
    auto col = read_floats(model, acc, int(comps), what + " COLOR_0", budget);
    if (!col) return col.error();
    if (auto ok = same_count(*col, comps, "COLOR_0"); !ok) return ok.error();
    mesh.colors.resize(n);
    for (size_t i = 0; i < n; ++i)
      mesh.colors[i] = {(*col)[comps * i], (*col)[comps * i + 1], (*col)[comps * i + 2]};
  }

  std::vector<uint32_t> idx;
  if (prim.indices >= 0) {
    auto read = read_indices(model, prim.indices, what + " indices", budget);
    if (!read) return read.error();
    idx = std::move(*read);
    for (size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= n)
        return Error{"", 0,
                     what + ": index " + std::to_string(idx[i]) + " at position " +
                         std::to_string(i) + " is out of range (" + std::to_string(n) +
                         " vertices)"};
  } else {
    idx.resize(n);
    for (size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
  }
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    stats.faces_dropped += (idx.size() % 3) ? 1 : 0;
    stats.faces_too_few_corners += (idx.size() % 3) ? 1 : 0;
    idx.resize(idx.size() / 3 * 3);
    mesh.indices = std::move(idx);
  } else if (idx.size() >= 3) {
    if (auto ok = budget.charge(uint64_t(idx.size() - 2) * 12, "",
                                what + ": " + std::to_string(idx.size() - 2) + " triangles");
        !ok)
      return ok.error();
    mesh.indices.reserve((idx.size() - 2) * 3);
    for (size_t i = 0; i + 2 < idx.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        mesh.indices.insert(mesh.indices.end(), {idx[i], idx[i + 1 + i % 2], idx[i + 2 - i % 2]});
      else
        mesh.indices.insert(mesh.indices.end(), {idx[i + 1], idx[i + 2], idx[0]});
    }
  }
  if (!normals_ok) {
    mesh.normals.clear();
    scene::compute_vertex_normals(mesh);
  }
  return std::optional<scene::Mesh>{std::move(mesh)};
}

}  // namespace candela::io::gltf_detail
