// Object-space feature edges for line drawings (the lecture notes' silhouettes and creases).
// In: a mesh (positions, counter-clockwise triangles) and, per view, the eye in the mesh's
// object space as a homogeneous point (w = 1: perspective eye; w = 0: the direction toward an
// orthographic eye). Out: the mesh's unique edges, each with the kinds it takes in that view:
//   silhouette  its two faces face opposite ways (one toward the eye, one away); a face f with
//               corner p0 and normal n = (p1 - p0) x (p2 - p0) faces the eye when
//               facing_sign * n.(E.xyz - E.w p0) > 0 (facing_sign: the sign of the instance's
//               orientation, flipped for clockwise front faces), the rasterizer's rule in
//               object space (an affine map scales that product by its determinant);
//   crease      its two faces' normals differ by more than the crease angle (view-independent);
//   boundary    it has one face, or more than two (a non-manifold seam).
// Vertices at bit-identical positions (after -0 = +0) are welded first, so the per-face
// vertices of a box or the seam of a uv sphere still share their edges. Faces whose welded
// corners coincide or whose normal is zero are left out (counted).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "scene/scene.h"

namespace candela::raster::npr {

enum EdgeKind : uint8_t { kSilhouette = 1, kCrease = 2, kBoundary = 4 };

// The view-independent part, built once per mesh and crease angle.
struct MeshEdges {
  struct Edge {
    uint32_t a = 0, b = 0;          // vertex indices of the mesh (one representative each)
    uint32_t face0 = 0, face1 = 0;  // adjacent faces; face1 == face0 when only one
    uint8_t fixed_kinds = 0;        // kCrease and/or kBoundary
  };
  std::vector<Edge> edges;          // sorted by welded vertex pair
  std::vector<Vec3> face_normals;   // per triangle, unnormalised (p1 - p0) x (p2 - p0)
  std::vector<uint8_t> face_valid;  // 0: left out (degenerate)
  size_t faces_degenerate = 0;
};

MeshEdges build_mesh_edges(const scene::Mesh& mesh, float crease_angle_deg);

// Whether face f faces the eye E (object space, homogeneous), as in the contract above.
bool faces_eye(const MeshEdges& edges, const scene::Mesh& mesh, uint32_t face, Vec4 eye_object,
               float facing_sign);

struct FeatureEdge {
  uint32_t a = 0, b = 0;  // mesh vertex indices
  uint32_t face0 = 0, face1 = 0;
  uint8_t kinds = 0;  // EdgeKind bits
};

// The edges that are silhouettes in this view, creases or boundaries, in MeshEdges order.
std::vector<FeatureEdge> feature_edges(const MeshEdges& edges, const scene::Mesh& mesh,
                                       Vec4 eye_object, float facing_sign);

}  // namespace candela::raster::npr
