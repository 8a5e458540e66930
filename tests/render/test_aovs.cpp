// AOVs through the public API: shapes and types, exact values against analytic references
// (depth and distance of a plane facing the camera, triangle ids of a known mesh, ids and the
// mask of background and surface), +inf background depth, and every renderer filling them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "api_scenes.h"

namespace candela::test {
namespace {

RenderOptions all_aovs(Renderer r) {
  RenderOptions o;
  o.renderer = r;
  for (int a = 0; a < kAovCount; ++a) o.aovs.push_back(static_cast<Aov>(a));
  o.spp = 1;
  o.photon.global_photons = o.photon.caustic_photons = 1000;
  o.radiosity.max_patch_area = 0.5f;
  return o;
}

TEST(Aovs, EveryRendererFillsEveryAovWithItsShape) {
  const Scene s = square_scene();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path, Renderer::Photon,
                     Renderer::Radiosity}) {
    const Frame f = render(s, all_aovs(r));
    SCOPED_TRACE(renderer_name(r));
    ASSERT_EQ(f.width, 64);
    ASSERT_EQ(f.height, 48);
    EXPECT_EQ(f.color.size(), 64u * 48 * 3);
    for (int a = 0; a < kAovCount; ++a) {
      const Aov aov = static_cast<Aov>(a);
      const size_t n = 64u * 48 * size_t(aov_channels(aov));
      EXPECT_TRUE(f.has(aov)) << aov_name(aov);
      if (aov_is_integer(aov))
        EXPECT_EQ(f.integers(aov)->size(), n) << aov_name(aov);
      else
        EXPECT_EQ(f.floats(aov)->size(), n) << aov_name(aov);
    }
    // The centre pixel sees the square: object 1, triangle 1 or 2, material 2 (1 is the default).
    const size_t centre = 24 * 64 + 32;
    EXPECT_EQ(f.object_id[centre], 1u);
    EXPECT_EQ(f.material_id[centre], 2u);
    EXPECT_GE(f.triangle_id[centre], 1u);
    EXPECT_LE(f.triangle_id[centre], 2u);
    EXPECT_EQ(f.mask[centre], 1.0f);
    EXPECT_EQ(f.overdraw[centre], 1u);
    EXPECT_NEAR(f.depth[centre], 5.0f, 1e-4f);
    EXPECT_NEAR(f.normal[3 * centre + 2], 1.0f, 1e-5f);
    EXPECT_NEAR(f.normal_view[3 * centre + 2], 1.0f, 1e-5f);
    // The corner pixel sees nothing: ids 0, mask 0, depth and distance +inf.
    EXPECT_EQ(f.object_id[0], 0u);
    EXPECT_EQ(f.triangle_id[0], 0u);
    EXPECT_EQ(f.mask[0], 0.0f);
    EXPECT_EQ(f.overdraw[0], 0u);
    EXPECT_EQ(f.depth[0], std::numeric_limits<float>::infinity());
    EXPECT_EQ(f.distance[0], std::numeric_limits<float>::infinity());
  }
}

// The camera at (0, 0, 5) looks at the plane z = 0: depth is 5 wherever it is seen, and the
// distance along pixel (i, j)'s ray is 5 / cos of the ray's angle to the axis, from the pinhole
// the camera model gives (OpenCV parameters of the same camera).
TEST(Aovs, DepthAndDistanceOfAPlaneAreAnalytic) {
  const Scene s = square_scene(10);
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    RenderOptions o;
    o.renderer = r;
    o.aovs = {Aov::Depth, Aov::Distance};
    const Frame f = render(s, o);
    const PinholeParameters p = opencv_parameters(s.camera(), f.width, f.height);
    double worst_depth = 0, worst_distance = 0;
    for (int j = 0; j < f.height; ++j)
      for (int i = 0; i < f.width; ++i) {
        const size_t k = size_t(j) * f.width + i;
        ASSERT_TRUE(std::isfinite(f.depth[k])) << i << "," << j;
        // Pixel centre (i, j) -> normalised camera ray (x, y, 1): distance = 5 |(x, y, 1)|.
        const double y = (j - p.K[5]) / p.K[4], x = (i - p.K[2] - p.K[1] * y) / p.K[0];
        const double expected = 5 * std::sqrt(x * x + y * y + 1);
        worst_depth = std::max(worst_depth, std::abs(f.depth[k] - 5.0));
        worst_distance = std::max(worst_distance, std::abs(f.distance[k] - expected));
      }
    EXPECT_LT(worst_depth, 2e-5) << renderer_name(r);
    EXPECT_LT(worst_distance, 2e-5) << renderer_name(r);
  }
}

// Triangle 0 of the square covers x > y (below the diagonal), triangle 1 x < y; ids are index + 1.
TEST(Aovs, TriangleIdsNameTheMeshTriangle) {
  const Scene s = square_scene(10);
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    RenderOptions o;
    o.renderer = r;
    o.aovs = {Aov::TriangleId};
    const Frame f = render(s, o);
    size_t checked = 0;
    for (int j = 0; j < f.height; ++j)
      for (int i = 0; i < f.width; ++i) {
        // World x grows with i, world y shrinks with j (rows top first); the diagonal x = y is
        // the pixel line i - 32 = 24 - j (square pixels, centred camera).
        const double x = i + 0.5 - 32, y = 24 - (j + 0.5);
        if (std::abs(x - y) < 1.5) continue;
        EXPECT_EQ(f.triangle_id[size_t(j) * f.width + i], x > y ? 1u : 2u) << i << "," << j;
        ++checked;
      }
    EXPECT_GT(checked, 2500u);
  }
}

TEST(Aovs, OverdrawCountsEverySurfaceAlongTheRay) {
  // Two squares one behind the other: the rasterizer draws the far one first here (submission
  // order) and then the near one passes the depth test: 2 fragments; the ray crosses 2 surfaces.
  Scene s = square_scene(10, -1);
  const SquareMesh sq;
  s.add_object(s.add_mesh(sq.arrays()), kDefaultMaterial, scaling({10, 10, 1}));
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    RenderOptions o;
    o.renderer = r;
    o.aovs = {Aov::Overdraw, Aov::ObjectId};
    const Frame f = render(s, o);
    EXPECT_EQ(f.overdraw[24 * 64 + 32], 2u) << renderer_name(r);
    EXPECT_EQ(f.object_id[24 * 64 + 32], 2u) << renderer_name(r);
  }
}

TEST(Aovs, NamesParseAndRoundTrip) {
  for (int a = 0; a < kAovCount; ++a) {
    const Aov aov = static_cast<Aov>(a);
    EXPECT_EQ(parse_aov(aov_name(aov)), aov);
  }
  EXPECT_EQ(parse_aov("id"), Aov::ObjectId);
  EXPECT_FALSE(parse_aov("colour").has_value());
}

}  // namespace
}  // namespace candela::test
