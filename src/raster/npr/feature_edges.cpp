// Feature-edge extraction (see feature_edges.h): a weld by exact position, the half-edges
// sorted by welded vertex pair (each run one edge), the dihedral test once per mesh and the
// facing test per view.
#include "raster/npr/feature_edges.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace candela::raster::npr {
namespace {

// -0 and +0 are one position (the poles of a uv sphere carry both).
uint32_t bits_of(float v) {
  return std::bit_cast<uint32_t>(v + 0.0f);
}

// Per vertex, the first vertex at the same position: a sort by position bits (no hashing, so
// the weld costs one sort of the vertices).
std::vector<uint32_t> weld_by_position(const std::vector<Vec3>& positions) {
  using Key = std::array<uint32_t, 3>;
  const size_t nv = positions.size();
  std::vector<std::pair<Key, uint32_t>> order(nv);
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 p = positions[i];
    order[i] = {Key{bits_of(p.x), bits_of(p.y), bits_of(p.z)}, static_cast<uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());
  std::vector<uint32_t> weld(nv);
  for (size_t k = 0; k < nv; ++k) {
    const bool same = k > 0 && order[k].first == order[k - 1].first;
    weld[order[k].second] = same ? weld[order[k - 1].second] : order[k].second;
  }
  return weld;
}

}  // namespace

MeshEdges build_mesh_edges(const scene::Mesh& mesh, float crease_angle_deg) {
  MeshEdges out;
  const size_t nv = mesh.positions.size(), nt = mesh.triangle_count();
  const std::vector<uint32_t> weld = weld_by_position(mesh.positions);
  out.face_normals.resize(nt);
  out.face_valid.assign(nt, 0);
  // Every half-edge as (welded pair, face * 3 + corner), sorted: equal pairs are one edge, its
  // faces in index order, so the first half-edge is the first appearance.
  struct HalfEdge {
    uint64_t key;
    uint32_t face_corner;
    bool operator<(const HalfEdge& o) const {
      return key != o.key ? key < o.key : face_corner < o.face_corner;
    }
  };
  std::vector<HalfEdge> halves;
  halves.reserve(nt * 3);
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
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = w[k], b = w[(k + 1) % 3];
      halves.push_back(
          {uint64_t{std::min(a, b)} << 32 | std::max(a, b), static_cast<uint32_t>(f * 3 + k)});
    }
  }
  std::sort(halves.begin(), halves.end());
  const float cos_crease = std::cos(radians(crease_angle_deg));
  for (size_t k = 0; k < halves.size();) {
    size_t end = k + 1;
    while (end < halves.size() && halves[end].key == halves[k].key) ++end;
    const uint32_t f0 = halves[k].face_corner / 3, c0 = halves[k].face_corner % 3;
    MeshEdges::Edge e{mesh.indices[3 * size_t(f0) + c0],
                      mesh.indices[3 * size_t(f0) + (c0 + 1) % 3], f0, f0, 0};
    if (end - k == 2) {
      e.face1 = halves[k + 1].face_corner / 3;
      const Vec3 n0 = out.face_normals[e.face0], n1 = out.face_normals[e.face1];
      // The angle between the normals exceeds the crease angle: cos below its cosine.
      if (dot(n0, n1) < cos_crease * std::sqrt(dot(n0, n0) * dot(n1, n1))) e.fixed_kinds |= kCrease;
    } else {
      e.fixed_kinds |= kBoundary;
    }
    out.edges.push_back(e);
    k = end;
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
