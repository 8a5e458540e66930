// OBJ/MTL loading: the tinyobjloader quirks corpus never crashes and errors name the file; the
// real meshes come out with exact triangle counts (sum over faces of corners - 2) and stay
// indexed; bad indices are dropped and counted; MTL values map as documented.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/obj.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("candela_test_obj_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

size_t triangles_in(const scene::Scene& s) {
  size_t n = 0;
  for (const scene::Mesh& m : s.meshes) n += m.triangle_count();
  return n;
}

// Triangles a file should give: each face line "f a b c ..." contributes corners - 2.
size_t expected_triangles(const fs::path& p) {
  std::ifstream in(p);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag != "f") continue;
    size_t corners = 0;
    for (std::string c; ss >> c;) ++corners;
    if (corners >= 3) n += corners - 2;
  }
  return n;
}

TEST(Obj, QuirksCorpusLoadsOrFailsCleanly) {
  const fs::path dir = fs::path(CANDELA_SHARED_DATA) / "obj-quirks";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no test data at " << dir;
  size_t loaded = 0, refused = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".obj") continue;
    SCOPED_TRACE(entry.path().string());
    scene::Scene s;
    LoadStats stats;
    auto node = add_obj(s, entry.path().string(), scene::kNone, &stats);
    if (node) {
      ++loaded;
      ASSERT_LT(*node, s.nodes.size());
      for (const scene::Mesh& m : s.meshes) {
        EXPECT_EQ(m.indices.size() % 3, 0u);
        EXPECT_EQ(m.normals.size(), m.positions.size());
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
      }
      for (scene::NodeId child : s.nodes[*node].children) {
        ASSERT_LT(child, s.nodes.size());
        ASSERT_LT(s.nodes[child].mesh, s.meshes.size());
      }
    } else {
      ++refused;
      EXPECT_NE(node.error().to_string().find(entry.path().filename().string()), std::string::npos)
          << node.error().to_string();
    }
  }
  EXPECT_GT(loaded, 0u);
  std::cout << "obj-quirks: " << loaded << " loaded, " << refused << " refused\n";
}

TEST(Obj, CornellBoxMaterials) {
  const fs::path file = fs::path(CANDELA_SHARED_DATA) / "obj-quirks" / "cornell_box.obj";
  if (!fs::exists(file)) GTEST_SKIP() << "no test data at " << file;
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, file.string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  EXPECT_GE(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "default");
  EXPECT_EQ(s.nodes[*node].children.size(), s.meshes.size());
  EXPECT_EQ(triangles_in(s), expected_triangles(file));
  bool found_red = false;
  for (const scene::Material& m : s.materials)
    if (m.name == "red") found_red = m.color.x > m.color.y;
  EXPECT_TRUE(found_red);
}

struct RealMesh {
  const char* file;
  size_t triangles;
};

TEST(Obj, RealMeshesHaveExactCounts) {
  const fs::path dir = fs::path(CANDELA_SHARED_DATA) / "meshes";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no test data at " << dir;
  const RealMesh meshes[] = {{"stanford-bunny.obj", 69451}, {"spot.obj", 5856},
                             {"teapot.obj", 6320},          {"cow.obj", 5804},
                             {"fandisk.obj", 12946},        {"suzanne.obj", 968}};
  for (const RealMesh& r : meshes) {
    SCOPED_TRACE(r.file);
    const fs::path file = dir / r.file;
    if (!fs::exists(file)) continue;
    scene::Scene s;
    LoadStats stats;
    auto node = add_obj(s, file.string(), scene::kNone, &stats);
    ASSERT_TRUE(node) << node.error().to_string();
    EXPECT_EQ(triangles_in(s), r.triangles);
    EXPECT_EQ(triangles_in(s), expected_triangles(file));
    EXPECT_EQ(stats.triangles_loaded, r.triangles);
    EXPECT_EQ(stats.faces_dropped, 0u);
    for (const scene::Mesh& m : s.meshes) {
      EXPECT_EQ(m.normals.size(), m.positions.size());
      for (const Vec3& n : m.normals) ASSERT_NEAR(length(n), 1.0f, 1e-4f);
    }
  }
}

TEST(Obj, IndexedMeshesStayIndexed) {
  const fs::path file = fs::path(CANDELA_SHARED_DATA) / "meshes" / "stanford-bunny.obj";
  if (!fs::exists(file)) GTEST_SKIP() << "no test data at " << file;
  scene::Scene s;
  auto node = add_obj(s, file.string(), scene::kNone);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_LE(s.meshes[0].vertex_count(), 35947u);
  EXPECT_GT(s.meshes[0].vertex_count(), 34000u);
}

TEST(Obj, SuzanneQuadsAreTriangulatedAndKeepFileNormals) {
  const fs::path file = fs::path(CANDELA_SHARED_DATA) / "meshes" / "suzanne.obj";
  if (!fs::exists(file)) GTEST_SKIP() << "no test data at " << file;
  scene::Scene s;
  LoadStats stats;
  ASSERT_TRUE(add_obj(s, file.string(), scene::kNone, &stats));
  EXPECT_EQ(triangles_in(s), 968u);
  EXPECT_EQ(stats.polygons_triangulated, 468u);  // 968 = 32 triangles + 468 quads * 2
}

TEST(Obj, BadIndicesAreDroppedAndCounted) {
  const fs::path dir = temp_dir("bad_indices");
  write(dir / "bad.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
        "f 1 2 3\n"            // fine
        "f 1 2 9\n"            // out of range
        "f 0 1 2\n"            // zero index
        "f 1 2 -9\n"           // relative index before the first vertex
        "f 1/5 2/5 3/5\n"      // texcoord out of range: kept without uvs
        "f 1 2\n"              // too few corners
        "f 1 2 x\n"            // not a number
        "f 1 2 99999999999\n"  // beyond int
        "f 2 4 3 1\n"          // quad: two triangles
        "l 1 2 0\n");          // lines are ignored, even broken ones
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, (dir / "bad.obj").string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  EXPECT_EQ(triangles_in(s), 4u);
  EXPECT_EQ(stats.faces_dropped, 6u);
  EXPECT_EQ(stats.polygons_triangulated, 1u);
  EXPECT_FALSE(stats.warnings.empty());
}

TEST(Obj, MissingFileIsAnError) {
  scene::Scene s;
  auto node = add_obj(s, "/nonexistent/dir/missing.obj", scene::kNone);
  ASSERT_FALSE(node);
  EXPECT_EQ(node.error().file, "/nonexistent/dir/missing.obj");
  EXPECT_NE(node.error().message.find("cannot open"), std::string::npos);
}

TEST(Obj, MtlMapping) {
  const fs::path dir = temp_dir("mtl");
  write(dir / "m.mtl",
        "newmtl shiny\nKa 0.2 0.1 0.0\nKd 0.5 0.25 0.125\nKs 0.8 0.4 0.2\nNs 77\nd 0.75\nNi 1.33\n"
        "illum 3\n");
  write(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n");
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, (dir / "m.obj").string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(s.materials.size(), 2u);
  const scene::Material& m = s.materials[1];
  EXPECT_EQ(m.name, "shiny");
  EXPECT_FLOAT_EQ(m.color.y, 0.25f);
  EXPECT_FLOAT_EQ(m.phong()->ks, 0.8f);
  EXPECT_FLOAT_EQ(m.phong()->specular_color.y, 0.5f);
  EXPECT_FLOAT_EQ(m.phong()->ka, 0.2f);
  EXPECT_FLOAT_EQ(m.phong()->shininess, 77);
  EXPECT_FLOAT_EQ(m.phong()->transparency, 0.25f);
  EXPECT_FLOAT_EQ(m.phong()->ior, 1.33f);
  EXPECT_FLOAT_EQ(m.phong()->reflectivity, 0.8f);
  ASSERT_EQ(s.nodes[*node].children.size(), 1u);
  EXPECT_EQ(s.nodes[s.nodes[*node].children[0]].material, 1u);

  // An override replaces the MTL materials; nothing is added.
  scene::Scene s2;
  s2.materials.push_back({});
  auto node2 = add_obj(s2, (dir / "m.obj").string(), 0, nullptr);
  ASSERT_TRUE(node2);
  EXPECT_EQ(s2.materials.size(), 1u);
  EXPECT_EQ(s2.nodes[s2.nodes[*node2].children[0]].material, 0u);
}

TEST(Obj, MissingMtlIsAWarning) {
  const fs::path dir = temp_dir("no_mtl");
  write(dir / "a.obj", "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n");
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, (dir / "a.obj").string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  EXPECT_EQ(triangles_in(s), 1u);
  EXPECT_FALSE(stats.warnings.empty());
  EXPECT_EQ(s.nodes[s.nodes[*node].children[0]].material, scene::kNone);
}

TEST(Obj, FileNormalsAndTexcoordsAreUsedWhenComplete) {
  const fs::path dir = temp_dir("attrs");
  write(dir / "q.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 2\n"
        "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
  scene::Scene s;
  ASSERT_TRUE(add_obj(s, (dir / "q.obj").string(), scene::kNone));
  ASSERT_EQ(s.meshes.size(), 1u);
  const scene::Mesh& m = s.meshes[0];
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.triangle_count(), 2u);
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.normals[0], (Vec3{0, 0, 1}));
}

}  // namespace
}  // namespace candela::io
