// Whitted honours toon materials as the rasterizer does (shading/toon.h): on the exact sphere
// every pixel takes one of the band values, the band of N.L at that pixel on the analytic
// sphere (the ray tracer's normals are the sphere's own, so only pixels within float round-off
// of a threshold are left out).
#include <gtest/gtest.h>

#include <cmath>

#include "scene/shapes.h"
#include "shading/toon.h"
#include "trace/render.h"

namespace candela::trace {
namespace {

TEST(WhittedToon, BandsAreExactOnTheAnalyticSphere) {
  constexpr int kSize = 160;
  constexpr float kOrthoHeight = 2.4f;
  const Vec3 to_light = normalize(Vec3{0.5f, 0.6f, 0.62f});
  scene::ToonModel toon;
  toon.bands = 4;
  scene::Scene sc;
  scene::Material m;
  m.color = {1, 1, 1};
  m.model = toon;
  sc.materials = {m};
  scene::Mesh sphere = scene::make_uv_sphere(1, 32, 16);
  sphere.analytic = {scene::AnalyticKind::Sphere, {1, 1, 1}};
  sc.meshes = {sphere};
  sc.nodes.push_back({"ball", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = kOrthoHeight;
  sc.camera.eye = {0, 0, 5};
  sc.ambient_light = {0, 0, 0};
  sc.image.background = {0.25f, 0.25f, 0.25f};
  sc.lights.push_back(scene::DirectionalLight{-to_light, {1, 1, 1}, 1});
  TraceImage img;
  ASSERT_TRUE(render_trace(sc, TraceSettings{}, kSize, kSize, img));
  constexpr float kRoundOff = 1e-3f;
  std::vector<size_t> per_band(size_t(toon.bands), 0);
  size_t mismatched = 0;
  for (int row = 0; row < kSize; ++row)
    for (int x = 0; x < kSize; ++x) {
      const float X = ((float(x) + 0.5f) / kSize * 2 - 1) * kOrthoHeight / 2;
      const float Y = (1 - (float(row) + 0.5f) / kSize * 2) * kOrthoHeight / 2;  // top row first
      const float r2 = X * X + Y * Y;
      if (r2 > 0.98f * 0.98f) continue;
      const Color c = img.at(x, row);
      int band = -1;
      for (int k = 0; k < toon.bands; ++k)
        if (c.x == shading::toon_level(toon, k) && c.y == c.x && c.z == c.x) band = k;
      ASSERT_GE(band, 0) << x << "," << row << " = " << c.x;
      ++per_band[size_t(band)];
      const float n_dot_l = dot(Vec3{X, Y, std::sqrt(1 - r2)}, to_light);
      bool near_threshold = std::abs(n_dot_l) < kRoundOff;
      for (int k = 1; k < toon.bands; ++k)
        near_threshold |= std::abs(n_dot_l - shading::toon_threshold(toon, k)) < kRoundOff;
      if (!near_threshold)
        mismatched += band != (n_dot_l <= 0 ? 0 : shading::toon_band(toon, n_dot_l));
    }
  EXPECT_EQ(mismatched, 0u);
  for (size_t n : per_band) EXPECT_GT(n, 100u);
}

}  // namespace
}  // namespace candela::trace
