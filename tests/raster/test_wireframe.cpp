// Wireframes: every unique edge drawn once, clipped in homogeneous space (no wrap-around for
// edges through the eye plane), and --edges hides the edges behind the surfaces.
#include <gtest/gtest.h>

#include "raster/pipeline.h"
#include "scene/shapes.h"

namespace candela::raster {
namespace {

scene::Scene cube_scene() {
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_cube(1)};
  sc.nodes.push_back({"cube", rotate_euler_xyz({25, 35, 0}), 0, 0, {}});
  sc.roots = {0};
  sc.image.background = {0, 0, 0};
  sc.lights.push_back(scene::DirectionalLight{});
  return sc;
}

RasterStats draw(const scene::Scene& sc, EdgeMode mode, Framebuffer* out = nullptr, int w = 128,
                 int h = 96, LineClip clip = LineClip::LiangBarsky) {
  RasterSettings rs;
  rs.edges = mode;
  rs.line_clip = clip;
  auto fb = make_framebuffer(w, h);
  auto st = render(sc, rs, *fb);
  EXPECT_TRUE(st);
  if (out) *out = std::move(*fb);
  return *st;
}

TEST(Wireframe, TheLectureCubeHasEighteenUniqueEdges) {
  // 12 cube edges and 6 face diagonals: shared edges are drawn once.
  const RasterStats st = draw(cube_scene(), EdgeMode::Wireframe);
  EXPECT_EQ(st.edges_drawn, 18u);
  EXPECT_GT(st.edge_pixels, 200u);
  EXPECT_EQ(st.fragments_shaded, 0u);
}

TEST(Wireframe, EdgesModeHidesTheEdgesBehindTheCube) {
  const RasterStats all = draw(cube_scene(), EdgeMode::Wireframe);
  const RasterStats visible = draw(cube_scene(), EdgeMode::Overlay);
  EXPECT_GT(visible.fragments_shaded, 0u);
  EXPECT_GT(visible.edge_pixels, all.edge_pixels / 3);
  EXPECT_LT(visible.edge_pixels, all.edge_pixels);
}

TEST(Wireframe, GroundGridThroughTheCameraStaysBelowTheHorizon) {
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_plane(400, 400, 20)};
  sc.nodes.push_back({"ground", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0.3f, 1, 0.7f};
  sc.camera.target = {0.3f, 1, -10};
  sc.camera.fov_y_deg = 60;
  sc.camera.near = 0.05f;
  sc.camera.far = 1000;
  sc.image.background = {0, 0, 0};
  Framebuffer fb;
  const RasterStats st = draw(sc, EdgeMode::Wireframe, &fb, 160, 120);
  EXPECT_GT(st.edge_pixels, 500u);
  for (int y = fb.height / 2 + 1; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) ASSERT_EQ(fb.color(x, y), (Color{0, 0, 0})) << x << "," << y;
}

TEST(Wireframe, CohenSutherlandAndLiangBarskyDrawTheSameGridThroughTheEye) {
  // A ground grid crossing the near plane and every side plane: both clippers keep the same
  // edges and, up to an endpoint rounded differently, the same pixels.
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_plane(400, 400, 20)};
  sc.nodes.push_back({"ground", {}, 0, 0, {}});
  sc.roots = {0};
  sc.camera.eye = {0.3f, 1, 0.7f};
  sc.camera.target = {0.3f, 1, -10};
  sc.camera.fov_y_deg = 60;
  sc.image.background = {0, 0, 0};
  Framebuffer lb, cs;
  const RasterStats a = draw(sc, EdgeMode::Wireframe, &lb, 160, 120, LineClip::LiangBarsky);
  const RasterStats b = draw(sc, EdgeMode::Wireframe, &cs, 160, 120, LineClip::CohenSutherland);
  EXPECT_EQ(a.edges_drawn, b.edges_drawn);
  ASSERT_GT(a.edge_pixels, 500u);
  size_t differ = 0;
  for (int y = 0; y < lb.height; ++y)
    for (int x = 0; x < lb.width; ++x) differ += lb.color(x, y) != cs.color(x, y);
  EXPECT_LE(differ, a.edge_pixels / 200) << "of " << a.edge_pixels;
}

}  // namespace
}  // namespace candela::raster
