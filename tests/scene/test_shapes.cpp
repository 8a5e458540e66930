// Built-in shapes and scene-graph flattening: vertex/triangle counts, closed surfaces (every
// edge used once in each direction after welding equal positions), outward counter-clockwise
// orientation, unit normals, area-weighted vertex normals, and flatten's matrix order, depth
// and cycle handling.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <tuple>

#include "scene/shapes.h"

namespace candela::scene {
namespace {

struct NamedShape {
  const char* name;
  Mesh mesh;
  // The point a face normal must point away from, given the face's centroid.
  std::function<Vec3(Vec3)> center;
};

Vec3 origin(Vec3) {
  return {};
}

std::vector<NamedShape> closed_shapes() {
  const float major = 1.0f;
  return {
      {"cube", make_cube(2), origin},
      {"sphere", make_uv_sphere(1.5f, 24, 12), origin},
      {"cylinder", make_cylinder(0.5f, 2, 20), origin},
      {"cone", make_cone(0.7f, 1.5f, 20), origin},
      {"torus", make_torus(major, 0.3f, 32, 16),
       [major](Vec3 c) {
         return normalize(Vec3{c.x, 0, c.z}) * major;
       }},
  };
}

// Index of each vertex after merging vertices at exactly the same position.
std::vector<uint32_t> weld(const Mesh& m) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> out;
  for (const Vec3& p : m.positions)
    out.push_back(
        ids.try_emplace({p.x, p.y, p.z}, static_cast<uint32_t>(ids.size())).first->second);
  return out;
}

Vec3 corner(const Mesh& m, size_t t, int k) {
  return m.positions[m.indices[3 * t + k]];
}

TEST(Shapes, CubeIsTheIndexedLectureCube) {
  const Mesh cube = make_cube(1);
  EXPECT_EQ(cube.vertex_count(), 8u);
  EXPECT_EQ(cube.triangle_count(), 12u);
  ASSERT_EQ(cube.normals.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_FLOAT_EQ(std::fabs(cube.positions[i].x), 0.5f);
    const Vec3 expected = normalize(cube.positions[i]);
    EXPECT_NEAR(dot(cube.normals[i], expected), 1.0f, 1e-6f);
  }
}

TEST(Shapes, CountsFollowTheParameters) {
  EXPECT_EQ(make_plane(2, 3, 4).triangle_count(), 2u * 4 * 4);
  EXPECT_EQ(make_plane(2, 3, 4).vertex_count(), 25u);
  EXPECT_EQ(make_uv_sphere(1, 8, 4).triangle_count(), 2u * 8 * 4 - 2 * 8);  // poles: one per quad
  EXPECT_EQ(make_torus(1, 0.2f, 10, 6).triangle_count(), 2u * 10 * 6);
  EXPECT_EQ(make_cylinder(1, 1, 10).triangle_count(), 2u * 10 + 2 * 10);
  EXPECT_EQ(make_cone(1, 1, 10).triangle_count(), 10u + 10);
}

TEST(Shapes, ClosedShapesAreWatertight) {
  for (const NamedShape& s : closed_shapes()) {
    SCOPED_TRACE(s.name);
    const std::vector<uint32_t> id = weld(s.mesh);
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < s.mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = id[s.mesh.indices[3 * t + k]],
                       b = id[s.mesh.indices[3 * t + (k + 1) % 3]];
        ASSERT_NE(a, b) << "degenerate triangle " << t;
        ++edges[{a, b}];
      }
    for (const auto& [e, count] : edges) {
      EXPECT_EQ(count, 1) << "edge used twice in the same direction";
      const auto opposite = edges.find({e.second, e.first});
      ASSERT_NE(opposite, edges.end()) << "open edge " << e.first << "-" << e.second;
      EXPECT_EQ(opposite->second, 1);
    }
  }
}

TEST(Shapes, FacesAreCounterClockwiseFromOutside) {
  for (const NamedShape& s : closed_shapes()) {
    SCOPED_TRACE(s.name);
    double volume = 0;
    for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      const Vec3 p0 = corner(s.mesh, t, 0), p1 = corner(s.mesh, t, 1), p2 = corner(s.mesh, t, 2);
      volume += dot(p0, cross(p1, p2)) / 6.0;
      const Vec3 n = cross(p1 - p0, p2 - p0);
      const Vec3 centroid = (p0 + p1 + p2) / 3.0f;
      EXPECT_GT(dot(n, centroid - s.center(centroid)), 0) << "triangle " << t << " faces inwards";
    }
    EXPECT_GT(volume, 0);
  }
  const Mesh cube = make_cube(2);
  double volume = 0;
  for (size_t t = 0; t < cube.triangle_count(); ++t)
    volume += dot(corner(cube, t, 0), cross(corner(cube, t, 1), corner(cube, t, 2))) / 6.0;
  EXPECT_NEAR(volume, 8.0, 1e-5);
}

TEST(Shapes, PlaneFacesUp) {
  const Mesh plane = make_plane(4, 2, 3);
  for (size_t t = 0; t < plane.triangle_count(); ++t) {
    const Vec3 n =
        cross(corner(plane, t, 1) - corner(plane, t, 0), corner(plane, t, 2) - corner(plane, t, 0));
    EXPECT_GT(n.y, 0);
  }
  for (const Vec3& p : plane.positions) {
    EXPECT_EQ(p.y, 0);
    EXPECT_LE(std::fabs(p.x), 2.0f);
    EXPECT_LE(std::fabs(p.z), 1.0f);
  }
}

TEST(Shapes, NormalsAreUnitAndAgreeWithTheFaces) {
  std::vector<NamedShape> shapes = closed_shapes();
  shapes.push_back({"plane", make_plane(1, 1, 2), origin});
  for (const NamedShape& s : shapes) {
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.mesh.normals.size(), s.mesh.positions.size());
    ASSERT_EQ(s.mesh.uvs.size(), s.mesh.positions.size());
    for (const Vec3& n : s.mesh.normals) EXPECT_NEAR(length(n), 1.0f, 1e-5f);
    for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      const Vec3 fn = cross(corner(s.mesh, t, 1) - corner(s.mesh, t, 0),
                            corner(s.mesh, t, 2) - corner(s.mesh, t, 0));
      for (int k = 0; k < 3; ++k) EXPECT_GT(dot(fn, s.mesh.normals[s.mesh.indices[3 * t + k]]), 0);
    }
  }
}

TEST(Shapes, ComputeVertexNormalsIsAreaWeighted) {
  Mesh m;
  // Vertex 0 is shared by a triangle of area 2 in z = 0 and one of area 1/2 in x = 0.
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0},   {0, 1, 0},
                 {0, 0, 1}, {5, 5, 5}, {NAN, 0, 0}, {1, 1, 1}};
  m.indices = {0, 1, 2,   // normal +z, |cross| = 4
               0, 3, 4,   // normal +x, |cross| = 1
               6, 7, 0,   // non-finite: ignored
               0, 0, 1};  // zero area: ignored
  compute_vertex_normals(m);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  const Vec3 expected = normalize(Vec3{1, 0, 4});
  EXPECT_NEAR(m.normals[0].x, expected.x, 1e-6f);
  EXPECT_NEAR(m.normals[0].y, expected.y, 1e-6f);
  EXPECT_NEAR(m.normals[0].z, expected.z, 1e-6f);
  EXPECT_EQ(m.normals[1], (Vec3{0, 0, 1}));
  EXPECT_EQ(m.normals[3], (Vec3{1, 0, 0}));
  EXPECT_EQ(m.normals[5], (Vec3{0, 1, 0}));  // unused vertex: documented fallback
  EXPECT_EQ(m.normals[7], (Vec3{0, 1, 0}));  // only on a non-finite triangle
}

TEST(Shapes, ComputeVertexNormalsMatchesTheSphere) {
  Mesh sphere = make_uv_sphere(1, 32, 16);
  const std::vector<Vec3> analytic = sphere.normals;
  compute_vertex_normals(sphere);
  for (size_t i = 0; i < analytic.size(); ++i) {
    // Seam and pole copies see only part of their neighbourhood; the rest must agree closely.
    if (sphere.uvs[i].x == 0 || sphere.uvs[i].x == 1 || sphere.uvs[i].y == 0 ||
        sphere.uvs[i].y == 1)
      continue;
    EXPECT_GT(dot(analytic[i], sphere.normals[i]), 0.99f);
  }
}

Mat4 local_of(const Scene& s, NodeId id) {
  return s.nodes[id].local;
}

TEST(Flatten, ParentTimesChild) {
  Scene s;
  s.meshes.push_back(make_cube(1));
  s.materials.push_back({});
  s.nodes.push_back({"parent", translate({1, 0, 0}), kNone, kNone, {1}});
  s.nodes.push_back({"child", scale({2, 2, 2}), 0, kNone, {}});
  s.roots = {0};
  const FlattenResult r = flatten(s);
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.instances[0].world_from_object, local_of(s, 0) * local_of(s, 1));
  const Vec3 p = transform_point(r.instances[0].world_from_object, {1, 0, 0});
  EXPECT_FLOAT_EQ(p.x, 3.0f);  // scaled first, then translated
  EXPECT_EQ(r.instances[0].material, 0u);
}

TEST(Flatten, DeepChainDoesNotOverflow) {
  constexpr size_t kDepth = 10000;
  Scene s;
  s.meshes.push_back(make_cube(1));
  s.materials.push_back({});
  for (size_t i = 0; i < kDepth; ++i) {
    Node n;
    n.local = translate({0.001f, 0, 0});
    n.mesh = 0;
    if (i + 1 < kDepth) n.children.push_back(static_cast<NodeId>(i + 1));
    s.nodes.push_back(n);
  }
  s.roots = {0};
  const FlattenResult r = flatten(s);
  EXPECT_EQ(r.instances.size(), kDepth);
  EXPECT_EQ(r.edges_cut, 0u);
  EXPECT_NEAR(r.instances.back().world_from_object.m[0][3], 10.0f, 0.01f);
}

TEST(Flatten, CyclesAreCutAndCounted) {
  Scene s;
  s.meshes.push_back(make_cube(1));
  s.materials.push_back({});
  s.nodes.push_back({"a", Mat4::identity(), 0, kNone, {1}});
  s.nodes.push_back({"b", Mat4::identity(), 0, kNone, {0, 7}});  // back to a, and a missing node
  s.roots = {0};
  const FlattenResult r = flatten(s);
  EXPECT_EQ(r.instances.size(), 2u);
  EXPECT_EQ(r.edges_cut, 2u);
}

}  // namespace
}  // namespace candela::scene
