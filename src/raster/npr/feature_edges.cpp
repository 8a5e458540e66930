// Feature-edge extraction (see feature_edges.h): a weld by exact position, an edge map keyed
// by welded vertex pairs, the dihedral test once per mesh and the facing test per view.
#include "raster/npr/feature_edges.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

namespace candela::raster::npr {
namespace {

struct PositionKey {
  uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return size_t(mix(mix(uint64_t{k.x} * 0x9e3779b97f4a7c15ull ^ k.y) ^ k.z));
  }
  static uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    return z ^ (z >> 31);
  }
};
// -0 and +0 are one position (the poles of a uv sphere carry both).
uint32_t bits_of(float v) {
  return std::bit_cast<uint32_t>(v + 0.0f);
}

}  // namespace

MeshEdges build_mesh_edges(const scene::Mesh& mesh, float crease_angle_deg) {
  MeshEdges out;
  const size_t nv = mesh.positions.size(), nt = mesh.triangle_count();
  std::vector<uint32_t> weld(nv);
  std::unordered_map<PositionKey, uint32_t, PositionHash> first;
  first.reserve(nv);
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 p = mesh.positions[i];
    weld[i] = first
                  .try_emplace(PositionKey{bits_of(p.x), bits_of(p.y), bits_of(p.z)},
                               static_cast<uint32_t>(i))
                  .first->second;
  }
  out.face_normals.resize(nt);
  out.face_valid.assign(nt, 0);
  // Per welded edge: its slot in out.edges and how many faces it has seen.
  std::unordered_map<uint64_t, uint32_t> slot;
  slot.reserve(nt * 2);
  std::vector<uint32_t> face_count;
  const float cos_crease = std::cos(radians(crease_angle_deg));
  std::vector<uint8_t> crease_seen;  // 1 when some pair of faces exceeds the angle
  for (size_t f = 0; f < nt; ++f) {
    const uint32_t i[3] = {mesh.indices[3 * f], mesh.indices[3 * f + 1], mesh.indices[3 * f + 2]};
    if (i[0] >= nv || i[1] >= nv || i[2] >= nv) {
      ++out.faces_degenerate;
      continue;
    }
    const uint32_t w[3] = {weld[i[0]], weld[i[1]], weld[i[2]]};
    const Vec3 n = cross(mesh.positions[i[1]] - mesh.positions[i[0]],
                         mesh.positions[i[2]] - mesh.positions[i[0]]);
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0] || !(dot(n, n) > 0) ||
        !std::isfinite(dot(n, n))) {
      ++out.faces_degenerate;
      continue;
    }
    out.face_normals[f] = n;
    out.face_valid[f] = 1;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = w[k], b = w[(k + 1) % 3];
      const uint64_t key = uint64_t{std::min(a, b)} << 32 | std::max(a, b);
      const auto [it, fresh] = slot.try_emplace(key, static_cast<uint32_t>(out.edges.size()));
      const auto face = static_cast<uint32_t>(f);
      if (fresh) {
        out.edges.push_back({i[k], i[(k + 1) % 3], face, face, 0});
        face_count.push_back(1);
        crease_seen.push_back(0);
        continue;
      }
      MeshEdges::Edge& e = out.edges[it->second];
      if (++face_count[it->second] == 2) e.face1 = face;
      const Vec3 n0 = out.face_normals[e.face0];
      // The angle between the normals exceeds the crease angle: cos below its cosine.
      if (dot(n0, n) < cos_crease * std::sqrt(dot(n0, n0) * dot(n, n))) crease_seen[it->second] = 1;
    }
  }
  for (size_t k = 0; k < out.edges.size(); ++k) {
    if (face_count[k] != 2) out.edges[k].fixed_kinds |= kBoundary;
    if (face_count[k] == 2 && crease_seen[k]) out.edges[k].fixed_kinds |= kCrease;
  }
  return out;
}

bool faces_eye(const MeshEdges& edges, const scene::Mesh& mesh, uint32_t face, Vec4 eye,
               float facing_sign) {
  const Vec3 p0 = mesh.positions[mesh.indices[3 * size_t(face)]];
  const Vec3 to_eye{eye.x - eye.w * p0.x, eye.y - eye.w * p0.y, eye.z - eye.w * p0.z};
  return facing_sign * dot(edges.face_normals[face], to_eye) > 0;
}

std::vector<FeatureEdge> feature_edges(const MeshEdges& edges, const scene::Mesh& mesh, Vec4 eye,
                                       float facing_sign) {
  std::vector<FeatureEdge> out;
  for (const MeshEdges::Edge& e : edges.edges) {
    uint8_t kinds = e.fixed_kinds;
    if (e.face1 != e.face0 && !(e.fixed_kinds & kBoundary) &&
        faces_eye(edges, mesh, e.face0, eye, facing_sign) !=
            faces_eye(edges, mesh, e.face1, eye, facing_sign))
      kinds |= kSilhouette;
    if (kinds) out.push_back({e.a, e.b, e.face0, e.face1, kinds});
  }
  return out;
}

}  // namespace candela::raster::npr
