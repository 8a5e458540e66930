// The real meshes of ../shared/data/meshes load and render with their expected triangle counts
// skipped when the data is absent.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/obj.h"
#include "raster/pipeline.h"

namespace candela::test {
namespace {

struct Expected {
  const char* file;
  size_t triangles;
};

TEST(RealMeshes, LoadAndRenderWithTheExpectedTriangleCounts) {
  const std::string dir = std::string(CANDELA_SHARED_DATA) + "/meshes";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent: real-mesh test skipped";
  for (const Expected& e : {Expected{"stanford-bunny.obj", 69451},
                            {"spot.obj", 5856},
                            {"teapot.obj", 6320},
                            {"cow.obj", 5804},
                            {"fandisk.obj", 12946},
                            {"suzanne.obj", 968}}) {
    scene::Scene sc;
    sc.materials.push_back({});
    auto node = io::add_obj(sc, dir + "/" + e.file, scene::kNone);
    ASSERT_TRUE(node) << node.error().to_string();
    // Frame the model: its bounding sphere at the origin, radius 1, camera at distance 3.
    Bounds3 b;
    for (const auto& m : sc.meshes)
      b.extend(scene::mesh_bounds(m).lo), b.extend(scene::mesh_bounds(m).hi);
    const Sphere s = bounding_sphere(b);
    sc.nodes.push_back({"frame",
                        scale({1 / s.radius, 1 / s.radius, 1 / s.radius}) * translate(-s.center),
                        scene::kNone,
                        scene::kNone,
                        {*node}});
    sc.roots = {static_cast<scene::NodeId>(sc.nodes.size() - 1)};
    sc.camera.eye = {0, 0, 3};
    sc.lights.push_back(scene::DirectionalLight{});
    auto fb = raster::make_framebuffer(256, 256);
    auto st = raster::render(sc, raster::RasterSettings{}, *fb);
    ASSERT_TRUE(st) << st.error().to_string();
    EXPECT_EQ(st->triangles_submitted, e.triangles) << e.file;
    EXPECT_EQ(st->instances_culled, 0u) << e.file;
    // Seen from outside, a closed model shows some faces and turns others away.
    EXPECT_GT(st->triangles_culled, e.triangles / 5) << e.file;
    EXPECT_GT(st->triangles_rasterized, e.triangles / 5) << e.file;
    EXPECT_GT(st->fragments_shaded, 1000u) << e.file;
  }
}

}  // namespace
}  // namespace candela::test
