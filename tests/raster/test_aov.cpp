// The extra outputs (AOVs): ids are exact labels (only the ids present, no blends at edges),
// depth is the analytic view depth, normals are unit and face the camera, and the mask covers
// exactly the drawn pixels. Depth and distance match ray-plane intersection within 4e-6
// relative (a few float ULP): they come from each pixel ray against the triangle's view-space
// plane, not from attributes of the snapped triangle. Triangle ids and the debug pixel's list
// of covering triangles come from the parallel geometry stage chunk by chunk, merged in chunk
// order: the same for 1-3 threads as for the scanline reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "raster/geometry/assemble.h"
#include "raster/pipeline.h"
#include "scene/camera.h"
#include "scene/shapes.h"

namespace candela::raster {
namespace {

constexpr uint32_t kAll = kAovDepth | kAovDistance | kAovNormalWorld | kAovNormalView |
                          kAovObjectId | kAovMaterialId | kAovMask | kAovAlbedo | kAovUv;

scene::Scene two_spheres() {
  scene::Scene sc;
  scene::Material a, b;
  a.color = {1, 0, 0};
  b.color = {0, 1, 0};
  b.shading = scene::ShadingMode::Gouraud;
  sc.materials = {scene::Material{}, a, b};
  sc.meshes = {scene::make_uv_sphere(1, 48, 24)};
  sc.nodes.push_back({"left", translate({-0.6f, 0, 0}), 0, 1, {}});
  sc.nodes.push_back({"right", translate({0.6f, 0, -0.5f}), 0, 2, {}});
  sc.roots = {0, 1};
  sc.lights.push_back(scene::DirectionalLight{});
  sc.camera.eye = {0, 0, 5};
  return sc;
}

TEST(Aov, IdsHoldExactlyTheTwoObjectsAndTheBackground) {
  auto fb = make_framebuffer(160, 120, false, kAll);
  ASSERT_TRUE(fb);
  ASSERT_TRUE(render(two_spheres(), RasterSettings{}, *fb));
  std::set<uint32_t> objects, materials;
  for (uint32_t id : fb->aov.object_id) objects.insert(id);
  for (uint32_t id : fb->aov.material_id) materials.insert(id);
  EXPECT_EQ(objects, (std::set<uint32_t>{0, 1, 2}));    // background, node 0 + 1, node 1 + 1
  EXPECT_EQ(materials, (std::set<uint32_t>{0, 2, 3}));  // background, material 1 + 1, 2 + 1
  // Ids, mask and colour agree pixel by pixel.
  for (size_t i = 0; i < fb->aov.object_id.size(); ++i) {
    const bool covered = fb->aov.object_id[i] != 0;
    ASSERT_EQ(fb->aov.mask[i], covered ? 1.0f : 0.0f);
    ASSERT_EQ(fb->aov.depth[i] > 0, covered);
  }
}

TEST(Aov, DepthOfAPlaneIsTheAnalyticViewDepth) {
  scene::Scene sc;
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.two_sided = true;
  sc.materials = {m};
  sc.meshes = {scene::make_plane(40, 40, 4)};
  sc.nodes.push_back({"floor", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0, 2, 3};
  sc.camera.target = {0, 0, -3};
  const int w = 128, h = 96;
  auto fb = make_framebuffer(w, h, false, kAovDepth | kAovDistance | kAovNormalWorld);
  ASSERT_TRUE(fb);
  ASSERT_TRUE(render(sc, RasterSettings{}, *fb));
  // Ray through each pixel centre against y = 0; depth is the hit's distance along the view axis.
  const auto cam = scene::camera_matrices(sc.camera, float(w) / h);
  const Mat4 world_from_view = *inverse(cam->view_from_world);
  const float t = std::tan(radians(sc.camera.fov_y_deg) / 2);
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = fb->index(x, y);
      if (fb->aov.depth[i] == 0) continue;
      const Vec3 dir_view{((x + 0.5f) / w * 2 - 1) * t * w / h, ((y + 0.5f) / h * 2 - 1) * t, -1};
      const Vec3 dir = transform_vector(world_from_view, dir_view);
      const float s = -sc.camera.eye.y / dir.y;  // eye + s * dir hits y = 0
      ASSERT_NEAR(fb->aov.depth[i], s, 4e-6f * s) << x << "," << y;
      ASSERT_NEAR(fb->aov.distance[i], s * length(dir_view), 4e-6f * s);
      ASSERT_NEAR(fb->aov.normal_world[1][i], 1.0f, 1e-5f);
      ++checked;
    }
  EXPECT_GT(checked, w * h / 3);
}

TEST(Aov, NormalsAreUnitAndFaceTheCamera) {
  auto fb = make_framebuffer(96, 72, false, kAovNormalView | kAovObjectId);
  ASSERT_TRUE(fb);
  ASSERT_TRUE(render(two_spheres(), RasterSettings{}, *fb));
  for (size_t i = 0; i < fb->aov.object_id.size(); ++i) {
    if (!fb->aov.object_id[i]) continue;
    const Vec3 n{fb->aov.normal_view[0][i], fb->aov.normal_view[1][i], fb->aov.normal_view[2][i]};
    ASSERT_NEAR(length(n), 1.0f, 1e-4f);
    ASSERT_GT(n.z, -0.2f);  // interpolated normals at the silhouette may tilt slightly away
  }
}

TEST(Aov, TriangleIdsAndDebugPixelAreTheSameForAnyThreadCount) {
  // Two spheres of 16k triangles each (8 chunks), the small one in front of the large one.
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_uv_sphere(1, 128, 64)};
  ASSERT_GT(sc.meshes[0].triangle_count(), 4 * kChunkTriangles);
  sc.nodes.push_back({"front", {}, 0, 0, {}});
  sc.nodes.push_back({"back", translate({0, 0, -3}) * scale({2, 2, 2}), 0, 0, {}});
  sc.roots = {0, 1};
  sc.lights.push_back(scene::DirectionalLight{});
  sc.camera.eye = {0, 0, 5};
  constexpr int kW = 97, kH = 73, kX = 52, kY = 39;  // off the axis, inside both
  const auto render_with = [&](RasterSettings rs, DebugPixel& debug) {
    auto fb = make_framebuffer(kW, kH, false, kAovTriangleId | kAovObjectId);
    EXPECT_TRUE(fb.ok());
    debug = DebugPixel{kX, kY, {}};
    rs.debug = &debug;
    EXPECT_TRUE(render(sc, rs, *fb).ok());
    return std::move(fb).value();
  };
  RasterSettings rs;
  rs.rasterizer = RasterizerKind::Scanline;
  DebugPixel ref_debug;
  const Framebuffer ref = render_with(rs, ref_debug);
  // The debug pixel: one front face of each sphere, in submission order; the nearer names the
  // pixel's triangle id.
  ASSERT_EQ(ref_debug.covering.size(), 2u);
  const CoveringTriangle& front = ref_debug.covering[0];
  EXPECT_EQ(front.node, 0u);
  EXPECT_EQ(ref_debug.covering[1].node, 1u);
  EXPECT_LT(front.window_z, ref_debug.covering[1].window_z);
  EXPECT_TRUE(front.front_facing && ref_debug.covering[1].front_facing);
  EXPECT_EQ(ref.aov.object_id[ref.index(kX, kY)], 1u);
  EXPECT_EQ(ref.aov.triangle_id[ref.index(kX, kY)], front.primitive + 1);
  // Ids from many chunks, each only where its object is.
  const uint32_t most = *std::max_element(ref.aov.triangle_id.begin(), ref.aov.triangle_id.end());
  EXPECT_GT(most, 2 * kChunkTriangles);
  for (size_t i = 0; i < ref.aov.triangle_id.size(); ++i)
    ASSERT_EQ(ref.aov.triangle_id[i] != 0, ref.aov.object_id[i] != 0) << i;
  rs.rasterizer = RasterizerKind::Tiled;
  for (int threads : {1, 2, 3}) {
    rs.threads = threads;
    DebugPixel debug;
    const Framebuffer fb = render_with(rs, debug);
    EXPECT_TRUE(fb.aov.triangle_id == ref.aov.triangle_id) << threads << " threads";
    ASSERT_EQ(debug.covering.size(), ref_debug.covering.size()) << threads << " threads";
    for (size_t k = 0; k < debug.covering.size(); ++k) {
      const CoveringTriangle &a = debug.covering[k], &b = ref_debug.covering[k];
      EXPECT_TRUE(a.node == b.node && a.material == b.material && a.primitive == b.primitive &&
                  a.window_z == b.window_z && a.front_facing == b.front_facing &&
                  a.blended == b.blended)
          << threads << " threads, entry " << k;
    }
  }
}

}  // namespace
}  // namespace candela::raster
