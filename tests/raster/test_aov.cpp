// The extra outputs (AOVs): ids are exact labels (only the ids present, no blends at edges),
// depth is the analytic view depth, normals are unit and face the camera, and the mask covers
// exactly the drawn pixels. Depth and distance match ray-plane intersection within 4e-6
// relative (a few float ULP): they come from each pixel ray against the triangle's view-space
// plane, not from attributes of the snapped triangle.
#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace candela::raster
