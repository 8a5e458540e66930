// OBJ polygons (io/obj_polygon.h): a concave face loads into triangles inside it that keep its
// vertices and its facing (where fanning would put a triangle outside it), a convex one is
// fanned as before, and a face crossing itself is dropped and counted with a warning.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/obj.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

fs::path write_obj(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("candela_test_obj_polygon_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "m.obj", std::ios::binary) << text;
  return dir / "m.obj";
}

// The L-shaped hexagon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) of area 3, reflex at (1,1), on the
// plane z = x + y (tilted, so the projection matters), listed from (2,1): a fan from there
// would cover the missing square [1,2]^2.
constexpr const char* kLFace =
    "v 2 1 3\nv 1 1 2\nv 1 2 3\nv 0 2 2\nv 0 0 0\nv 2 0 2\nf 1 2 3 4 5 6\n";

bool inside_l(double x, double y) {
  return x > 0 && y > 0 && x < 2 && y < 2 && (x < 1 || y < 1);
}

TEST(ObjPolygon, ConcaveFaceBecomesTrianglesInsideIt) {
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, write_obj("concave", kLFace).string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(s.meshes.size(), 1u);
  const scene::Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positions.size(), 6u);  // the file's vertices, no others
  ASSERT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(stats.polygons_triangulated, 1u);
  EXPECT_EQ(stats.faces_dropped, 0u);
  // The face runs counter-clockwise seen from +z (area 3 in the xy projection).
  double area_xy = 0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
               c = m.positions[m.indices[3 * t + 2]];
    const Vec3 n = cross(b - a, c - a);
    EXPECT_GT(n.z, 0) << "triangle " << t << " faces away";
    area_xy += 0.5 * n.z;
    // Inside the face: the centroid and points near each corner, in the xy projection.
    const Vec3 g = (a + b + c) * (1.0f / 3);
    EXPECT_TRUE(inside_l(g.x, g.y)) << "triangle " << t;
    for (const Vec3 corner : {a, b, c}) {
      const Vec3 q = corner + (g - corner) * 0.01f;
      EXPECT_TRUE(inside_l(q.x, q.y)) << "triangle " << t;
    }
  }
  EXPECT_NEAR(area_xy, 3.0, 1e-6);
}

TEST(ObjPolygon, ConvexFaceIsFannedFromItsFirstCorner) {
  scene::Scene s;
  auto node = add_obj(s,
                      write_obj("convex",
                                "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n"
                                "f 1 2 3 4 5\n")
                          .string(),
                      scene::kNone);
  ASSERT_TRUE(node);
  const scene::Mesh& m = s.meshes[0];
  ASSERT_EQ(m.triangle_count(), 3u);
  for (size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(m.positions[m.indices[3 * t]].x, 0);  // corner 1 at (0, 0, 0)
    EXPECT_EQ(m.positions[m.indices[3 * t]].y, 0);
  }
}

TEST(ObjPolygon, SelfIntersectingFacesAreDroppedAndCounted) {
  // A bow-tie quad and a pentagram face beside a good triangle.
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s,
                      write_obj("crossing",
                                "v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 2 0\n"
                                "v 0 -1 1\nv 0.95 -0.31 1\nv 0.59 0.81 1\nv -0.59 0.81 1\n"
                                "v -0.95 -0.31 1\n"
                                "f 1 2 3 4\nf 5 7 9 6 8\nf 1 3 2\n")
                          .string(),
                      scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  EXPECT_EQ(s.meshes[0].triangle_count(), 1u);
  EXPECT_EQ(stats.faces_self_intersecting, 2u);
  EXPECT_EQ(stats.faces_dropped, 2u);
  bool warned = false;
  for (const auto& w : stats.warnings) warned |= w.find("2 polygons crossing themselves") != w.npos;
  EXPECT_TRUE(warned);
  // --strict refuses the file.
  LoadOptions strict;
  strict.strict = true;
  scene::Scene s2;
  auto refused = add_obj(s2,
                         write_obj("crossing_strict",
                                   "v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 2 0\n"
                                   "v 5 5 5\nf 1 2 3 4\nf 1 3 5\n")
                             .string(),
                         scene::kNone, strict);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("crossing themselves"), std::string::npos);
}

}  // namespace
}  // namespace candela::io
